#include "render/Renderer.h"

#include "core/Shapes.h"
#include "render/OrnamentShader.h"

#include <string_view>

namespace lightlab::render {

namespace {
// The uniforms of the lit programs (the ornament's parameters are constants of its own program).
constexpr std::string_view LIT_UNIFORMS[] = {"projectionMatrix", "modelViewMatrix", "normalMatrix", "LightColor",
                                             "LightDirection",   "LightAmbient",    "LightingModel"};
constexpr std::string_view UNLIT_UNIFORMS[] = {"projectionMatrix", "modelViewMatrix"};
}  // namespace

Renderer::Renderer()
    : mLit({"locations.glsl", "lit.vert"}, {"ornament.glsl", "lit.frag"}, LIT_UNIFORMS),
      mUnlit({"locations.glsl", "unlit.vert"}, {"unlit.frag"}, UNLIT_UNIFORMS),
      mAxes(core::makeAxes(core::AXES_LENGTH)) {}

std::string Renderer::contextDescription() {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    return text(GL_RENDERER) + " / " + text(GL_VERSION);
}

void Renderer::prepareObject(const core::SceneState& state) {
    const core::MeshParams params = core::meshParams(state);
    if (mObject && params == mObjectParams) return;
    mObject.emplace(core::makeObjectMesh(params));
    mObjectParams = params;
}

const ShaderProgram& Renderer::ornamentProgram(const core::Ornament& ornament, double length) {
    if (!mLitOrnament || !(*mOrnament == ornament) || length != mOrnamentLength) {
        // A new pattern: a program of its own, with the motifs as constants (built once, not per frame).
        mLitOrnament.emplace(std::initializer_list<std::string_view>{"locations.glsl", "lit.vert"},
                             std::initializer_list<std::string_view>{"ornament.glsl", "lit.frag"}, LIT_UNIFORMS,
                             std::initializer_list<std::string_view>{"ORNAMENT"},
                             ornamentShaderSource(ornament, float(length)));
        mOrnament = ornament;
        mOrnamentLength = length;
    }
    return *mLitOrnament;
}

void Renderer::render(const core::SceneState& state, int width, int height) {
    prepareObject(state);

    glViewport(0, 0, width, height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);  // every object is closed and winds counter-clockwise outward
    glDisable(GL_DITHER);    // exact 8-bit values, the same on every run

    const glm::mat4 projection = core::projectionMatrix(width, height, state.zoom);
    const glm::mat4 view = core::viewMatrix(state.eye);
    const glm::mat4 model = core::modelMatrix(state);
    const core::Light light = state.light();

    const core::Ornament* ornament = state.ornament();
    const ShaderProgram& lit = ornament ? ornamentProgram(*ornament, state.objectLength()) : mLit;
    lit.use();
    lit.set("projectionMatrix", projection);
    lit.set("modelViewMatrix", view * model);
    lit.set("normalMatrix", core::normalMatrix(model));
    lit.set("LightColor", light.color);
    lit.set("LightDirection", light.direction);
    lit.set("LightAmbient", light.ambient);
    lit.set("LightingModel", int(state.lightingModel()));
    mObject->draw();

    if (state.axes) {
        // The axes stand still in the world (the viewer's frame) while the object turns.
        mUnlit.use();
        mUnlit.set("projectionMatrix", projection);
        mUnlit.set("modelViewMatrix", view);
        mAxes.draw();
    }
    glUseProgram(0);
}

}  // namespace lightlab::render
