#include "app/Headless.h"

#include "app/CommandSupport.h"
#include "core/Gizmos.h"
#include "core/RayCast.h"
#include "render/GpuMesh.h"
#include "ui/Label.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <iostream>
#include <vector>

namespace lightlab::app {
namespace {

// Each vector's name in its arrow's colour (over a dark shadow) beyond its tip, moved further
// out where an earlier label is in the way (n, l and r can point the same way).
void labelVectors(core::Image& image, const core::SceneState& state, const std::vector<core::ProbeVector>& vectors) {
    const int scale = std::max(1, state.height / 300);
    const glm::mat4 toClip = core::projectionMatrix(state.width, state.height, state.zoom) * core::viewMatrix(state.eye);
    const auto toPixel = [&](glm::vec3 world) -> std::optional<glm::vec2> {
        const glm::vec4 clip = toClip * glm::vec4(world, 1.0f);
        if (clip.w <= 0.0f) return std::nullopt;
        return glm::vec2((clip.x / clip.w + 1.0f) * 0.5f * float(state.width), (1.0f - clip.y / clip.w) * 0.5f * float(state.height));
    };
    std::vector<glm::ivec4> placed;  // x, y, width, height
    for (const core::ProbeVector& v : vectors) {
        const auto tip = toPixel(v.tip()), from = toPixel(v.from);
        if (!tip || !from) continue;
        const int w = ui::labelWidth(v.name, scale), h = ui::labelHeight(scale);
        const glm::vec2 along = glm::length(*tip - *from) > 1.0f ? glm::normalize(*tip - *from) : glm::vec2(0, -1);
        glm::ivec4 box{};
        for (int step = 1; step <= 12; ++step) {
            const glm::vec2 c = *tip + along * (float(step) * 0.6f * float(h)) + glm::vec2(step > 6 ? float(h) : 0.0f, 0.0f);
            box = {int(c.x) - w / 2, int(c.y) - h / 2, w, h};
            const bool free = std::none_of(placed.begin(), placed.end(), [&](const glm::ivec4& o) {
                return box.x < o.x + o.z + scale && o.x < box.x + box.z + scale && box.y < o.y + o.w && o.y < box.y + box.w;
            });
            if (free) break;
        }
        placed.push_back(box);
        const std::array<std::uint8_t, 3> color{core::toUnorm8(v.color.r), core::toUnorm8(v.color.g), core::toUnorm8(v.color.b)};
        ui::drawLabel(image, box.x + scale, box.y + scale, v.name, scale, 0, 1 << 30, {0, 0, 0});
        ui::drawLabel(image, box.x, box.y, v.name, scale, 0, 1 << 30, color);
    }
}

}  // namespace

std::string fewerSamples(int asked, int offered) {
    return "lightlab: the driver offers at most " + std::to_string(offered) + " samples a pixel: " +
           std::to_string(asked) + " asked (--samples), " + std::to_string(offered) + " drawn";
}

Headless::Headless(const core::SceneState& state, bool comparison)
    // A comparison's halves have their samples: they are copied into a plain picture (a copy
    // into a multisampled one is not GL 3.3's).
    : mFramebuffer(state.width, state.height, comparison ? 1 : state.samples) {
    if (!comparison && mFramebuffer.samples() < state.samples)
        std::cerr << fewerSamples(state.samples, mFramebuffer.samples()) << std::endl;
}

core::Image Headless::draw(const core::SceneState& state, const std::optional<core::Comparison>& comparison,
                           const FigureLines& figure) {
    std::vector<core::ProbeVector> vectors;
    core::Mesh lines = core::lightGizmos(state, figure.gizmos ? core::ALL_LIGHT_GIZMOS : 0);
    if (figure.vectorsAt)
        if (auto hit = core::castPixel(mesh(state), state, figure.vectorsAt->first, figure.vectorsAt->second)) {
            vectors = core::probeVectors(state, *hit);
            core::append(lines, core::probeArrows(state, *hit));
        }
    std::vector<glm::vec3> linePoints;  // where the lines lie: the multisampled region must hold them
    for (const core::Vertex& v : lines.vertices) linePoints.push_back(v.position);
    mFramebuffer.bind();
    withMemory("building and drawing the " + std::string(core::objectName(state.effectiveObject())), meshBytes(state),
               meshAdvice(state), [&] {
                   drawPicture(mRenderer, state, comparison, state.width, state.height, mHalves, linePoints);
               });
    // A figure's lines: 2 pixels wide at 600 rows, wider on a taller picture (or --line-width), outlined.
    if (!lines.vertices.empty())
        mRenderer.drawOverlay(render::GpuMesh(lines), state, state.width, state.height, state.figureLineWidth());
    mFramebuffer.resolve(mRenderer.drawnRegion());
    core::Image image = withMemory("reading the picture back", std::size_t(state.width) * std::size_t(state.height) * 4,
                                   pictureAdvice(state), [&] { return render::readPixels(state.width, state.height); });
    labelVectors(image, state, vectors);
    return image;
}

core::Image renderHeadless(const core::SceneState& state, std::string* driver,
                           const std::optional<core::Comparison>& comparison) {
    Headless headless(state, comparison.has_value());
    core::Image image = headless.draw(state, comparison);
    if (driver) *driver = render::Renderer::contextDescription();
    return image;
}

}  // namespace lightlab::app
