// The lighting of LIGHTING.md per fragment in world space (shaders/lighting.glsl holds the sum;
// src/core/LightModel.h is its CPU twin), then C_out = C_f^(1 / gamma). With the defaults (one
// directional light, k_s = 0, gamma 1) it is the sheet's C_f = C_m * C_l * (A_l + A_d) (eq. 3;
// the ambient stage has no diffuse term: eq. 1), bit for bit.
//
// GOURAUD: the sum comes from the vertex shader (see lit.vert), interpolated; gamma is still
// applied here, per fragment, after interpolation. GAMMA: gamma != 1. MAPS (MATERIALS.md): the
// diffuse, specular and emission maps sampled at (u, v) = (t, s) * repeat: k_e + E + D * (k_a sums +
// k_d sums) + S * highlight per fragment, k_e + E + D * P + S * H per vertex.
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
#elif defined(MAPS)
in vec3 vLit;        // P of MATERIALS.md: clamp(sum of the untextured k_a A_i + k_d d_i), per vertex
in vec3 vHighlight;  // H: clamp(sum of k_s s_i), per vertex
#else
in vec3 vColor;
#endif
#endif

#ifdef MAPS
// MATERIALS.md's maps at (u, v) = (t, s) of the surface coordinates, repeated; each unit's wrap
// and filter are the texture's own (src/render/MapTexture.cpp).
uniform vec2 TextureRepeat;
uniform float EmissionMapWeight;  // 1, or 0 without the emission term
#endif
#ifdef DIFFUSE_MAP
uniform sampler2D DiffuseMap;
#endif
#ifdef SPECULAR_MAP
uniform sampler2D SpecularMap;
#endif
#ifdef EMISSION_MAP
uniform sampler2D EmissionMap;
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
#ifdef MAPS
#ifdef FLIPPED_V
    vec2 uv = vec2(vSurface.y, 1.0 - vSurface.x) * TextureRepeat;  // the mistake flipped-v, on purpose
#else
    vec2 uv = vSurface.yx * TextureRepeat;
#endif
#ifdef DIFFUSE_MAP
    vec3 D = texture(DiffuseMap, uv).rgb;
#else
    const vec3 D = vec3(1.0);
#endif
#ifdef SPECULAR_MAP
    vec3 S = texture(SpecularMap, uv).rgb;
#else
    const vec3 S = vec3(1.0);
#endif
#ifdef EMISSION_MAP
    vec3 E = texture(EmissionMap, uv).rgb * EmissionMapWeight;
#else
    const vec3 E = vec3(0.0);
#endif
#endif
#ifdef ORNAMENT
    vec3 materialColor = ornamentColor(kolorek, vSurface.x, vSurface.y, vRho);
#else
    vec3 materialColor = kolorek;  // no ornament: a program of its own, without the motif loop
#endif
#ifdef GOURAUD
#if defined(ORNAMENT) && defined(MAPS)
    // C_m varies inside the triangle: the light's parts interpolated, P left unclamped.
    vec3 color = clamp(Emission + E + D * (ambientColor(materialColor) * vFactor + diffuseColor(materialColor) * vDiffuseFactor) +
                       S * vHighlight, 0.0, 1.0);
#elif defined(MAPS)
    vec3 color = clamp(Emission + E + D * vLit + S * vHighlight, 0.0, 1.0);
#elif defined(ORNAMENT) && defined(MATERIAL)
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
    vec3 n = vNormal;  // the mistake no-renormalize, on purpose
#else
    vec3 n = normalize(vNormal);
#endif
#ifdef MAPS
    vec3 diffuseLit;
    lightParts(vPosition, n, materialColor, lit, diffuseLit, shine);
    vec3 color = clamp(Emission + E + D * (ambientColor(materialColor) * lit + diffuseColor(materialColor) * diffuseLit) +
                       S * shine, 0.0, 1.0);
#else
    lightSum(vPosition, n, materialColor, lit, shine);
#endif
#if defined(MAPS)
#elif defined(MATERIAL)
    vec3 color = clamp(Emission + lit + shine, 0.0, 1.0);
#else
    vec3 color = clamp(lit + shine, 0.0, 1.0);
#endif
#endif
#ifdef UNLIT_TEXTURE
    color = D;  // the mistake unlit-texture, on purpose: the texel as the colour
#endif
#ifdef GAMMA
    color = pow(color, vec3(InverseGamma));
#endif
    fragColor = vec4(color, 1.0);
}
