// The sheet's vertex shader: positions to clip space, normals to world space by the normal
// matrix transpose(inverse(model)) (eq. 5), the world position for LIGHTING.md's point and spot
// lights and the eye, colour and surface coordinates passed on.
//
// GOURAUD (--shading vertex): LIGHTING.md's sum is evaluated here, per vertex, with the vertex's
// normal and position (shaders/lighting.glsl), and the fragment shader interpolates it
// (perspective-correct, GL's default). Without an ornament that is the vertex's clamped C_f. On
// a pisanka C_m varies inside a triangle (the ornament is generated per fragment), so the vertex
// passes on the two parts that do not depend on C_m instead: the light factor
// sum_i att_i * spot_i * C_i * (A_i + d_i) and the highlight sum_i att_i * spot_i * C_i * k_s * s_i
// (each with the chosen terms), and the fragment forms C_f = clamp(C_m * factor + highlight).
// With MATERIALS.md's colours (MATERIAL) the pisanka's vertex passes the ambient and diffuse sums
// apart (k_a and k_d may differ); with maps (MAPS, no ornament) it passes P, the lit part with the
// untextured colours, and H, the highlight, each clamped, for the fragment's texels.
layout(location = POSITION_LOCATION) in vec3 position;
layout(location = COLOR_LOCATION) in vec3 color;
layout(location = NORMAL_LOCATION) in vec3 normal;
layout(location = SURFACE_LOCATION) in vec2 surface;

uniform mat4 projectionMatrix;
uniform mat4 modelViewMatrix;
uniform mat3 normalMatrix;
uniform mat4 modelMatrix;

out vec3 vNormal;
out vec3 vPosition;  // world space
out vec3 kolorek;
out vec2 vSurface;
out float vRho;
#ifdef GOURAUD
#ifdef ORNAMENT
out vec3 vFactor;
#ifdef MATERIAL
out vec3 vDiffuseFactor;  // MATERIAL: vFactor is sum C_i A_i, this sum C_i d_i (lighting.glsl's lightParts)
#endif
out vec3 vHighlight;
#elif defined(MAPS)
out vec3 vLit;  // MATERIALS.md's P and H, for the fragment's texels (lit.frag)
out vec3 vHighlight;
#else
out vec3 vColor;
#endif
#endif

void main() {
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    vNormal = normalMatrix * normal;
    vPosition = (modelMatrix * vec4(position, 1.0)).xyz;
    kolorek = color;
    vSurface = surface;
    vRho = length(position.yz);
#ifdef GOURAUD
    vec3 lit, shine;
#if defined(ORNAMENT) && defined(MATERIAL)
    lightParts(vPosition, normalize(vNormal), vec3(1.0), vFactor, vDiffuseFactor, vHighlight);
#elif defined(ORNAMENT)
    lightSum(vPosition, normalize(vNormal), vec3(1.0), lit, shine);
    vFactor = lit;
    vHighlight = shine;
#elif defined(MAPS)
    lightSum(vPosition, normalize(vNormal), color, lit, shine);
    vLit = clamp(lit, 0.0, 1.0);
    vHighlight = clamp(shine, 0.0, 1.0);
#elif defined(MATERIAL)
    lightSum(vPosition, normalize(vNormal), color, lit, shine);
    vColor = clamp(Emission + lit + shine, 0.0, 1.0);
#else
    lightSum(vPosition, normalize(vNormal), color, lit, shine);
    vColor = clamp(lit + shine, 0.0, 1.0);
#endif
#endif
}
