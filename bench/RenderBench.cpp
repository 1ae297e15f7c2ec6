// One frame at 800 x 600, headless (EGL; llvmpipe without a GPU). BM_RenderFrame: the diffuse
// stage on a 14,280-triangle ellipsoid (stacks 120, slices 60; the sheet's quads with the poles
// as fans), as glmark2's shading scene draws its 14,348-triangle model. glFinish closes each
// frame so that the time is the GPU's (or llvmpipe's) too.
#include "core/Materials.h"
#include "core/SceneState.h"
#include "io/Animation.h"
#include "io/Jpeg.h"
#include "io/Png.h"
#include "render/MapTexture.h"
#include "platform/EglContext.h"
#include "render/Framebuffer.h"
#include "render/GpuMesh.h"
#include "render/Renderer.h"
#include "render/ShaderProgram.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <glm/geometric.hpp>
#include <sys/resource.h>

using namespace lightlab;

namespace {

// The CPU time of every thread of the process (llvmpipe's rasterizer threads included), in
// milliseconds: steadier than the wall clock on a shared machine.
double processCpuMs() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3; };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// Frames of the scene at its size (800 x 600 unless set) and samples, each resolved where it
// is multisampled; with `readBack`, each frame's picture read back too (what a figure costs
// `lightlab render` before the PNG is written).
void renderFrames(benchmark::State& state, const core::SceneState& scene, bool readBack = false) {
    platform::EglContext context;  // before any GL object
    render::Renderer renderer;
    const int w = scene.width, h = scene.height;
    render::Framebuffer framebuffer(w, h, scene.samples);
    framebuffer.bind();
    core::SceneState s = scene;
    renderer.render(s, w, h);  // the one upload
    glFinish();
    const std::size_t lookups = render::ShaderProgram::uniformLookups(), uploads = render::GpuMesh::uploads();
    const double cpuStart = processCpuMs();
    for (auto _ : state) {
        s.rotateY += 1.0f;  // a turning object, as with the arrow keys held
        framebuffer.bind();
        renderer.render(s, w, h);
        framebuffer.resolve(renderer.drawnRegion());
        if (readBack) benchmark::DoNotOptimize(render::readPixels(w, h));
        glFinish();
    }
    state.counters["samples"] = double(framebuffer.samples());
    state.counters["cpu_ms_per_frame"] = (processCpuMs() - cpuStart) / double(state.iterations());
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["triangles"] = double(core::makeObjectMesh(core::meshParams(s)).triangleCount());
    state.counters["lookups_per_frame"] = double(render::ShaderProgram::uniformLookups() - lookups) / double(state.iterations());
    state.counters["uploads_per_frame"] = double(render::GpuMesh::uploads() - uploads) / double(state.iterations());
    state.SetLabel(render::Renderer::contextDescription());
}
void BM_RenderFrame(benchmark::State& state) {
    core::SceneState s;
    s.stage = core::Stage::Diffuse;
    s.object = core::ObjectKind::Ellipsoid;
    s.stacks = 120;
    s.slices = 60;
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// LIGHTING.md's model on BM_RenderFrame's ellipsoid: one directional light with Phong specular
// (k_s 0.5, shininess 32), per fragment, as glmark2's shading=phong; the same per vertex, as
// glmark2's shading=gouraud; and 8 point and spot lights per fragment (required: at most twice
// the time of one light).
core::SceneState specularScene() {
    core::SceneState s;
    s.stage = core::Stage::Diffuse;
    s.object = core::ObjectKind::Ellipsoid;
    s.stacks = 120;
    s.slices = 60;
    s.lights[0].direction = glm::normalize(glm::vec3(0.45f, -0.6f, 0.45f));
    s.specular = 0.5f;
    s.shininess = 32.0f;
    return s;
}
void BM_RenderFrameSpecular(benchmark::State& state) { renderFrames(state, specularScene()); }
BENCHMARK(BM_RenderFrameSpecular)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderFrameGouraud(benchmark::State& state) {
    core::SceneState s = specularScene();
    s.shading = core::Shading::Vertex;
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFrameGouraud)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderFrame8Lights(benchmark::State& state) {
    core::SceneState s = specularScene();
    s.lights.assign(core::MAX_LIGHTS, core::LightSource{});
    for (int i = 0; i < core::MAX_LIGHTS; ++i) {
        core::LightSource& l = s.lights[std::size_t(i)];
        const float a = 6.2831853f * float(i) / float(core::MAX_LIGHTS);
        l.kind = i % 2 ? core::LightKind::Spot : core::LightKind::Point;
        l.position = {3.0f * std::cos(a), 2.0f, 3.0f * std::sin(a)};
        l.direction = -l.position;  // spots towards the object
        l.attenuation = {1.0f, 0.1f, 0.02f};
        l.color = glm::vec3(0.3f);
        l.ambient = 0.05f;
    }
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFrame8Lights)->Unit(benchmark::kMillisecond)->UseRealTime();

// MATERIALS.md on BM_RenderFrameSpecular's scene. BM_RenderFrameTextured: the built-in grid as the
// diffuse map and the checker as the specular map, mipmapped (required: within 1.3 x
// BM_RenderFrameSpecular); its argument the filter (0 nearest, 1 linear, 2 mipmap).
// BM_RenderFrameDiffuseMap: the grid alone, mipmapped. BM_RenderFrameMaterial: colours per term
// (gold's), no map.
void BM_RenderFrameTextured(benchmark::State& state) {
    core::SceneState s = specularScene();
    s.textures.diffuse = {"grid", core::builtinTexture("grid")};
    s.textures.specular = {"checker", core::builtinTexture("checker")};
    s.textures.filter = core::TextureFilter(state.range(0));
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFrameTextured)->Arg(2)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_RenderFrameDiffuseMap(benchmark::State& state) {
    core::SceneState s = specularScene();
    s.textures.diffuse = {"grid", core::builtinTexture("grid")};
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFrameDiffuseMap)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_RenderFrameMaterial(benchmark::State& state) {
    core::SceneState s = specularScene();
    s.material = core::materialIndex("gold");  // its colours; the shininess stays the specular scene's
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFrameMaterial)->Unit(benchmark::kMillisecond)->UseRealTime();

// A 4096 x 4096 PNG read (io::readPicture, as --texture reads it), uploaded and its mipmap chain
// made (render::MapTexture), until the GPU has it (required: under 0.5 s). The picture: smooth
// colours with fine noise, as a photograph's; gamma 1 (RGBA8) and 2.2 (linearised half floats).
void BM_TextureImage4096(benchmark::State& state) {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("lightlab-bench-4096-" + std::to_string(getpid()) + ".png");
    {
        core::Image image(4096, 4096);
        std::uint32_t noise = 12345;
        for (int y = 0; y < 4096; ++y)
            for (int x = 0; x < 4096; ++x) {
                noise = noise * 1664525u + 1013904223u;
                std::uint8_t* p = &image.pixels[(std::size_t(y) * 4096 + std::size_t(x)) * 4];
                p[0] = std::uint8_t(x / 16 + (noise >> 29));
                p[1] = std::uint8_t(y / 16 + (noise >> 30));
                p[2] = std::uint8_t((x + y) / 32);
                p[3] = 255;
            }
        io::writePng(file, image);
    }
    platform::EglContext context;
    const float gamma = float(state.range(0)) / 10.0f;
    for (auto _ : state) {
        render::MapTexture texture;
        const core::TextureMap map{"bench", std::make_shared<const core::Image>(io::readPicture(file))};
        texture.prepare(map, core::TextureFilter::Mipmap, core::TextureWrap::Repeat, gamma);
        glFinish();
    }
    std::filesystem::remove(file);
    state.counters["megatexels"] = 4096.0 * 4096.0 / 1e6;
}
BENCHMARK(BM_TextureImage4096)->Arg(10)->Arg(22)->Unit(benchmark::kMillisecond)->UseRealTime();

// The pisanka stage as it starts (96 x 96, the classic ornament, per fragment), for comparison.
void BM_RenderFramePisanka(benchmark::State& state) {
    core::SceneState s;
    s.stage = core::Stage::Pisanka;
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFramePisanka)->Unit(benchmark::kMillisecond)->UseRealTime();

// A figure: the pisanka at 1920 x 1080 with its smooth ornament, 1 sample a pixel against 8
// (required: at most 3 times the time of 1; the driver may offer fewer, "samples" says how
// many), drawn, resolved and read back (BM_RenderFramePisanka1080p: drawn and resolved only).
core::SceneState figureScene(int samples) {
    core::SceneState s;
    s.stage = core::Stage::Pisanka;
    s.width = 1920;
    s.height = 1080;
    s.samples = samples;
    return s;
}
void BM_RenderFigurePisanka1080p(benchmark::State& state) { renderFrames(state, figureScene(int(state.range(0))), true); }
BENCHMARK(BM_RenderFigurePisanka1080p)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_RenderFramePisanka1080p(benchmark::State& state) { renderFrames(state, figureScene(int(state.range(0)))); }
BENCHMARK(BM_RenderFramePisanka1080p)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

// The smooth ornament's cost against the sharp one, at 800 x 600.
void BM_RenderFramePisankaSharp(benchmark::State& state) {
    core::SceneState s;
    s.stage = core::Stage::Pisanka;
    s.ornamentEdges = core::OrnamentEdges::Sharp;
    renderFrames(state, s);
}
BENCHMARK(BM_RenderFramePisankaSharp)->Unit(benchmark::kMillisecond)->UseRealTime();

// `render --stage pisanka --turntable 36 -o spin.gif` without the process around it: 36 frames
// of 800 x 600 drawn, read back and written as a GIF (required: under 10 s).
void BM_TurntableGifPisanka(benchmark::State& state) {
    platform::EglContext context;
    render::Renderer renderer;
    render::Framebuffer framebuffer(800, 600);
    core::SceneState s;
    s.stage = core::Stage::Pisanka;
    const std::filesystem::path path = std::filesystem::temp_directory_path() / ("lightlab-bench-" + std::to_string(getpid()) + ".gif");
    for (auto _ : state) {
        io::AnimationWriter writer(path, io::AnimationFormat::Gif, 800, 600, 24.0, false);
        for (int i = 0; i < 36; ++i) {
            s.rotateY = float(10 * i);
            framebuffer.bind();
            renderer.render(s, 800, 600);
            framebuffer.resolve(renderer.drawnRegion());
            writer.add(render::readPixels(800, 600));
        }
        writer.finish();
    }
    std::filesystem::remove(path);
    state.SetLabel(render::Renderer::contextDescription());
}
BENCHMARK(BM_TurntableGifPisanka)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
