#pragma once
// The command line of every command: what it holds once read (CommandLine), and its parser.
// Options.cpp wires CLI11 from the tables (core::parameters(), app/CommandTable.h) and says in our
// own words what it leaves over or refuses; app/Interpret.cpp reads what it split into a
// CommandLine, and app/OptionRules.cpp notes what changes nothing.
#include "app/Submissions.h"
#include "core/Comparison.h"
#include "core/SceneState.h"
#include "core/Text.h"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lightlab::app {

enum class Command { View, Render, Export, Probe, Check, Eggs };

struct CommandLine {
    Command command = Command::View;
    core::SceneState state;
    std::string sceneFile;      // --scene, if given: a file read
    std::string output;         // -o: the PNG (render), the mesh file (export), F12's file (view)
    std::string screenshotDir;  // view: where F12 saves when -o is not given
    double scale = 1.0;         // export: positions times this
    std::string saveScene;      // render: also write the scene here (--save-scene), if not empty
    std::string sceneOut;       // view: Ctrl+S's first scene file (--scene-out), if not empty
    bool panel = false;         // view: the panel shown at the start (--panel show)
    std::optional<core::Comparison> compare;  // view, render: the halves' parameter and values (--compare)
    float uiScale = 0.0f;       // view: the panel's scale (--ui-scale); 0: the monitor's
    bool present = false;       // view: presentation mode at the start (--present)
    int probeX = 0, probeY = 0; // probe: the pixel, from the top-left corner
    // render: the vectors drawn at a pixel (--show-vectors), the lights' gizmos (--gizmos), an
    // animation of this many frames turning about Y (--turntable) at `fps`.
    std::optional<std::pair<int, int>> vectorsAt;
    bool gizmos = false;
    int turntable = 0;
    double fps = 24.0;
    std::optional<int> crop;  // render: the margin around what is drawn, cut down to (--crop)
    double dpi = 0.0;  // render: the PNG's resolution (--dpi, or 300 with --print-size); 0: none written
    // check: the screenshots (folders expanded), each's student and students' scene file, and the
    // states those scene files give; --json, the tolerance per channel (out of 255), the field of
    // view when it is not to be searched; `output` the differences' picture (one screenshot) or
    // folder; the class's report (--report, HTML) and table (--csv).
    std::vector<std::string> checkFiles;
    std::vector<Submission> checkSubmissions;
    bool rotationsGiven = true;  // check: --rotate-x, --rotate-y or the scene file gave them (else they are searched)
    struct StudentScene {
        core::SceneState state;
        bool rotationsGiven = true;
    };
    std::map<std::string, StudentScene> studentScenes;  // by scene file
    std::map<std::string, std::string> studentSceneErrors;  // a scene file that could not be read: why
    std::string report, csv;
    bool json = false;
    int tolerance = 3;
    std::optional<double> fovy;
    // eggs: the rows whose names, family or order contain this (any case; empty: all), sorted by
    // a column, as a table or CSV.
    std::string eggsSearch, eggsSort = "name", eggsFormat = "table";
    std::string eggsPlot;  // eggs: the morphospace figure's PNG (--plot), if not empty
    // Remarks that are no error, for stderr: options that change nothing in what this command
    // makes, a pattern's dyes out of wax-resist order.
    std::vector<std::string> notes;
};

// A usage error: one line naming the option and what it allows; the program exits 2.
// The message is made one printable line (core::oneLine) whatever the user typed.
struct UsageError : std::runtime_error {
    explicit UsageError(const std::string& message) : std::runtime_error(core::oneLine(message)) {}
};


// The parsed command line, or nothing when --help or --version printed what was asked
// (exit 0). Throws UsageError for anything a user typed wrong.
std::optional<CommandLine> parseCommandLine(int argc, const char* const* argv);

}  // namespace lightlab::app
