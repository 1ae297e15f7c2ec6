#include "app/Headless.h"

#include "app/CommandSupport.h"
#include "app/VectorLabels.h"
#include "core/Gizmos.h"
#include "core/RayCast.h"
#include "core/Translate.h"
#include "render/GpuMesh.h"
#include "ui/Label.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <iostream>
#include <vector>

namespace lightlab::app {


std::string fewerSamples(int asked, int offered) {
    return std::string("lightlab: ")
        .append(core::fill(core::tr("the driver offers at most %s samples a pixel: %s asked (--samples), %s drawn"),
                           {std::to_string(offered), std::to_string(asked), std::to_string(offered)}));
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
    withMemory(core::fill(core::tr("building and drawing the %s"), {core::objectName(state.effectiveObject())}), meshBytes(state),
               meshAdvice(state), [&] {
                   drawPicture(mRenderer, state, comparison, state.width, state.height, mHalves, linePoints);
               });
    // A figure's lines: 2 pixels wide at 600 rows, wider on a taller picture (or --line-width), outlined.
    if (!lines.vertices.empty())
        mRenderer.drawOverlay(render::GpuMesh(lines), state, state.width, state.height, state.figureLineWidth());
    mFramebuffer.resolve(mRenderer.drawnRegion());
    core::Image image = withMemory(core::tr("reading the picture back"), std::size_t(state.width) * std::size_t(state.height) * 4,
                                   pictureAdvice(state), [&] { return render::readPixels(state.width, state.height); });
    const int scale = std::max(1, state.height / 300);
    drawVectorLabels(image, placeVectorLabels(state, state.width, state.height, vectors, scale), scale);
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
