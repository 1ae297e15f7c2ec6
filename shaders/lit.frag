// The lighting of LIGHTING.md per fragment in world space (shaders/lighting.glsl holds the sum;
// src/core/LightModel.h is its CPU twin), then C_out = C_f^(1 / gamma). With the defaults (one
// directional light, k_s = 0, gamma 1) it is the sheet's C_f = C_m * C_l * (A_l + A_d) (eq. 3;
// the ambient stage has no diffuse term: eq. 1), bit for bit.
//
// GOURAUD: the sum comes from the vertex shader (see lit.vert), interpolated; gamma is still
// applied here, per fragment, after interpolation. GAMMA: gamma != 1.
in vec3 vNormal;
in vec3 vPosition;
in vec3 kolorek;
in vec2 vSurface;
in float vRho;
#ifdef GOURAUD
#ifdef ORNAMENT
in vec3 vFactor;
#ifdef MATERIAL
in vec3 vDiffuseFactor;
#endif
in vec3 vHighlight;
#else
in vec3 vColor;
#endif
#endif

#ifdef GAMMA
// gamma != 1 only: gamma 1 has a program without the pow (pow(x, 1.0) is not exact on every GPU,
// and llvmpipe would run the pow of an `if` not taken as well).
uniform float InverseGamma;  // 1 / gamma
#endif

out vec4 fragColor;

#ifdef ORNAMENT
// C_m on a pisanka: generated for its pattern (src/render/OrnamentShader.cpp), appended last.
vec3 ornamentColor(vec3 baseColor, float s, float t, float rho);
#endif

void main() {
#ifdef ORNAMENT
    vec3 materialColor = ornamentColor(kolorek, vSurface.x, vSurface.y, vRho);
#else
    vec3 materialColor = kolorek;  // no ornament: a program of its own, without the motif loop
#endif
#ifdef GOURAUD
#if defined(ORNAMENT) && defined(MATERIAL)
    vec3 color = clamp(Emission + ambientColor(materialColor) * vFactor + diffuseColor(materialColor) * vDiffuseFactor +
                       vHighlight, 0.0, 1.0);
#elif defined(ORNAMENT)
    vec3 color = clamp(materialColor * vFactor + vHighlight, 0.0, 1.0);
#else
    vec3 color = vColor;  // clamped per vertex
#endif
#else
    vec3 lit, shine;
    // Interpolation shortens the normal between vertices: renormalise before the dot products.
#ifdef NO_RENORMALIZE
    lightSum(vPosition, vNormal, materialColor, lit, shine);  // the mistake no-renormalize, on purpose
#else
    lightSum(vPosition, normalize(vNormal), materialColor, lit, shine);
#endif
#ifdef MATERIAL
    vec3 color = clamp(Emission + lit + shine, 0.0, 1.0);
#else
    vec3 color = clamp(lit + shine, 0.0, 1.0);
#endif
#endif
#ifdef GAMMA
    color = pow(color, vec3(InverseGamma));
#endif
    fragColor = vec4(color, 1.0);
}
