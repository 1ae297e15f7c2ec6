// The window (`lightlab`, `lightlab view`): its loop of frames, keys, mouse, panel and files.
#include "app/CommandSupport.h"
#include "app/Headless.h"
#include "app/Commands.h"
#include "app/WindowFrame.h"
#include "core/Gizmos.h"
#include "core/Input.h"
#include "core/SceneBuild.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/PatternFile.h"
#include "io/Png.h"
#include "io/SceneFile.h"
#include "platform/GlfwWindow.h"
#include "render/Framebuffer.h"
#include "render/Renderer.h"
#include "ui/ImGuiLayer.h"
#include "ui/Panel.h"

#include <sstream>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

namespace lightlab::app {

int runView(const CommandLine& c) {
    core::SceneState state = c.state;
    platform::GlfwWindow window(state.width, state.height, windowTitle(state));  // before any GL object
    WindowFrame frame(c.compare, c.uiScale > 0.0f ? c.uiScale : window.contentScale());
    platform::GlfwImGui imguiInput(window);
    bool panelShown = c.panel, keysShown = false;
    // Presentation mode's lines in the picture (the axes, the normals) thick where the state
    // leaves their width to the height, and the probe's vectors twice as long where they are as
    // they start: as they were again when it ends (unless changed meanwhile).
    float presentedLineWidth = 0.0f, presentedLength = 0.0f;
    const auto present = [&](bool on) {
        int width = 0, height = 0;
        window.framebufferSize(width, height);
        frame.setPresenting(on);
        if (on && state.lineWidth == 0.0f) state.lineWidth = presentedLineWidth = WindowFrame::presentLineWidth(height);
        if (on && state.vectorLength == core::DEFAULT_VECTOR_LENGTH)
            state.vectorLength = presentedLength = 2.0f * core::DEFAULT_VECTOR_LENGTH;
        if (!on && presentedLineWidth > 0.0f && state.lineWidth == presentedLineWidth) state.lineWidth = 0.0f;
        if (!on && presentedLength > 0.0f && state.vectorLength == presentedLength)
            state.vectorLength = core::DEFAULT_VECTOR_LENGTH;
        if (!on) presentedLineWidth = presentedLength = 0.0f;
        std::ostringstream scale;
        scale << frame.interfaceScale(height);
        std::cout << "lightlab: " << core::fill(on ? core::tr("presentation mode on (interface scale %s)") : core::tr("presentation mode off (interface scale %s)"), {scale.str()})
                  << std::endl;
    };
    if (c.present) present(true);
    std::cout << "lightlab: " << render::Renderer::contextDescription() << "\n" << core::tr("keys and mouse:");
    for (const core::KeyHelp& k : core::keyHelp())
        std::cout << (&k == core::keyHelp().data() ? " " : ", ") << core::tr(k.keys) << " " << core::tr(k.does);
    std::cout << std::endl;
    // Each frame: the picture exactly as `lightlab render` draws it, copied into the back buffer
    // (the window's own pixel format must not round differently from the PNG's), then the lines
    // and the panel over it.
    int panelFrames = 0;  // frames still to draw for the panel to settle after an event
    auto drawPanel = [&](int width, int height, bool fresh = false) {
        if (!panelShown && !keysShown) return;
        if (!keysShown && !fresh && !imguiInput.pending()) {
            const auto [x, y] = window.cursor();
            if (frame.reusePanel(x, y)) return;  // the user is elsewhere: the panel as it was drawn
        }
        frame.fitInterface(height);  // between ImGui's frames: its font at the scale for this height
        imguiInput.newFrame();
        const int aside = frame.aside();
        if (frame.panel(state, width, height, panelShown, keysShown, fresh)) {
            window.setTitle(windowTitle(state));
            panelFrames = 2;
        }
        if (frame.aside() != aside) panelFrames = std::max(panelFrames, 2);  // the scene moves beside the panel's new edge
    };
    auto saveScreenshot = [&](const core::Image& image) {
        const std::string path = nextNumberedPath(c.screenshotDir, c.output, "screenshot", ".png");
        try {
            io::writePng(path, image);
            std::cout << "lightlab: " << core::fill(core::tr("saved screenshot %s"), {absolute(path)}) << std::endl;
        } catch (const std::exception& e) {
            std::cerr << "lightlab: " << e.what() << std::endl;  // the window goes on
        }
    };
    bool dirty = true;
    int samplesSaid = 1;  // the --samples (or F7's) the driver's fewer samples were last said for
    while (!window.shouldClose()) {
        if (state.samples > render::maxSamples() && state.samples != samplesSaid) {
            std::cerr << fewerSamples(state.samples, render::maxSamples()) << std::endl;
            samplesSaid = state.samples;
        }
        int width = 0, height = 0;
        window.framebufferSize(width, height);
        if (window.takeDamage()) dirty = true;
        if ((dirty || panelFrames > 0) && width > 0 && height > 0) {  // a minimised window has a 0 x 0 framebuffer
            if (panelFrames > 0) --panelFrames;
            frame.picture(state, width, height, 0);
            frame.followProbe(state, width, height);
            frame.overlay(state, width, height);
            drawPanel(width, height);
            window.swapBuffers();
            dirty = false;
        }
        if (panelFrames > 0 || !frame.pictureIsFor(state)) {
            window.pollEvents();  // the panel changed the state or is settling: draw again at once
            dirty = true;
        } else if (panelShown && frame.panelStale()) {
            window.waitEvents(0.1);  // the panel's numbers are behind: draw it again soon
            dirty = true;
        } else {
            window.waitEvents();
        }
        if (window.takeActivity() && panelShown) panelFrames = std::max(panelFrames, 2);  // the panel may answer
        window.framebufferSize(width, height);
        const bool panelHasMouse = panelShown && ui::ImGuiLayer::wantsMouse();
        for (const platform::Pointer& p : window.takePointer()) {
            if (panelHasMouse) continue;  // a drag on the panel is the panel's
            if (p.kind == platform::Pointer::Kind::Click) {
                // Ctrl+click: a probe pinned where the ray meets the object, or none on the background.
                if (width <= 0 || height <= 0 || p.x < 0 || p.x >= width || p.y < 0 || p.y >= height) continue;
                frame.picture(state, width, height, 0);
                std::cout << frame.click(state, width, height, p.x, p.y) << std::flush;
                dirty = true;
                continue;
            }
            const bool changed = p.kind == platform::Pointer::Kind::Wheel ? core::applyWheel(state, p.steps)
                                                                          : core::applyDrag(state, p.drag, p.dx, p.dy, height);
            if (changed) {
                if (p.drag == core::Drag::Turn) window.setTitle(windowTitle(state));
                dirty = true;
            }
        }
        // An image dropped onto the window: the diffuse map (MATERIALS.md), as --texture FILE.
        for (const std::string& file : window.takeDroppedFiles()) {
            try {
                core::editParameter(state, *core::findParameter("texture"), file,
                                    [](const std::string&, const std::string&) -> core::PatternChoice {
                                        throw core::ParameterError("is not a pattern");
                                    });
                std::cout << "lightlab: --texture " << core::quoted(file) << std::endl;
                window.setTitle(windowTitle(state));
                dirty = true;
            } catch (const core::ParameterError& e) {
                std::cerr << "lightlab: " << core::oneLine(e.what()) << std::endl;
            }
        }
        const bool panelHasKeys = panelShown && ui::ImGuiLayer::wantsKeyboard();
        for (core::Key key : window.takeKeys()) {
            if (panelHasKeys) continue;  // typed into a field of the panel
            const auto action = core::actionForKey(key);
            if (!action) continue;
            if (*action == core::Action::Quit) {
                window.close();
            } else if (*action == core::Action::ToggleLightGizmos) {
                unsigned& kinds = frame.panelWidgets().lightGizmos;
                kinds = kinds ? 0 : core::ALL_LIGHT_GIZMOS;
                dirty = true;
            } else if (*action == core::Action::ToggleKeyHelp) {
                keysShown = !keysShown;
                dirty = true;
                panelFrames = 2;
            } else if (*action == core::Action::TogglePanel) {
                panelShown = !panelShown;
                if (!panelShown) frame.setAside(0);  // the scene takes the whole window again
                imguiInput.discardKeys();  // this Tab is not the panel's (nor a key held before it)
                dirty = true;
                panelFrames = 2;
            } else if (*action == core::Action::NextPattern) {
                io::nextPatternPreset(state);
                window.setTitle(windowTitle(state));
                dirty = true;
            } else if (*action == core::Action::TogglePresentation) {
                present(!frame.presenting());
                dirty = true;
                panelFrames = 2;
            } else if (*action == core::Action::InterfaceSmaller || *action == core::Action::InterfaceLarger) {
                frame.scaleInterface(*action == core::Action::InterfaceLarger);
                window.framebufferSize(width, height);
                std::ostringstream scale;
                scale << frame.interfaceScale(height);
                std::cout << "lightlab: " << core::fill(core::tr("interface scale %s"), {scale.str()}) << std::endl;
                dirty = true;
                panelFrames = 2;
            } else if (*action == core::Action::ToggleFullScreen) {
                window.toggleFullScreen();
                dirty = true;
            } else if (*action == core::Action::SaveScene) {
                // The scene of the picture the window shows: its size is the framebuffer's.
                window.framebufferSize(width, height);
                const core::SceneState saved = shownAt(state, width, height);
                const std::string dir = c.output.empty() ? c.screenshotDir : io::folderOf(c.output).string();
                const std::string path = nextNumberedPath(dir, c.sceneOut, "scene", ".toml");
                try {
                    writeTextFile(path, io::writeScene(saved, io::folderOf(path), c.compare ? &*c.compare : nullptr));
                    std::cout << "lightlab: "
                              << core::fill(core::tr("saved scene %s (lightlab render --scene %s draws this picture)"),
                                            {absolute(path), core::escaped(path)})
                              << std::endl;
                } catch (const std::exception& e) {
                    std::cerr << "lightlab: " << e.what() << std::endl;  // the window goes on
                }
            } else if (*action == core::Action::Screenshot || *action == core::Action::ScreenshotWindow) {
                // Read the back buffer after the copy (F12: what `render` draws) or after the
                // panel too (Shift+F12: the window as it looks), before the swap.
                window.framebufferSize(width, height);
                if (width <= 0 || height <= 0) continue;
                const int aside = frame.aside();
                if (*action == core::Action::Screenshot) frame.setAside(0);  // the scene alone, the window's size
                frame.picture(state, width, height, 0);
                if (*action == core::Action::ScreenshotWindow) {
                    frame.overlay(state, width, height);
                    drawPanel(width, height, true);  // the panel as it is now
                }
                frame.setAside(aside);
                dirty = true;
                glReadBuffer(GL_BACK);
                saveScreenshot(render::readPixels(width, height));
                window.swapBuffers();
            } else if (core::applyAction(state, *action)) {
                window.setTitle(windowTitle(state));
                dirty = true;
            }
        }
        if (!panelShown) imguiInput.discardKeys();  // no field to type into
        if (imguiInput.pending()) panelFrames = std::max(panelFrames, 1);  // a key the panel has yet to see
    }
    return 0;
}

}  // namespace lightlab::app
