#include "app/VectorLabels.h"

#include "core/Lighting.h"
#include "ui/Label.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <optional>

namespace lightlab::app {

std::vector<VectorLabel> placeVectorLabels(const core::SceneState& state, int width, int height,
                                           const std::vector<core::ProbeVector>& vectors, int scale) {
    const glm::mat4 toClip = core::projectionMatrix(width, height, state.zoom) * core::viewMatrix(state.eye);
    const auto toPixel = [&](glm::vec3 world) -> std::optional<glm::vec2> {
        const glm::vec4 clip = toClip * glm::vec4(world, 1.0f);
        if (clip.w <= 0.0f) return std::nullopt;
        return glm::vec2((clip.x / clip.w + 1.0f) * 0.5f * float(width), (1.0f - clip.y / clip.w) * 0.5f * float(height));
    };
    std::vector<VectorLabel> placed;
    for (const core::ProbeVector& v : vectors) {
        const auto tip = toPixel(v.tip()), from = toPixel(v.from);
        if (!tip || !from) continue;
        const int w = ui::labelWidth(v.name, scale), h = ui::labelHeight(scale);
        // Beyond the tip along the arrow; beside it, to the right, where the arrow is seen nearly
        // end-on (v always): above, the name would cover the other arrows' feet.
        const bool endOn = glm::length(*tip - *from) <= 1.5f * float(h);
        const glm::vec2 along = endOn ? glm::vec2(1, 0) : glm::normalize(*tip - *from);
        const float clear = endOn ? 0.5f * float(w) + float(h) : 0.0f;  // past the ring about the tip
        glm::ivec4 box{};
        for (int step = 1; step <= 12; ++step) {
            const glm::vec2 c = *tip + along * (clear + float(step) * 0.6f * float(h)) + glm::vec2(step > 6 ? float(h) : 0.0f, 0.0f);
            box = {int(c.x) - w / 2, int(c.y) - h / 2, w, h};
            const bool free = std::none_of(placed.begin(), placed.end(), [&](const VectorLabel& o) {
                const glm::ivec4& b = o.box;
                return box.x < b.x + b.z + scale && b.x < box.x + box.z + scale && box.y < b.y + b.w && b.y < box.y + box.w;
            });
            if (free) break;
        }
        placed.push_back({v.name, box, v.color});
    }
    return placed;
}

namespace {
std::array<std::uint8_t, 3> bytes(glm::vec3 c) { return {core::toUnorm8(c.r), core::toUnorm8(c.g), core::toUnorm8(c.b)}; }
}  // namespace

void drawVectorLabels(core::Image& image, const std::vector<VectorLabel>& labels, int scale) {
    for (const VectorLabel& l : labels) {
        ui::drawLabel(image, l.box.x + scale, l.box.y + scale, l.name, scale, 0, 1 << 30, {0, 0, 0});
        ui::drawLabel(image, l.box.x, l.box.y, l.name, scale, 0, 1 << 30, bytes(l.color));
    }
}

core::Image vectorLabelImage(const VectorLabel& label, int scale) {
    core::Image image(label.box.z + 2 * scale, label.box.w + 2 * scale);
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;  // black, opaque
    ui::drawLabel(image, scale, scale, label.name, scale, 0, 1 << 30, bytes(label.color));
    return image;
}

}  // namespace lightlab::app
