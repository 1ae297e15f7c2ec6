// The sum of LIGHTING.md (src/core/LightModel.h is its CPU twin), shared by the fragment shader
// (per fragment) and, for Gouraud shading, the vertex shader (per vertex). Everything in world
// space. Kept consistent with the uniforms src/render/Renderer.cpp sets, which prepares each light
// (see Light) so that --terms need no branch: Lights[i].ambient is 0 without the ambient term,
// DiffuseWeight is 1 or 0, and SpecularStrength is k_s or 0.
//
// Per light, in this order: C_m * C_i * (A_i + d_i), then C_i * (k_s * s_i), each times
// att_i * spot_i (exactly 1 for a directional light). With one directional light and k_s = 0
// this is the sheet's C_m * C_l * (A_l + A_d) operation for operation, so its pictures stay
// the same bit for bit.
//
// Why the lights are unrolled, each with its kind written in: llvmpipe (Mesa's CPU driver, the one
// the tests and benchmarks run on) runs both sides of every `if` for 8 fragments at a time,
// masked, and loads an array element at a loop counter's index lane by lane. So Renderer.cpp gives
// each program a LIGHTS define that lists the scene's lights in order, one LIGHT_<KIND>(i) each;
// a point light then has no spot code, a directional light no distance, and every Lights[i] is
// read at a constant index. What else only a program can skip is a define too:
//   SPECULAR     k_s > 0 and the specular term kept (otherwise SpecularStrength is 0 anyway);
//   BLINN_PHONG  the half vector h instead of the reflected r;  TWO_SIDED  n flipped per light;
//   SHEET        one directional light and no highlight: the sheet's eq. 3 in its own order of
//                operations, C_m * C_l * (A_l + A_d), so that its pictures keep their bits; other
//                scenes sum C_i * (A_i + d_i) * att_i * spot_i and multiply by C_m once.
//   MATERIAL     MATERIALS.md's colours per term: k_a * sum C_i A_i + k_d * sum C_i d_i (each times
//                att_i * spot_i), the highlight times the colour k_s, and k_e (lit.frag, lit.vert);
//                without it k_a = k_d = C_m and k_s is grey, in the order of operations above.
//   DIFFUSE_MAP, SPECULAR_MAP, EMISSION_MAP  MATERIALS.md's maps (with MATERIAL; lit.frag samples
//                them, MAPS is defined where any is)
//   LIGHT_SIGN, REFLECT_SIGN, BACK_SPECULAR (and lit.frag's NO_RENORMALIZE, FLIPPED_V, UNLIT_TEXTURE): a student's mistake
//                drawn on purpose (--mistake, src/core/Mistake.h), never in a correct picture.
#define MAX_LIGHTS 8
#if defined(DIFFUSE_MAP) || defined(SPECULAR_MAP) || defined(EMISSION_MAP)
#define MAPS 1
#endif

struct Light {
    vec3 color;        // C_i
    float ambient;     // A_i (0 without the ambient term)
    vec3 source;       // directional: -L_i, l itself, of unit length; point, spot: P_i
    vec3 attenuation;  // point, spot: (k_c, k_l, k_q)
    vec3 axis;         // spot: -S_i, unit length, so that dot(l, axis) = dot(-l, S_i)
    vec2 spot;         // soft spot: (cos(outer), 1 / (cos(inner) - cos(outer))); hard: (cos(outer), 0)
};

uniform Light Lights[MAX_LIGHTS];
uniform vec3 Eye;
uniform float DiffuseWeight;
uniform float SpecularStrength;
uniform float Shininess;
#ifdef MATERIAL
// k_a is AmbientColor, or C_m where AMBIENT_CM is defined (not given); the same for k_d. A define,
// not a uniform weight: llvmpipe would spend half a frame's lighting on the weighted sum.
uniform vec3 AmbientColor;
uniform vec3 DiffuseColor;
uniform vec3 SpecularColor;  // k_s (0 without the specular term)
uniform vec3 Emission;       // k_e (0 without the emission term)
#ifdef AMBIENT_CM
vec3 ambientColor(vec3 materialColor) { return materialColor; }
#else
vec3 ambientColor(vec3 materialColor) { return AmbientColor; }
#endif
#ifdef DIFFUSE_CM
vec3 diffuseColor(vec3 materialColor) { return materialColor; }
#else
vec3 diffuseColor(vec3 materialColor) { return DiffuseColor; }
#endif
#endif

// One light's share, given l (unit, towards the light) and its weight att_i * spot_i: the
// material's part C_m * C_i * (A_i + d_i) into `lit`, the highlight C_i * (k_s * s_i) into `shine`
// (MATERIAL: C_i * A_i into `lit`, C_i * d_i into `diffuseLit`, C_i * k_s * s_i into `shine`).
// v is the unit vector towards the eye and nv = dot(n, v), the same for every light.
void addLight(Light light, vec3 n, vec3 l, vec3 v, float nv, float weight, vec3 materialColor, inout vec3 lit,
              inout vec3 diffuseLit, inout vec3 shine) {
#ifdef LIGHT_SIGN
    l = -l;  // the mistake light-sign, on purpose: dot(n, L) instead of dot(n, -L)
#endif
    float nl = dot(n, l);
#ifdef TWO_SIDED
    // Two-sided: n is flipped for this light where it faces away (a multiplication by -1: exact).
    float side = nl < 0.0 ? -1.0 : 1.0;
    nl *= side;
#else
    const float side = 1.0;
#endif
    float d = max(0.0, nl);
#if defined(MATERIAL)
    lit += light.color * (light.ambient * weight);
    diffuseLit += light.color * (d * DiffuseWeight * weight);
#elif defined(SHEET)
    // The sheet's eq. 3 exactly as it always was: C_m * C_l * (A_l + A_d), times weight 1.
    vec3 share = materialColor * light.color * (light.ambient + d * DiffuseWeight);
    lit += share * weight;
#else
    // C_i * ((A_i + d_i) * att_i * spot_i); lightSum multiplies the sum by C_m once.
    lit += light.color * ((light.ambient + d * DiffuseWeight) * weight);
#endif
#ifdef SPECULAR
    {
        // Both models from lv = dot(l, v) and the flipped normal's dot(n, v), without forming r or h
        // (llvmpipe would compute both sides of a branch): Phong's dot(r, v) with
        // r = 2 dot(n, l) n - l, and Blinn-Phong's dot(n, h) with h = (l + v) / length(l + v), where
        // length(l + v)^2 = 2 + 2 lv for unit l and v (0 where l = -v: no highlight, as the reference's).
        float lv = dot(l, v);
        float sideNV = side * nv;
#ifdef BLINN_PHONG
        float lengthSquared = 2.0 + 2.0 * lv;
        float base = (nl + sideNV) * (lengthSquared > 0.0 ? inversesqrt(lengthSquared) : 0.0);
#elif defined(REFLECT_SIGN)
        float base = lv - 2.0 * nl * sideNV;  // the mistake reflect-sign: dot(reflect(l, n), v)
#else
        float base = 2.0 * nl * sideNV - lv;
#endif
#ifdef BACK_SPECULAR
        float s = pow(max(0.0, base), Shininess);  // the mistake back-specular: faces turned away too
#else
        // No highlight on a face turned away from the light (a select, not a branch per fragment).
        float s = nl > 0.0 ? pow(max(0.0, base), Shininess) : 0.0;
#endif
#ifdef MATERIAL
        shine += light.color * (SpecularColor * (s * weight));
#else
        shine += light.color * (SpecularStrength * s * weight);
#endif
    }
#endif
}

// The kinds of positionalLight, constants once LIGHTS has written the call.
const int POINT = 0, SPOT = 1, HARD_SPOT = 2;  // HARD_SPOT: inner == outer, spot_i a step

// A point or spot light's l, att_i and spot_i at world point p, then its share (addLight).
void positionalLight(Light light, int kind, vec3 p, vec3 n, vec3 v, float nv, vec3 materialColor, inout vec3 lit,
                     inout vec3 diffuseLit, inout vec3 shine) {
    vec3 toLight = light.source - p;
    float distanceSquared = dot(toLight, toLight);
    // A light at p itself: l = 0, as the reference's (instead of NaN).
    float inverse = distanceSquared > 0.0 ? inversesqrt(distanceSquared) : 0.0;
    vec3 l = toLight * inverse;
    float distance = distanceSquared * inverse;
    vec3 k = light.attenuation;
    float weight = 1.0 / (k.x + distance * (k.y + distance * k.z));
    if (kind != POINT) {
        float c = dot(l, light.axis);  // dot(-l, S_i)
        weight *= kind == HARD_SPOT ? (c >= light.spot.x ? 1.0 : 0.0)
                                    : clamp((c - light.spot.x) * light.spot.y, 0.0, 1.0);
    }
    addLight(light, n, l, v, nv, weight, materialColor, lit, diffuseLit, shine);
}

// The unclamped sum at world point p with unit normal n, light by light in the scene's order, in
// parts (see addLight): without MATERIAL `lit` is the material's part and `diffuseLit` unused;
// with it `lit` is sum C_i A_i, `diffuseLit` sum C_i d_i (each times att_i * spot_i), for
// lightSum or a per-vertex pisanka to multiply by k_a and k_d.
void lightParts(vec3 p, vec3 n, vec3 materialColor, out vec3 lit, out vec3 diffuseLit, out vec3 shine) {
    lit = vec3(0.0);
    diffuseLit = vec3(0.0);
    shine = vec3(0.0);
    vec3 v = normalize(Eye - p);
    float nv = dot(n, v);
#define LIGHT_DIRECTIONAL(i) addLight(Lights[i], n, Lights[i].source, v, nv, 1.0, materialColor, lit, diffuseLit, shine);
#define LIGHT_POINT(i) positionalLight(Lights[i], POINT, p, n, v, nv, materialColor, lit, diffuseLit, shine);
#define LIGHT_SPOT(i) positionalLight(Lights[i], SPOT, p, n, v, nv, materialColor, lit, diffuseLit, shine);
#define LIGHT_HARD_SPOT(i) positionalLight(Lights[i], HARD_SPOT, p, n, v, nv, materialColor, lit, diffuseLit, shine);
    LIGHTS
#if !defined(SHEET) && !defined(MATERIAL)
    lit *= materialColor;
#endif
}

// The unclamped sum without k_e, in two parts: the lit colour and the highlight.
void lightSum(vec3 p, vec3 n, vec3 materialColor, out vec3 lit, out vec3 shine) {
    vec3 diffuseLit;
    lightParts(p, n, materialColor, lit, diffuseLit, shine);
#ifdef MATERIAL
    lit = ambientColor(materialColor) * lit + diffuseColor(materialColor) * diffuseLit;
#endif
}
