// `lightlab check`: screenshots against the equations and the mistakes, one verdict each; for a
// class, its report and table too.
#include "app/CheckRenders.h"
#include "app/CheckReport.h"
#include "app/ClassReport.h"
#include "app/CommandSupport.h"
#include "app/Commands.h"
#include "app/Outputs.h"
#include "core/Check.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/Jpeg.h"
#include "io/Png.h"
#include "ui/Label.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab::app {
namespace {

// The differences' picture of a check, each panel named at its top.
void labelCheckPanels(core::Image& diff, const core::CheckResult& r) {
    const int panels = diff.width / std::max(1, r.found.width);
    const int scale = std::max(1, r.found.height / 300);
    const std::string mistake = core::fill(core::tr("with the mistake %s"), {core::mistakeName(r.mistake)});
    const std::string yours = core::tr("yours"), lightlab = core::tr("lightlab's"), differences = core::tr("differences from lightlab's");
    const std::vector<std::string> names = panels == 4 ? std::vector<std::string>{yours, lightlab, mistake, differences}
                                                       : std::vector<std::string>{yours, lightlab, differences};
    for (int i = 0; i < panels && i < int(names.size()); ++i) {
        const int x = i * r.found.width + 4 * scale, y = 4 * scale;
        ui::drawLabel(diff, x + scale, y + scale, names[std::size_t(i)], scale, i * r.found.width, (i + 1) * r.found.width, {0, 0, 0});
        ui::drawLabel(diff, x, y, names[std::size_t(i)], scale, i * r.found.width, (i + 1) * r.found.width, {255, 255, 255});
    }
}

}  // namespace

int runCheck(const CommandLine& c) {
    CheckRenders renders;
    const core::CheckRender render = renders.function();
    const bool classReport = !c.report.empty() || !c.csv.empty();
    const bool several = c.checkSubmissions.size() > 1;
    const ProgressLine progress(c.checkSubmissions.size(), 10);
    int status = 0;
    const std::vector<std::string> diffPaths = differencePaths(c.checkFiles, c.output);
    std::vector<ClassRow> rows;
    for (std::size_t i = 0; i < c.checkSubmissions.size(); ++i) {
        const Submission& submission = c.checkSubmissions[i];
        const std::string& file = submission.file;
        ClassRow row{submission, std::nullopt, "", {}, {}};
        core::CheckOptions options;
        options.tolerance = c.tolerance;
        options.fovy = c.fovy;
        options.diffImage = !c.output.empty() || !c.report.empty();
        core::Image picture;
        try {
            if (!submission.sceneFile.empty() && c.studentSceneErrors.count(submission.sceneFile))
                throw std::runtime_error(core::fill(core::tr("its scene file: %s"), {c.studentSceneErrors.at(submission.sceneFile)}));
            picture = io::readPicture(file, &options.lossy);
        } catch (const std::runtime_error& e) {
            // A file that cannot be read: said, and the others still checked; the exit status says 2.
            if (c.json) std::cout << checkErrorJson(file, e.what()) << "\n";
            std::cerr << "lightlab: check: " << core::oneLine(e.what()) << std::endl;
            status = 2;
            row.error = core::oneLine(e.what());
            if (classReport) rows.push_back(std::move(row));
            continue;
        }
        const bool own = !submission.sceneFile.empty();
        const core::SceneState& state = own ? c.studentScenes.at(submission.sceneFile).state : c.state;
        options.searchRotations = !(own ? c.studentScenes.at(submission.sceneFile).rotationsGiven : c.rotationsGiven);
        core::CheckResult result = core::checkPicture(picture, state, render, options);
        std::string diffPath;
        if (options.diffImage && result.diff.width > 0) {
            labelCheckPanels(result.diff, result);
            if (!c.output.empty()) {
                diffPath = diffPaths[i];
                io::writePng(diffPath, result.diff);
            }
        }
        std::cout << (c.json ? checkJson(file, result, diffPath) + "\n" : checkReport(file, result, diffPath, !c.output.empty()))
                  << std::flush;
        if (result.verdict != core::Verdict::Correct && status == 0) status = 1;
        if (classReport) {
            row.thumbnail = smallPng(picture, THUMBNAIL_WIDTH);
            if (!c.report.empty() && result.diff.width > 0) row.differences = smallPng(result.diff, DIFFERENCES_WIDTH);
            result.diff = {};
            row.result = std::move(result);
            rows.push_back(std::move(row));
        }
        if (several)
            progress.report(i + 1, core::fill(core::tr("checked %s of %s screenshots (%s pictures drawn, %s reused)"),
                                              {std::to_string(i + 1), std::to_string(c.checkSubmissions.size()),
                                               std::to_string(renders.drawn()), std::to_string(renders.reused())}));
    }
    if (!c.report.empty()) {
        writeClassReport(c.report, rows);
        std::cerr << "lightlab: check: "
                  << core::fill(core::tr("wrote %s (the class's report: open it in a browser)"), {core::quoted(c.report)}) << std::endl;
    }
    if (!c.csv.empty()) {
        writeClassCsv(c.csv, rows);
        std::cerr << "lightlab: check: " << core::fill(core::tr("wrote %s (a row for each screenshot)"), {core::quoted(c.csv)})
                  << std::endl;
    }
    return status;
}

}  // namespace lightlab::app
