// The renderer's per-frame contract, and the ellipsoid and pisanka against the CPU reference.
#include "core/EggPresets.h"
#include "core/Shapes.h"
#include "io/PatternFile.h"
#include "render/GpuMesh.h"
#include "render/ShaderProgram.h"
#include "support/GlFixture.h"

#include <atomic>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <new>

namespace {
std::atomic<bool> gCounting{false};
std::atomic<long> gAllocations{0};
}  // namespace

// Counts every (unaligned) operator new of the process while gCounting is set. All the matching
// forms are replaced together, so that what one allocates the other frees.
namespace {
void* counted(std::size_t size) {
    if (gCounting.load(std::memory_order_relaxed)) ++gAllocations;
    return std::malloc(size ? size : 1);
}
}  // namespace
// GCC 12 warns that the free() below releases what "new" allocated: these replacements allocate
// with malloc (counted), so free is the matching release.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
    if (void* p = counted(size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
    if (void* p = counted(size)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace lightlab;
using lightlab::test::pixelNear;

namespace {

class RendererTest : public test::GlTest {};

// Pixels whose centres lie at least `margin` pixels inside a projected triangle.
struct Probe {
    std::array<int, 2> pixel;
    std::size_t triangle;
    glm::vec3 barycentric;
};

std::vector<Probe> interiorProbes(const core::Mesh& mesh, const glm::mat4& model, float margin, std::size_t step,
                                  float zoom = 1.0f) {
    std::vector<Probe> probes;
    const glm::mat4 viewProjection =
        core::projectionMatrix(test::GlTest::WIDTH, test::GlTest::HEIGHT, zoom) * core::viewMatrix();
    for (std::size_t t = 0; t < mesh.triangleCount(); t += step) {
        glm::vec2 p[3];
        bool front = true;
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 clip = viewProjection * model * glm::vec4(mesh.vertices[mesh.indices[3 * t + k]].position, 1);
            const glm::vec2 ndc = glm::vec2(clip) / clip.w;
            p[k] = {(ndc.x * 0.5f + 0.5f) * test::GlTest::WIDTH, (ndc.y * 0.5f + 0.5f) * test::GlTest::HEIGHT};
        }
        const float area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        front = area > 0;
        if (!front) continue;  // back faces are culled
        const glm::vec2 centre = (p[0] + p[1] + p[2]) / 3.0f;
        const glm::vec2 pixelCentre = glm::floor(centre) + 0.5f;
        glm::vec3 bary;
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 a = p[(k + 1) % 3], b = p[(k + 2) % 3];
            const glm::vec2 edge = b - a;
            const float signedArea = edge.x * (pixelCentre.y - a.y) - edge.y * (pixelCentre.x - a.x);
            bary[k] = signedArea / area;
            if (signedArea / glm::length(edge) < margin) inside = false;
        }
        if (!inside) continue;
        // Occlusion: for a convex solid, a front face is never hidden by the solid itself.
        probes.push_back({{int(pixelCentre.x), test::GlTest::HEIGHT - 1 - int(pixelCentre.y)}, t, bary});
    }
    return probes;
}

}  // namespace

TEST_F(RendererTest, AFrameAllocatesNothingLooksNothingUpUploadsNothing) {
    for (core::Stage stage : {core::Stage::Ellipsoid, core::Stage::Pisanka}) {
        core::SceneState s;
        s.stage = stage;
        s.stacks = 120;
        s.slices = 60;
        draw(s);  // warm up: the mesh is built and uploaded once, the ornament's uniforms set once
        const std::size_t lookups = render::ShaderProgram::uniformLookups(), uploads = render::GpuMesh::uploads();
        sFramebuffer->bind();
        gAllocations = 0;
        gCounting = true;
        for (int i = 0; i < 10; ++i) {
            s.rotateY += 5;  // what the arrow keys change
            s.lights[0].ambient = 0.1f * float(i % 10);
            sRenderer->render(s, WIDTH, HEIGHT);
        }
        glFinish();
        gCounting = false;
        EXPECT_EQ(gAllocations.load(), 0) << core::stageName(stage);
        EXPECT_EQ(render::ShaderProgram::uniformLookups(), lookups);
        EXPECT_EQ(render::GpuMesh::uploads(), uploads);
        // A new mesh parameter does upload, once.
        s.slices = 61;
        sRenderer->render(s, WIDTH, HEIGHT);
        sRenderer->render(s, WIDTH, HEIGHT);
        EXPECT_EQ(render::GpuMesh::uploads(), uploads + 1);
    }
}

// The same with LIGHTING.md's whole model: 8 lights of every kind, specular, gamma, a moving eye,
// per fragment and per vertex, with and without an ornament. Each program is built once, lazily,
// when its key (the lights' number and kinds among it) is first drawn: the frames are drawn once
// to build them, then again, counted.
TEST_F(RendererTest, EightLightsAllocateNothingLookNothingUpUploadNothing) {
    for (core::Shading shading : {core::Shading::Fragment, core::Shading::Vertex})
        for (core::Stage stage : {core::Stage::Ellipsoid, core::Stage::Pisanka}) {
            core::SceneState s;
            s.stage = stage;
            s.shading = shading;
            s.specular = 0.5f;
            s.gamma = 2.2f;
            s.specularModel = core::SpecularModel::BlinnPhong;
            s.lights.assign(core::MAX_LIGHTS, core::LightSource{});
            for (int i = 0; i < core::MAX_LIGHTS; ++i) {
                core::LightSource& l = s.lights[std::size_t(i)];
                l.kind = core::LightKind((i + 1) % 3);
                l.position = {2.0f, 2.0f, float(i) - 4.0f};
                l.direction = glm::normalize(-l.position);
                l.innerDegrees = i == 5 ? l.outerDegrees : 10.0f;  // a hard spot among them
                l.color = glm::vec3(0.2f);
            }
            core::SceneState warm = s;  // copied before counting: a copy allocates
            const auto frames = [&](core::SceneState& state) {
                sFramebuffer->bind();
                for (int i = 0; i < 10; ++i) {
                    state.rotateY += 5;
                    state.eye.x += 0.1f;
                    state.lights[std::size_t(i % core::MAX_LIGHTS)].position.y += 0.1f;
                    state.lights.resize(std::size_t(1 + i % core::MAX_LIGHTS));  // within the capacity
                    state.background = glm::vec3(0.1f * float(i));
                    sRenderer->render(state, WIDTH, HEIGHT);
                }
                glFinish();
            };
            frames(warm);  // every program of these frames built, the mesh uploaded
            const std::size_t lookups = render::ShaderProgram::uniformLookups(), uploads = render::GpuMesh::uploads();
            gAllocations = 0;
            gCounting = true;
            frames(s);
            gCounting = false;
            EXPECT_EQ(gAllocations.load(), 0) << core::stageName(stage) << ", shading " << int(shading);
            EXPECT_EQ(render::ShaderProgram::uniformLookups(), lookups);
            EXPECT_EQ(render::GpuMesh::uploads(), uploads);
        }
}

TEST_F(RendererTest, FlatEllipsoidFacesMatchTheReference) {
    core::SceneState s;
    s.stage = core::Stage::Ellipsoid;  // MakeEgg(1.3, 0.7, 50, 10), normals from the quads
    s.axes = false;
    s.rotateX = 30;
    s.rotateY = -50;
    s.lights[0].direction = glm::normalize(glm::vec3(0.3f, -1, -0.4f));
    const core::Image image = draw(s);
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    const glm::mat4 model = core::modelMatrix(s);
    const auto probes = interiorProbes(mesh, model, 1.0f, 1);
    ASSERT_GT(probes.size(), 100u);
    for (const Probe& p : probes) {
        const glm::vec3 n = glm::normalize(core::normalMatrix(model) * mesh.vertices[mesh.indices[3 * p.triangle]].normal);
        ASSERT_TRUE(pixelNear(image, p.pixel, core::shade(s.lightingModel(), s.light(), s.effectiveObjectColor(), n)))
            << "triangle " << p.triangle;
    }
}

// A lit, decorated egg against the CPU reference at probe points inside its triangles, for every
// pattern preset and every egg preset (so every motif kind meets the GLSL twin of its C++).
struct EggCase {
    std::string pattern, egg;
};
void PrintTo(const EggCase& c, std::ostream* os) { *os << "pattern " << c.pattern << ", egg " << (c.egg.empty() ? "default" : c.egg); }

class PisankaProbe : public test::GlTest, public ::testing::WithParamInterface<EggCase> {};

TEST_P(PisankaProbe, MatchesTheReferenceWithItsOrnament) {
    core::SceneState s;
    s.stage = core::Stage::Pisanka;
    s.axes = false;
    s.zoom = 2.0f;  // larger on screen: more probes, each further from an ornament's edge
    s.ornamentEdges = core::OrnamentEdges::Sharp;  // each probe its centre's colour (the smooth default: FigureTest)
    s.rotateX = -20;
    s.rotateY = 35;
    s.lights[0].direction = glm::normalize(glm::vec3(-0.5f, -1, -0.7f));
    io::Pattern pattern = io::loadPattern(GetParam().pattern);
    s.pattern = pattern.ornament;
    if (!GetParam().egg.empty()) s.egg = core::scaledEgg(*core::findEggPreset(GetParam().egg), s.egg.length);
    const core::Image image = draw(s);
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    const glm::mat4 model = core::modelMatrix(s);
    const auto probes = interiorProbes(mesh, model, 0.75f, 2, s.zoom);
    ASSERT_GT(probes.size(), 300u);
    int checked = 0, decorated = 0;
    for (const Probe& p : probes) {
        // Interpolate as the rasteriser does (screen-space barycentrics are close enough inside a
        // small triangle: the perspective error is far below a pixel's worth of shading here).
        glm::vec3 normal(0), position(0);
        glm::vec2 surface(0);
        for (int k = 0; k < 3; ++k) {
            const core::Vertex& v = mesh.vertices[mesh.indices[3 * p.triangle + k]];
            normal += p.barycentric[k] * v.normal;
            position += p.barycentric[k] * v.position;
            surface += p.barycentric[k] * v.surface;
        }
        const float rho = glm::length(glm::vec2(position.y, position.z)), length = float(s.objectLength());
        const glm::vec3 color = core::ornamentColor(s.pattern, surface.x, surface.y, rho, length);
        // Probes within reach of a motif's edge could fall either side (rounding, and screen-space
        // rather than perspective interpolation here): skip those within 0.001 of one, a few
        // thousandths of a unit on the shell, well under a pixel at this size.
        bool nearEdge = false;
        for (float ds : {-0.001f, 0.0f, 0.001f})
            for (float dt : {-0.001f, 0.0f, 0.001f})
                nearEdge = nearEdge || core::ornamentColor(s.pattern, surface.x + ds, surface.y + dt, rho, length) != color;
        if (nearEdge) continue;
        const glm::vec3 n = glm::normalize(core::normalMatrix(model) * glm::normalize(normal));
        ASSERT_TRUE(pixelNear(image, p.pixel, core::shade(s.lightingModel(), s.light(), color, n)))
            << "triangle " << p.triangle << " at s " << surface.x << ", t " << surface.y;
        ++checked;
        decorated += color != s.pattern.background;
    }
    EXPECT_GT(checked, 200);
    EXPECT_GT(decorated, 20);  // the ornament itself is probed, not only the background between
}

INSTANTIATE_TEST_SUITE_P(
    Patterns, PisankaProbe,
    ::testing::Values(EggCase{"classic", ""}, EggCase{"hutsul", ""}, EggCase{"bukovina", ""}, EggCase{"lemko", ""},
                      EggCase{"opole", ""}, EggCase{"podlasie", ""}, EggCase{"sorbian", ""}, EggCase{"classic", "hen"},
                      EggCase{"hutsul", "guillemot"}, EggCase{"lemko", "ostrich"}, EggCase{"sorbian", "ural-owl"},
                      EggCase{"opole", "pear"}),
    [](const ::testing::TestParamInfo<EggCase>& info) {
        std::string name = info.param.pattern + (info.param.egg.empty() ? "" : "_" + info.param.egg);
        for (char& c : name)
            if (c == '-') c = '_';
        return name;
    });

TEST_F(RendererTest, UniversalEggSmoothShadingMatchesTheReference) {
    core::SceneState s;
    s.object = core::ObjectKind::UniversalEgg;
    s.egg.d4 = 1.35;
    s.axes = false;
    s.zoom = 2.0f;
    s.rotateY = 70;
    s.lights[0].direction = glm::normalize(glm::vec3(0.4f, -1, 0.3f));
    const core::Image image = draw(s);
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    const auto probes = interiorProbes(mesh, core::modelMatrix(s), 0.75f, 2, s.zoom);
    ASSERT_GT(probes.size(), 500u);
    for (const Probe& p : probes) {
        glm::vec3 normal(0);
        for (int k = 0; k < 3; ++k) normal += p.barycentric[k] * mesh.vertices[mesh.indices[3 * p.triangle + k]].normal;
        const glm::vec3 n = glm::normalize(core::normalMatrix(core::modelMatrix(s)) * glm::normalize(normal));
        ASSERT_TRUE(pixelNear(image, p.pixel, core::shade(s.lightingModel(), s.light(), s.effectiveObjectColor(), n)));
    }
}
