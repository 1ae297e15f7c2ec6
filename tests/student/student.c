/*
 * student.c - "Podstawy modelu oswietlenia OpenGL" (basics of the OpenGL
 * lighting model), written the way a first-year student does the lab:
 * from the lab sheet (and its English restatement, LAB.md) only.
 *
 * C11, GLFW 3, libepoxy, OpenGL 3.3 core, GLSL 330, own matrix code.
 *
 * Scene: unlit axes (+X red, +Y green, +Z blue) and a green cube (or the
 * sheet's MakeEgg ellipsoid) lit by ambient + diffuse light of one
 * directional light:
 *     C_f = C_m * C_l * (A_l + max(0, dot(normalize(n), -L)))
 * normalMatrix = transpose(inverse(mTransform)),
 * mTransform   = rotate(rot_x, X) * rotate(rot_y, Y),
 * view         = lookAt((5,5,5), (0,0,0), (0,1,0)),
 * projection   = perspective(45 deg, w/h, 0.1, 100).
 *
 * Keys: arrows rotate (Up/Down rot_x +/-5, Right/Left rot_y +/-5),
 * F1/F2 ambient -/+0.1 (not clamped: the GPU clamps the output colour),
 * Escape closes the window.
 */
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <png.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ------------------------------------------------------------------ */
/* options and state                                                   */
/* ------------------------------------------------------------------ */

enum mistake {
    M_NONE = 0,
    M_NORMAL_MATRIX,
    M_LIGHT_SIGN,
    M_ABS_MAX,
    M_NO_AMBIENT,
    M_AMBIENT_ONLY,
    M_INWARD_NORMALS,
    M_RADIANS,
    M_ROTATION_ORDER
};

static const char *mistake_names[] = {
    "none", "normal-matrix", "light-sign", "abs-max", "no-ambient",
    "ambient-only", "inward-normals", "radians", "rotation-order"
};

static int win_w = 800, win_h = 600;
static float rot_x = 0.0f, rot_y = 0.0f;   /* degrees */
static float LightAmbient = 0.5f;
static float LightColor[3] = {1.0f, 1.0f, 1.0f};
static float LightDirection[3] = {0.0f, -1.0f, 0.0f};
static float cube_size = 2.0f;
static float object_color[3] = {0.0f, 1.0f, 0.0f};
static int object_color_set = 0;
static float clear_color[3] = {0.0f, 0.0f, 0.0f};
static int draw_axes = 1;
static float fovy = 45.0f;
static int mistake = M_NONE;
static const char *shot_file = NULL;
static int no_flip = 0;
static const char *keys_seq = NULL;
static const char *title = "student lab";
static int print_state = 0;
static int use_egg = 0;
static float egg_a = 1.3f, egg_b = 0.7f;
static int egg_stacks = 50, egg_slices = 10;

/* ------------------------------------------------------------------ */
/* small matrix library (column-major, like OpenGL / GLM)              */
/* ------------------------------------------------------------------ */

static void mat_identity(float *m)
{
    for (int i = 0; i < 16; i++)
        m[i] = 0.0f;
    m[0] = m[5] = m[10] = m[15] = 1.0f;
}

/* r = a * b (r may not alias a or b) */
static void mat_mul(float *r, const float *a, const float *b)
{
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++) {
            float s = 0.0f;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + row] * b[col * 4 + k];
            r[col * 4 + row] = s;
        }
}

static void mat_rotate_x(float *m, float rad)
{
    float c = cosf(rad), s = sinf(rad);
    mat_identity(m);
    m[5] = c;  m[9] = -s;
    m[6] = s;  m[10] = c;
}

static void mat_rotate_y(float *m, float rad)
{
    float c = cosf(rad), s = sinf(rad);
    mat_identity(m);
    m[0] = c;  m[8] = s;
    m[2] = -s; m[10] = c;
}

static void mat_transpose(float *r, const float *m)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[i * 4 + j] = m[j * 4 + i];
}

/* general 4x4 inverse by cofactors; returns 0 if singular */
static int mat_inverse(float *out, const float *m)
{
    float inv[16], det;
    inv[0] = m[5]*m[10]*m[15] - m[5]*m[11]*m[14] - m[9]*m[6]*m[15]
           + m[9]*m[7]*m[14] + m[13]*m[6]*m[11] - m[13]*m[7]*m[10];
    inv[4] = -m[4]*m[10]*m[15] + m[4]*m[11]*m[14] + m[8]*m[6]*m[15]
           - m[8]*m[7]*m[14] - m[12]*m[6]*m[11] + m[12]*m[7]*m[10];
    inv[8] = m[4]*m[9]*m[15] - m[4]*m[11]*m[13] - m[8]*m[5]*m[15]
           + m[8]*m[7]*m[13] + m[12]*m[5]*m[11] - m[12]*m[7]*m[9];
    inv[12] = -m[4]*m[9]*m[14] + m[4]*m[10]*m[13] + m[8]*m[5]*m[14]
            - m[8]*m[6]*m[13] - m[12]*m[5]*m[10] + m[12]*m[6]*m[9];
    inv[1] = -m[1]*m[10]*m[15] + m[1]*m[11]*m[14] + m[9]*m[2]*m[15]
           - m[9]*m[3]*m[14] - m[13]*m[2]*m[11] + m[13]*m[3]*m[10];
    inv[5] = m[0]*m[10]*m[15] - m[0]*m[11]*m[14] - m[8]*m[2]*m[15]
           + m[8]*m[3]*m[14] + m[12]*m[2]*m[11] - m[12]*m[3]*m[10];
    inv[9] = -m[0]*m[9]*m[15] + m[0]*m[11]*m[13] + m[8]*m[1]*m[15]
           - m[8]*m[3]*m[13] - m[12]*m[1]*m[11] + m[12]*m[3]*m[9];
    inv[13] = m[0]*m[9]*m[14] - m[0]*m[10]*m[13] - m[8]*m[1]*m[14]
            + m[8]*m[2]*m[13] + m[12]*m[1]*m[10] - m[12]*m[2]*m[9];
    inv[2] = m[1]*m[6]*m[15] - m[1]*m[7]*m[14] - m[5]*m[2]*m[15]
           + m[5]*m[3]*m[14] + m[13]*m[2]*m[7] - m[13]*m[3]*m[6];
    inv[6] = -m[0]*m[6]*m[15] + m[0]*m[7]*m[14] + m[4]*m[2]*m[15]
           - m[4]*m[3]*m[14] - m[12]*m[2]*m[7] + m[12]*m[3]*m[6];
    inv[10] = m[0]*m[5]*m[15] - m[0]*m[7]*m[13] - m[4]*m[1]*m[15]
            + m[4]*m[3]*m[13] + m[12]*m[1]*m[7] - m[12]*m[3]*m[5];
    inv[14] = -m[0]*m[5]*m[14] + m[0]*m[6]*m[13] + m[4]*m[1]*m[14]
            - m[4]*m[2]*m[13] - m[12]*m[1]*m[6] + m[12]*m[2]*m[5];
    inv[3] = -m[1]*m[6]*m[11] + m[1]*m[7]*m[10] + m[5]*m[2]*m[11]
           - m[5]*m[3]*m[10] - m[9]*m[2]*m[7] + m[9]*m[3]*m[6];
    inv[7] = m[0]*m[6]*m[11] - m[0]*m[7]*m[10] - m[4]*m[2]*m[11]
           + m[4]*m[3]*m[10] + m[8]*m[2]*m[7] - m[8]*m[3]*m[6];
    inv[11] = -m[0]*m[5]*m[11] + m[0]*m[7]*m[9] + m[4]*m[1]*m[11]
            - m[4]*m[3]*m[9] - m[8]*m[1]*m[7] + m[8]*m[3]*m[5];
    inv[15] = m[0]*m[5]*m[10] - m[0]*m[6]*m[9] - m[4]*m[1]*m[10]
            + m[4]*m[2]*m[9] + m[8]*m[1]*m[6] - m[8]*m[2]*m[5];
    det = m[0]*inv[0] + m[1]*inv[4] + m[2]*inv[8] + m[3]*inv[12];
    if (det == 0.0f)
        return 0;
    det = 1.0f / det;
    for (int i = 0; i < 16; i++)
        out[i] = inv[i] * det;
    return 1;
}

static void vec_cross(float *r, const float *a, const float *b)
{
    r[0] = a[1]*b[2] - a[2]*b[1];
    r[1] = a[2]*b[0] - a[0]*b[2];
    r[2] = a[0]*b[1] - a[1]*b[0];
}

static float vec_dot(const float *a, const float *b)
{
    return a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
}

static void vec_normalize(float *v)
{
    float l = sqrtf(vec_dot(v, v));
    if (l > 0.0f) {
        v[0] /= l; v[1] /= l; v[2] /= l;
    }
}

static void mat_look_at(float *m, const float *eye, const float *centre,
                        const float *up)
{
    float f[3] = {centre[0]-eye[0], centre[1]-eye[1], centre[2]-eye[2]};
    float s[3], u[3];
    vec_normalize(f);
    vec_cross(s, f, up);
    vec_normalize(s);
    vec_cross(u, s, f);
    mat_identity(m);
    m[0] = s[0];  m[4] = s[1];  m[8] = s[2];
    m[1] = u[0];  m[5] = u[1];  m[9] = u[2];
    m[2] = -f[0]; m[6] = -f[1]; m[10] = -f[2];
    m[12] = -vec_dot(s, eye);
    m[13] = -vec_dot(u, eye);
    m[14] = vec_dot(f, eye);
}

static void mat_perspective(float *m, float fovy_rad, float aspect,
                            float znear, float zfar)
{
    float f = 1.0f / tanf(fovy_rad / 2.0f);
    for (int i = 0; i < 16; i++)
        m[i] = 0.0f;
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (zfar + znear) / (znear - zfar);
    m[11] = -1.0f;
    m[14] = 2.0f * zfar * znear / (znear - zfar);
}

/* ------------------------------------------------------------------ */
/* normals from three points (sheet 1.3 - 1.4)                         */
/* ------------------------------------------------------------------ */

/* U = A - B, V = B - C, N = U x V (the inward-normals mistake: V x U) */
static void CalcNormal(const float *A, const float *B, const float *C,
                       float *N)
{
    float U[3] = {A[0]-B[0], A[1]-B[1], A[2]-B[2]};
    float V[3] = {B[0]-C[0], B[1]-C[1], B[2]-C[2]};
    if (mistake == M_INWARD_NORMALS)
        vec_cross(N, V, U);
    else
        vec_cross(N, U, V);
}

static float vec_length(const float *v)
{
    return sqrtf(vec_dot(v, v));
}

/* ------------------------------------------------------------------ */
/* meshes                                                              */
/* ------------------------------------------------------------------ */

/* a vertex: position, colour, normal (attribute locations 0, 1, 2) */
typedef struct {
    float *data;      /* 9 floats per vertex */
    int count;
    int cap;
} mesh;

static void mesh_add(mesh *m, const float *p, const float *c, const float *n)
{
    if (m->count == m->cap) {
        m->cap = m->cap ? m->cap * 2 : 64;
        m->data = realloc(m->data, (size_t)m->cap * 9 * sizeof(float));
        if (!m->data) {
            fprintf(stderr, "out of memory\n");
            exit(1);
        }
    }
    float *d = m->data + (size_t)m->count * 9;
    d[0] = p[0]; d[1] = p[1]; d[2] = p[2];
    d[3] = c[0]; d[4] = c[1]; d[5] = c[2];
    d[6] = n[0]; d[7] = n[1]; d[8] = n[2];
    m->count++;
}

/* a quad v1 v2 v3 v4 (counter-clockwise seen from outside) as two
 * triangles, all four vertices sharing one normal */
static void mesh_quad(mesh *m, const float *v1, const float *v2,
                      const float *v3, const float *v4, const float *col,
                      const float *n)
{
    mesh_add(m, v1, col, n);
    mesh_add(m, v2, col, n);
    mesh_add(m, v3, col, n);
    mesh_add(m, v1, col, n);
    mesh_add(m, v3, col, n);
    mesh_add(m, v4, col, n);
}

static void make_cube(mesh *m, float size, const float *col)
{
    float h = size / 2.0f;
    /* six faces, corners counter-clockwise seen from outside */
    const float f[6][4][3] = {
        {{ h,-h, h}, { h,-h,-h}, { h, h,-h}, { h, h, h}},   /* +X */
        {{-h,-h,-h}, {-h,-h, h}, {-h, h, h}, {-h, h,-h}},   /* -X */
        {{-h, h, h}, { h, h, h}, { h, h,-h}, {-h, h,-h}},   /* +Y */
        {{-h,-h,-h}, { h,-h,-h}, { h,-h, h}, {-h,-h, h}},   /* -Y */
        {{-h,-h, h}, { h,-h, h}, { h, h, h}, {-h, h, h}},   /* +Z */
        {{ h,-h,-h}, {-h,-h,-h}, {-h, h,-h}, { h, h,-h}},   /* -Z */
    };
    for (int i = 0; i < 6; i++) {
        float n[3];
        CalcNormal(f[i][0], f[i][1], f[i][2], n);
        vec_normalize(n);
        mesh_quad(m, f[i][0], f[i][1], f[i][2], f[i][3], col, n);
    }
}

/* point on ring i at angle step j */
static void egg_point(float *p, float a, float b, int stacks, int slices,
                      int i, int j)
{
    float x = -a + 2.0f * a * (float)i / (float)stacks;
    if (i == stacks)
        x = a;
    float r2 = a * a - x * x;
    float r = r2 > 0.0f ? sqrtf(r2) * b / a : 0.0f;
    float phi = 2.0f * (float)M_PI * (float)(j % slices) / (float)slices;
    p[0] = x;
    p[1] = r * cosf(phi);
    p[2] = r * sinf(phi);
}

/* sheet 1.5: rings along X, circles in the YZ plane, quads v1 v2 v3 v4 */
static void MakeEgg(mesh *m, float a, float b, int stacks, int slices,
                    const float *col)
{
    for (int i = 0; i < stacks; i++)
        for (int j = 0; j < slices; j++) {
            float v1[3], v2[3], v3[3], v4[3];
            egg_point(v1, a, b, stacks, slices, i, j);
            egg_point(v2, a, b, stacks, slices, i, j + 1);
            egg_point(v3, a, b, stacks, slices, i + 1, j + 1);
            egg_point(v4, a, b, stacks, slices, i + 1, j);
            /* the normal from three of the quad's vertices; at the poles
             * two of them coincide, so take the triple that is not
             * degenerate (the sheet's Normalize would leave a short,
             * wrong normal there) */
            const float *q[4] = {v1, v2, v3, v4};
            float best[3] = {0.0f, 0.0f, 0.0f};
            float best_len = -1.0f;
            for (int k = 0; k < 4; k++) {
                float n[3];
                CalcNormal(q[k], q[(k + 1) % 4], q[(k + 2) % 4], n);
                float l = vec_length(n);
                if (l > best_len) {
                    best_len = l;
                    best[0] = n[0]; best[1] = n[1]; best[2] = n[2];
                }
            }
            vec_normalize(best);
            mesh_quad(m, v1, v2, v3, v4, col, best);
        }
}

/* ------------------------------------------------------------------ */
/* shaders                                                             */
/* ------------------------------------------------------------------ */

static const char *lit_vs_head =
    "#version 330\n"
    "uniform mat4 projectionMatrix;\n"
    "uniform mat4 modelViewMatrix;\n"
    "uniform mat4 normalMatrix;\n"
    "layout (location = 0) in vec3 inPosition;\n"
    "layout (location = 1) in vec3 inColor;\n"
    "layout (location = 2) in vec3 inNormal;\n"
    "smooth out vec3 vNormal;\n"
    "smooth out vec4 kolorek;\n"
    "void main()\n"
    "{\n"
    "    gl_Position = projectionMatrix*modelViewMatrix*vec4(inPosition, 1.0);\n";

static const char *lit_vs_normal_ok =
    "    vec4 vRes = normalMatrix*vec4(inNormal, 0.0);\n"
    "    vNormal = vRes.xyz;\n";

static const char *lit_vs_normal_bad =   /* mistake: no normal matrix */
    "    vNormal = inNormal;\n";

static const char *lit_vs_tail =
    "    kolorek = vec4(inColor, 1.0);\n"
    "}\n";

static const char *lit_fs_head =
    "#version 330\n"
    "uniform vec3 LightColor;\n"
    "uniform vec3 LightDirection;\n"
    "uniform float LightAmbient;\n"
    /* the sheet writes "in vec4 kolorek;" here, but GLSL 3.30 wants the
     * interpolation qualifiers of both stages to match (Mesa refuses to
     * link), so "smooth" like in the vertex shader */
    "smooth in vec4 kolorek;\n"
    "smooth in vec3 vNormal;\n"
    "out vec4 outputColor;\n"
    "void main()\n"
    "{\n";

static const char *unlit_vs =
    "#version 330\n"
    "uniform mat4 projectionMatrix;\n"
    "uniform mat4 modelViewMatrix;\n"
    "layout (location = 0) in vec3 inPosition;\n"
    "layout (location = 1) in vec3 inColor;\n"
    "smooth out vec4 kolorek;\n"
    "void main()\n"
    "{\n"
    "    gl_Position = projectionMatrix*modelViewMatrix*vec4(inPosition, 1.0);\n"
    "    kolorek = vec4(inColor, 1.0);\n"
    "}\n";

static const char *unlit_fs =
    "#version 330\n"
    "smooth in vec4 kolorek;\n"
    "out vec4 outputColor;\n"
    "void main()\n"
    "{\n"
    "    outputColor = kolorek;\n"
    "}\n";

static GLuint compile(GLenum type, const char *src)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "shader compile error:\n%s\n%s\n", log, src);
        exit(1);
    }
    return s;
}

static GLuint link_program(const char *vs, const char *fs)
{
    GLuint p = glCreateProgram();
    GLuint v = compile(GL_VERTEX_SHADER, vs);
    GLuint f = compile(GL_FRAGMENT_SHADER, fs);
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        fprintf(stderr, "program link error:\n%s\n", log);
        exit(1);
    }
    glDeleteShader(v);
    glDeleteShader(f);
    return p;
}

static GLuint make_lit_program(void)
{
    char vs[2048], fs[2048];
    snprintf(vs, sizeof vs, "%s%s%s", lit_vs_head,
             mistake == M_NORMAL_MATRIX ? lit_vs_normal_bad : lit_vs_normal_ok,
             lit_vs_tail);
    const char *body;
    switch (mistake) {
    case M_LIGHT_SIGN:
        body =
            "    float LightDiffuse = max(0.0, dot(normalize(vNormal), LightDirection));\n"
            "    outputColor = kolorek*vec4(LightColor*(LightAmbient+LightDiffuse),1.0);\n";
        break;
    case M_ABS_MAX:
        body =
            "    float LightDiffuse = abs(dot(normalize(vNormal), -LightDirection));\n"
            "    outputColor = kolorek*vec4(LightColor*(LightAmbient+LightDiffuse),1.0);\n";
        break;
    case M_NO_AMBIENT:
        body =
            "    float LightDiffuse = max(0.0, dot(normalize(vNormal), -LightDirection));\n"
            "    outputColor = kolorek*vec4(LightColor*(LightDiffuse),1.0);\n";
        break;
    case M_AMBIENT_ONLY:
        body =
            "    outputColor = kolorek*vec4(LightColor*(LightAmbient),1.0);\n";
        break;
    default:
        body =
            "    float LightDiffuse = max(0.0, dot(normalize(vNormal), -LightDirection));\n"
            "    outputColor = kolorek*vec4(LightColor*(LightAmbient+LightDiffuse),1.0);\n";
        break;
    }
    snprintf(fs, sizeof fs, "%s%s}\n", lit_fs_head, body);
    return link_program(vs, fs);
}

/* ------------------------------------------------------------------ */
/* GL objects                                                          */
/* ------------------------------------------------------------------ */

typedef struct {
    GLuint vao, vbo;
    GLsizei count;
    GLenum mode;
} globject;

static void upload(globject *o, const mesh *m, GLenum mode)
{
    glGenVertexArrays(1, &o->vao);
    glBindVertexArray(o->vao);
    glGenBuffers(1, &o->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, o->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)m->count * 9 * sizeof(float)),
                 m->data, GL_STATIC_DRAW);
    GLsizei stride = 9 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          (void *)(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                          (void *)(6 * sizeof(float)));
    glBindVertexArray(0);
    o->count = m->count;
    o->mode = mode;
}

static void draw_object(const globject *o)
{
    glBindVertexArray(o->vao);
    glDrawArrays(o->mode, 0, o->count);
    glBindVertexArray(0);
}

/* ------------------------------------------------------------------ */
/* scene                                                               */
/* ------------------------------------------------------------------ */

static GLuint lit_prog, unlit_prog;
static GLint u_lit_proj, u_lit_mv, u_lit_nm, u_light_color, u_light_dir,
    u_light_ambient;
static GLint u_unlit_proj, u_unlit_mv;
static globject axes_obj, solid_obj;

static void PrepareObjects(void)
{
    lit_prog = make_lit_program();
    unlit_prog = link_program(unlit_vs, unlit_fs);
    /* look the uniform locations up once (not every frame) */
    u_lit_proj = glGetUniformLocation(lit_prog, "projectionMatrix");
    u_lit_mv = glGetUniformLocation(lit_prog, "modelViewMatrix");
    u_lit_nm = glGetUniformLocation(lit_prog, "normalMatrix");
    u_light_color = glGetUniformLocation(lit_prog, "LightColor");
    u_light_dir = glGetUniformLocation(lit_prog, "LightDirection");
    u_light_ambient = glGetUniformLocation(lit_prog, "LightAmbient");
    u_unlit_proj = glGetUniformLocation(unlit_prog, "projectionMatrix");
    u_unlit_mv = glGetUniformLocation(unlit_prog, "modelViewMatrix");

    mesh axes = {0};
    const float o[3] = {0, 0, 0}, zero[3] = {0, 0, 0};
    const float L = 3.0f;
    const float px[3] = {L, 0, 0}, py[3] = {0, L, 0}, pz[3] = {0, 0, L};
    const float red[3] = {1, 0, 0}, green[3] = {0, 1, 0}, blue[3] = {0, 0, 1};
    mesh_add(&axes, o, red, zero);
    mesh_add(&axes, px, red, zero);
    mesh_add(&axes, o, green, zero);
    mesh_add(&axes, py, green, zero);
    mesh_add(&axes, o, blue, zero);
    mesh_add(&axes, pz, blue, zero);
    upload(&axes_obj, &axes, GL_LINES);
    free(axes.data);

    mesh solid = {0};
    if (use_egg)
        MakeEgg(&solid, egg_a, egg_b, egg_stacks, egg_slices, object_color);
    else
        make_cube(&solid, cube_size, object_color);
    upload(&solid_obj, &solid, GL_TRIANGLES);
    free(solid.data);
}

static float deg2rad(float d)
{
    if (mistake == M_RADIANS)
        return d;               /* mistake: degrees used as radians */
    return d * (float)M_PI / 180.0f;
}

static void Draw(int fb_w, int fb_h)
{
    glViewport(0, 0, fb_w, fb_h);
    glClearColor(clear_color[0], clear_color[1], clear_color[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    float proj[16], view[16];
    mat_perspective(proj, fovy * (float)M_PI / 180.0f,
                    (float)fb_w / (float)(fb_h > 0 ? fb_h : 1), 0.1f, 100.0f);
    const float eye[3] = {5, 5, 5}, centre[3] = {0, 0, 0}, up[3] = {0, 1, 0};
    mat_look_at(view, eye, centre, up);

    /* axes: unlit, in the viewer's frame */
    if (draw_axes) {
        glUseProgram(unlit_prog);
        glUniformMatrix4fv(u_unlit_proj, 1, GL_FALSE, proj);
        glUniformMatrix4fv(u_unlit_mv, 1, GL_FALSE, view);
        draw_object(&axes_obj);
    }

    /* object */
    float rx[16], ry[16], mTransform[16], mv[16], inv[16], nm[16];
    mat_rotate_x(rx, deg2rad(rot_x));
    mat_rotate_y(ry, deg2rad(rot_y));
    if (mistake == M_ROTATION_ORDER)
        mat_mul(mTransform, ry, rx);
    else
        mat_mul(mTransform, rx, ry);
    mat_mul(mv, view, mTransform);
    if (!mat_inverse(inv, mTransform))
        mat_identity(inv);
    mat_transpose(nm, inv);

    glUseProgram(lit_prog);
    glUniformMatrix4fv(u_lit_proj, 1, GL_FALSE, proj);
    glUniformMatrix4fv(u_lit_mv, 1, GL_FALSE, mv);
    glUniformMatrix4fv(u_lit_nm, 1, GL_FALSE, nm);
    glUniform3fv(u_light_color, 1, LightColor);
    glUniform3fv(u_light_dir, 1, LightDirection);
    glUniform1f(u_light_ambient, LightAmbient);
    draw_object(&solid_obj);
    glUseProgram(0);
}

static void print_the_state(void)
{
    if (print_state) {
        printf("rot_x=%g rot_y=%g ambient=%g\n", (double)rot_x, (double)rot_y,
               (double)LightAmbient);
        fflush(stdout);
    }
}

/* returns 1 if the key was one of ours */
static int KeyPressed(int key)
{
    switch (key) {
    case GLFW_KEY_UP:    rot_x += 5.0f; break;
    case GLFW_KEY_DOWN:  rot_x -= 5.0f; break;
    case GLFW_KEY_RIGHT: rot_y += 5.0f; break;
    case GLFW_KEY_LEFT:  rot_y -= 5.0f; break;
    case GLFW_KEY_F1:    LightAmbient -= 0.1f; break;
    case GLFW_KEY_F2:    LightAmbient += 0.1f; break;
    default: return 0;
    }
    return 1;
}

static void key_callback(GLFWwindow *w, int key, int scancode, int action,
                         int mods)
{
    (void)scancode;
    (void)mods;
    if (action != GLFW_PRESS)
        return;
    if (key == GLFW_KEY_ESCAPE) {
        glfwSetWindowShouldClose(w, GLFW_TRUE);
        return;
    }
    if (KeyPressed(key))
        print_the_state();
}

static int apply_keys(const char *seq)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", seq);
    for (char *t = strtok(buf, ","); t; t = strtok(NULL, ",")) {
        int key;
        if (!strcmp(t, "up")) key = GLFW_KEY_UP;
        else if (!strcmp(t, "down")) key = GLFW_KEY_DOWN;
        else if (!strcmp(t, "left")) key = GLFW_KEY_LEFT;
        else if (!strcmp(t, "right")) key = GLFW_KEY_RIGHT;
        else if (!strcmp(t, "f1")) key = GLFW_KEY_F1;
        else if (!strcmp(t, "f2")) key = GLFW_KEY_F2;
        else {
            fprintf(stderr, "unknown key in --keys: %s\n", t);
            return 0;
        }
        KeyPressed(key);
        print_the_state();
    }
    return 1;
}

/* ------------------------------------------------------------------ */
/* screenshot                                                          */
/* ------------------------------------------------------------------ */

static int write_png(const char *file, int w, int h, const unsigned char *px,
                     int flip)
{
    FILE *f = fopen(file, "wb");
    if (!f) {
        perror(file);
        return 0;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL,
                                              NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        fclose(f);
        return 0;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        return 0;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) {
        /* glReadPixels gives the bottom row first */
        int src = flip ? (h - 1 - y) : y;
        png_write_row(png, (png_const_bytep)(px + (size_t)src * (size_t)w * 3));
    }
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
    return 1;
}

/* ------------------------------------------------------------------ */
/* command line                                                        */
/* ------------------------------------------------------------------ */

static void usage(void)
{
    fprintf(stderr,
        "usage: student [options]\n"
        "  --width W --height H      window size (800x600)\n"
        "  --rotate-x DEG --rotate-y DEG\n"
        "  --ambient A               initial LightAmbient (0.5)\n"
        "  --light-color R,G,B       (1,1,1)\n"
        "  --light-dir X,Y,Z         (0,-1,0)\n"
        "  --object cube|ellipsoid   (cube)\n"
        "  --egg A,B,STACKS,SLICES   (1.3,0.7,50,10)\n"
        "  --cube-size S             side length (2)\n"
        "  --object-color R,G,B      (0,1,0 cube, 1,1,0 ellipsoid)\n"
        "  --clear-color R,G,B       (0,0,0)\n"
        "  --no-axes\n"
        "  --fovy DEG                (45)\n"
        "  --mistake NAME            normal-matrix light-sign abs-max no-ambient\n"
        "                            ambient-only inward-normals radians\n"
        "                            rotation-order\n"
        "  --shot FILE.png [--no-flip]\n"
        "  --keys up,down,left,right,f1,f2,...\n"
        "  --title T                 (\"student lab\")\n"
        "  --print-state\n");
}

static int parse3(const char *s, float *v)
{
    return sscanf(s, "%f,%f,%f", &v[0], &v[1], &v[2]) == 3;
}

static int parse_args(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
#define NEED() do { if (!v) { fprintf(stderr, "%s needs a value\n", a); return 0; } i++; } while (0)
        if (!strcmp(a, "--width")) { NEED(); win_w = atoi(v); }
        else if (!strcmp(a, "--height")) { NEED(); win_h = atoi(v); }
        else if (!strcmp(a, "--rotate-x")) { NEED(); rot_x = strtof(v, NULL); }
        else if (!strcmp(a, "--rotate-y")) { NEED(); rot_y = strtof(v, NULL); }
        else if (!strcmp(a, "--ambient")) { NEED(); LightAmbient = strtof(v, NULL); }
        else if (!strcmp(a, "--light-color")) {
            NEED();
            if (!parse3(v, LightColor)) { fprintf(stderr, "bad %s\n", a); return 0; }
        } else if (!strcmp(a, "--light-dir")) {
            NEED();
            if (!parse3(v, LightDirection)) { fprintf(stderr, "bad %s\n", a); return 0; }
        } else if (!strcmp(a, "--object")) {
            NEED();
            if (!strcmp(v, "cube")) use_egg = 0;
            else if (!strcmp(v, "ellipsoid")) use_egg = 1;
            else { fprintf(stderr, "unknown object %s\n", v); return 0; }
        } else if (!strcmp(a, "--egg")) {
            NEED();
            if (sscanf(v, "%f,%f,%d,%d", &egg_a, &egg_b, &egg_stacks,
                       &egg_slices) != 4 || egg_stacks < 1 || egg_slices < 3) {
                fprintf(stderr, "bad %s\n", a);
                return 0;
            }
        } else if (!strcmp(a, "--cube-size")) { NEED(); cube_size = strtof(v, NULL); }
        else if (!strcmp(a, "--object-color")) {
            NEED();
            if (!parse3(v, object_color)) { fprintf(stderr, "bad %s\n", a); return 0; }
            object_color_set = 1;
        } else if (!strcmp(a, "--clear-color")) {
            NEED();
            if (!parse3(v, clear_color)) { fprintf(stderr, "bad %s\n", a); return 0; }
        } else if (!strcmp(a, "--no-axes")) draw_axes = 0;
        else if (!strcmp(a, "--fovy")) { NEED(); fovy = strtof(v, NULL); }
        else if (!strcmp(a, "--mistake")) {
            NEED();
            int found = -1;
            for (int k = 0; k < (int)(sizeof mistake_names / sizeof *mistake_names); k++)
                if (!strcmp(v, mistake_names[k]))
                    found = k;
            if (found < 0) { fprintf(stderr, "unknown mistake %s\n", v); return 0; }
            mistake = found;
        } else if (!strcmp(a, "--shot")) { NEED(); shot_file = v; }
        else if (!strcmp(a, "--no-flip")) no_flip = 1;
        else if (!strcmp(a, "--keys")) { NEED(); keys_seq = v; }
        else if (!strcmp(a, "--title")) { NEED(); title = v; }
        else if (!strcmp(a, "--print-state")) print_state = 1;
        else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(); exit(0); }
        else { fprintf(stderr, "unknown option %s\n", a); usage(); return 0; }
#undef NEED
    }
    if (win_w <= 0 || win_h <= 0) {
        fprintf(stderr, "bad window size\n");
        return 0;
    }
    if (use_egg && !object_color_set) {
        object_color[0] = 1.0f; object_color[1] = 1.0f; object_color[2] = 0.0f;
    }
    return 1;
}

static void glfw_error(int code, const char *desc)
{
    fprintf(stderr, "GLFW error %d: %s\n", code, desc);
}

int main(int argc, char **argv)
{
    if (!parse_args(argc, argv))
        return 2;

    glfwSetErrorCallback(glfw_error);
    if (!glfwInit())
        return 1;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);   /* place it, then show it */

    GLFWwindow *win = glfwCreateWindow(win_w, win_h, title, NULL, NULL);
    if (!win) {
        glfwTerminate();
        return 1;
    }
    glfwSetWindowPos(win, 100, 80);
    glfwMakeContextCurrent(win);
    glfwSwapInterval(shot_file ? 0 : 1);
    glfwSetKeyCallback(win, key_callback);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_MULTISAMPLE);
    PrepareObjects();

    glfwShowWindow(win);

    if (keys_seq && !apply_keys(keys_seq)) {
        glfwTerminate();
        return 2;
    }

    int rc = 0;
    if (shot_file) {
        int fb_w = 0, fb_h = 0;
        for (int frame = 0; frame < 3; frame++) {
            glfwGetFramebufferSize(win, &fb_w, &fb_h);
            Draw(fb_w, fb_h);
            glfwSwapBuffers(win);
            glfwPollEvents();
        }
        glfwGetFramebufferSize(win, &fb_w, &fb_h);
        Draw(fb_w, fb_h);
        glFinish();
        unsigned char *px = malloc((size_t)fb_w * (size_t)fb_h * 3);
        if (!px) {
            rc = 1;
        } else {
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadBuffer(GL_BACK);
            glReadPixels(0, 0, fb_w, fb_h, GL_RGB, GL_UNSIGNED_BYTE, px);
            if (!write_png(shot_file, fb_w, fb_h, px, !no_flip))
                rc = 1;
            free(px);
        }
    } else {
        while (!glfwWindowShouldClose(win)) {
            int fb_w, fb_h;
            glfwGetFramebufferSize(win, &fb_w, &fb_h);
            Draw(fb_w, fb_h);
            glfwSwapBuffers(win);
            glfwWaitEventsTimeout(0.05);
        }
    }

    glfwDestroyWindow(win);
    glfwTerminate();
    return rc;
}
