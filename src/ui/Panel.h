#pragma once
// The teacher's panel (Dear ImGui): a widget for every parameter of core::parameters(), in
// groups, and one block per light from core::lightFields() (up to MAX_LIGHTS: added, removed,
// each with its kind's fields), with the equation of the current model and its numbers beside
// them. Every edit goes through the table's own checks (checkParameter, set, the egg's and the
// lights' validity), so the panel can make no state that the command line could not; an edit
// that is refused leaves the state and shows why, in one line.
//
// GL-free and window-free: it needs a current ImGui context (ui::ImGuiLayer in the window, a bare
// context in the tests) and runs between ImGui::NewFrame and ImGui::Render.
#include "core/SceneState.h"

#include <functional>
#include <string>
#include <vector>

namespace lightlab::ui {

class Panel {
public:
    // Draws the panel and applies its edits. True when the state changed.
    bool draw(core::SceneState& state);

    // The columns the last draw's panel took at the window's left (it stays there, the window's
    // height, as wide as the user drags it): the scene is drawn beside them. 0 when collapsed.
    int width() const { return mWidth; }
    // The interface's scale changed: the next draw sizes the panel afresh (26 characters wide).
    void rescaled() { mResize = true; }

    // The parameters the last draw showed a widget for (the table's names; light 0's fields count
    // as the parameters that set them, "ambient", "light-dir", ...), for the test that the panel
    // shows every parameter of the table.
    const std::vector<std::string>& shown() const { return mShown; }
    // The last refused edit's reason, or empty.
    const std::string& problem() const { return mProblem; }
    // The probe's text (what `lightlab probe` prints for the pinned point), or empty for none.
    void setProbe(std::string text) { mProbe = std::move(text); }
    // The lights the window draws over the picture (core::lightGizmos's bits), the panel's
    // check boxes.
    unsigned lightGizmos = 7;

private:
    void parameter(core::SceneState& state, std::string_view name, bool& changed);
    void lights(core::SceneState& state, bool& changed);
    // Applies `edit` to a copy of the state and keeps the copy where the whole state is still valid
    // (the egg, the lights); otherwise keeps the reason, with `what` before the check's words.
    bool tryEdit(core::SceneState& state, const std::string& what, const std::function<void(core::SceneState&)>& edit);

    std::vector<std::string> mShown;
    std::string mProblem;
    std::string mProbe;
    int mWidth = 0;
    bool mResize = false;
};

// An ImGui window in the middle of the screen listing every key and mouse action (H).
void drawKeyHelp();


}  // namespace lightlab::ui
