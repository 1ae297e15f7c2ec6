#include "core/RayCast.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>

namespace lightlab::core {

std::optional<RayHit> castPixel(const Mesh& mesh, const SceneState& s, int x, int y) {
    // Unproject the pixel's centre at the near and far planes into object space.
    const glm::mat4 model = modelMatrix(s);
    const glm::mat4 toObject = glm::inverse(projectionMatrix(s.width, s.height, s.zoom) * viewMatrix(s.eye) * model);
    const float ndcX = (float(x) + 0.5f) / float(s.width) * 2.0f - 1.0f;
    const float ndcY = 1.0f - (float(y) + 0.5f) / float(s.height) * 2.0f;
    const glm::vec4 nearPoint = toObject * glm::vec4(ndcX, ndcY, -1.0f, 1.0f);
    const glm::vec4 farPoint = toObject * glm::vec4(ndcX, ndcY, 1.0f, 1.0f);
    const glm::dvec3 origin = glm::dvec3(nearPoint) / double(nearPoint.w);
    const glm::dvec3 direction = glm::normalize(glm::dvec3(farPoint) / double(farPoint.w) - origin);

    std::optional<RayHit> best;
    double bestT = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t + 2 < mesh.indices.size() && mesh.primitive == Primitive::Triangles; t += 3) {
        // Moller-Trumbore, in double; only front faces (the renderer culls back faces).
        const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                         c = mesh.vertices[mesh.indices[t + 2]].position;
        const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(direction, e2);
        const double det = glm::dot(e1, p);
        if (det <= 0.0) continue;  // det = -dot(direction, e1 x e2): <= 0 is a back face or edge-on
        const glm::dvec3 q = origin - a;
        const double u = glm::dot(q, p) / det;
        if (u < 0.0 || u > 1.0) continue;
        const glm::dvec3 r = glm::cross(q, e1);
        const double v = glm::dot(direction, r) / det;
        if (v < 0.0 || u + v > 1.0) continue;
        const double along = glm::dot(e2, r) / det;
        if (along <= 0.0 || along >= bestT) continue;
        bestT = along;
        RayHit hit;
        hit.triangle = t / 3;
        hit.barycentric = glm::vec3(float(1.0 - u - v), float(u), float(v));
        best = hit;
    }
    if (!best) return std::nullopt;
    RayHit& hit = *best;
    glm::vec3 normal(0.0f);
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = mesh.vertices[mesh.indices[3 * hit.triangle + std::size_t(k)]];
        hit.objectPosition += hit.barycentric[k] * v.position;
        normal += hit.barycentric[k] * v.normal;
        hit.surface += hit.barycentric[k] * v.surface;
        hit.color += hit.barycentric[k] * v.color;
    }
    hit.objectNormal = glm::normalize(normal);
    hit.worldPosition = glm::vec3(model * glm::vec4(hit.objectPosition, 1.0f));
    return best;
}

SurfaceInput mappedInput(SurfaceInput in, const MapSamples& maps) {
    const glm::dvec3 ka = in.ka(), kd = in.kd(), ks = in.ks();
    if (maps.diffuse) {
        in.ambientColor = ka * maps.diffuse->value;
        in.diffuseColor = kd * maps.diffuse->value;
    }
    if (maps.specular) in.specularColor = ks * maps.specular->value;
    if (maps.emission) in.emission += maps.emission->value;
    return in;
}

MapSamples sampleMaps(const SceneState& s, glm::vec2 surface) {
    MapSamples m;
    const Textures& t = s.textures;
    m.uv = glm::dvec2(surface.y, surface.x) * glm::dvec2(t.repeat);
    const TextureFilter filter = t.filter == TextureFilter::Nearest ? TextureFilter::Nearest : TextureFilter::Linear;
    const auto sample = [&](const TextureMap& map) -> std::optional<TextureSample> {
        if (!map) return std::nullopt;
        return sampleTexture(*map.image, m.uv, filter, t.wrap, s.gamma);
    };
    m.diffuse = sample(t.diffuse);
    m.specular = sample(t.specular);
    m.emission = sample(t.emission);
    return m;
}

PixelExplanation explainHit(const SceneState& s, const RayHit& hit) {
    PixelExplanation e;
    e.materialColor = hit.color;
    if (const Ornament* o = s.ornament()) {
        const float rho = std::hypot(hit.objectPosition.y, hit.objectPosition.z);
        e.ornamentLayer = coveringLayer(*o, hit.surface.x, hit.surface.y, rho, float(s.objectLength()));
        if (e.ornamentLayer >= 0) e.materialColor = o->layers[std::size_t(e.ornamentLayer)].color;
    }
    const Light light = s.light();
    e.worldNormal = glm::normalize(normalMatrix(modelMatrix(s)) * hit.objectNormal);
    e.dotNL = glm::dot(e.worldNormal, -light.direction);
    e.diffuse = diffuseFactor(s.lightingModel(), light, e.worldNormal);
    e.unclamped = e.materialColor * light.color * (light.ambient + e.diffuse);
    e.color = shade(s.lightingModel(), light, e.materialColor, e.worldNormal);
    const glm::dvec3 n = glm::normalize(glm::dvec3(normalMatrix(modelMatrix(s)) * hit.objectNormal));
    SurfaceInput in = s.surfaceInput(glm::dvec3(hit.worldPosition), n, glm::dvec3(e.materialColor));
    if (s.textures.any()) {
        e.maps = sampleMaps(s, hit.surface);
        in = mappedInput(in, *e.maps);
    }
    e.lighting = evaluateLighting(in, s.lights);
    e.output = applyGamma(e.lighting.color, s.gamma);
    return e;
}

GouraudMapped gouraudMapped(const Mesh& mesh, const SceneState& s, const RayHit& hit, const MapSamples& m) {
    const glm::mat4 model = modelMatrix(s);
    const glm::mat3 normals = normalMatrix(model);
    GouraudMapped g;
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = mesh.vertices[mesh.indices[3 * hit.triangle + std::size_t(k)]];
        const glm::dvec3 p(glm::vec3(model * glm::vec4(v.position, 1.0f)));
        const glm::dvec3 n = glm::normalize(glm::dvec3(normals * v.normal));
        SurfaceInput in = s.surfaceInput(p, n, glm::dvec3(v.color));
        const Terms terms = in.terms;
        in.emission = glm::dvec3(0.0);
        in.terms.specular = false;
        g.lit += double(hit.barycentric[k]) * glm::clamp(evaluateLighting(in, s.lights).sum, 0.0, 1.0);
        in.terms = {false, false, terms.specular, false};
        g.highlight += double(hit.barycentric[k]) * glm::clamp(evaluateLighting(in, s.lights).sum, 0.0, 1.0);
    }
    const glm::dvec3 d = m.diffuse ? m.diffuse->value : glm::dvec3(1.0);
    const glm::dvec3 sMap = m.specular ? m.specular->value : glm::dvec3(1.0);
    glm::dvec3 emission = glm::dvec3(s.emission) + (m.emission ? m.emission->value : glm::dvec3(0.0));
    if (!s.effectiveTerms().emission) emission = glm::dvec3(0.0);
    g.color = glm::clamp(emission + d * g.lit + sMap * g.highlight, 0.0, 1.0);
    return g;
}

glm::dvec3 gouraudOrnament(const Mesh& mesh, const SceneState& s, const RayHit& hit, glm::dvec3 cm,
                           const std::optional<MapSamples>& maps) {
    const glm::mat4 model = modelMatrix(s);
    const glm::mat3 normals = normalMatrix(model);
    glm::dvec3 ambient(0.0), diffuse(0.0), highlight(0.0);
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = mesh.vertices[mesh.indices[3 * hit.triangle + std::size_t(k)]];
        const glm::dvec3 p(glm::vec3(model * glm::vec4(v.position, 1.0f)));
        const glm::dvec3 n = glm::normalize(glm::dvec3(normals * v.normal));
        SurfaceInput in = s.surfaceInput(p, n, glm::dvec3(1.0));
        const Terms terms = in.terms;
        in.ambientColor = in.diffuseColor = glm::dvec3(1.0);  // the light's sums alone
        in.emission = glm::dvec3(0.0);
        const double w = hit.barycentric[k];
        in.terms = {terms.ambient, false, false, false};
        ambient += w * evaluateLighting(in, s.lights).sum;
        in.terms = {false, terms.diffuse, false, false};
        diffuse += w * evaluateLighting(in, s.lights).sum;
        in.terms = {false, false, terms.specular, false};
        highlight += w * evaluateLighting(in, s.lights).sum;
    }
    if (!s.hasMaterial()) return glm::clamp(cm * (ambient + diffuse) + highlight, 0.0, 1.0);
    SurfaceInput at = s.surfaceInput(glm::dvec3(0.0), glm::dvec3(0, 1, 0), cm);
    glm::dvec3 d(1.0), sMap(1.0), e(0.0);
    if (maps && maps->diffuse) d = maps->diffuse->value;
    if (maps && maps->specular) sMap = maps->specular->value;
    if (maps && maps->emission) e = maps->emission->value;
    const glm::dvec3 emission = s.effectiveTerms().emission ? at.emission + e : glm::dvec3(0.0);
    return glm::clamp(emission + d * (at.ka() * ambient + at.kd() * diffuse) + sMap * highlight, 0.0, 1.0);
}

}  // namespace lightlab::core
