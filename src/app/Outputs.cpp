#include "app/Outputs.h"

#include "core/Translate.h"

#include <filesystem>
#include <set>
#include <sys/stat.h>

namespace lightlab::app {
namespace {

// Whether two names are one file that exists: the same device and inode.
bool sameFile(const std::string& a, const std::string& b) {
    struct stat sa {}, sb {};
    return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

struct Named {
    std::string what;  // "-o", "the screenshot" (in the reader's language)
    std::string path;
};

}  // namespace

std::vector<std::string> differencePaths(const std::vector<std::string>& screenshots, const std::string& output) {
    std::vector<std::string> paths(screenshots.size());
    if (output.empty()) return paths;
    std::error_code error;
    if (screenshots.size() == 1 && !std::filesystem::is_directory(output, error)) {
        paths[0] = output;
        return paths;
    }
    std::set<std::string> taken;  // a.png and other/a.png get a-check.png and a-check-2.png
    for (std::size_t i = 0; i < screenshots.size(); ++i) {
        const std::string stem = std::filesystem::path(screenshots[i]).stem().string() + "-check";
        for (int n = 1; n == 1 || taken.count(paths[i]); ++n) {
            std::string name = stem;
            if (n > 1) name.append("-").append(std::to_string(n));
            paths[i] = (std::filesystem::path(output) / name.append(".png")).string();
        }
        taken.insert(paths[i]);
    }
    return paths;
}

void refuseOutputsOverInputs(const CommandLine& c) {
    std::vector<Named> inputs, outputs;
    for (const std::string& file : c.checkFiles) inputs.push_back({core::tr("the screenshot"), file});
    if (!c.sceneFile.empty()) inputs.push_back({core::tr("the scene file (--scene)"), c.sceneFile});
    if (!c.state.patternFile.empty()) inputs.push_back({core::tr("the pattern file"), c.state.patternFile});
    if (c.command == Command::Check) {
        const std::vector<std::string> diffs = differencePaths(c.checkFiles, c.output);
        for (std::size_t i = 0; i < diffs.size(); ++i)
            if (!diffs[i].empty())
                outputs.push_back({diffs[i] == c.output ? std::string("-o")
                                                        : core::fill(core::tr("-o (the differences of %s)"), {core::quoted(c.checkFiles[i])}),
                                   diffs[i]});
    } else if (!c.output.empty()) {
        outputs.push_back({"-o", c.output});
    }
    if (!c.saveScene.empty()) outputs.push_back({"--save-scene", c.saveScene});
    if (!c.sceneOut.empty()) outputs.push_back({"--scene-out", c.sceneOut});
    for (const Named& out : outputs)
        for (const Named& in : inputs)
            if (sameFile(out.path, in.path))
                throw UsageError(core::fill(c.command == Command::Check && c.checkFiles.size() > 1
                                                ? core::tr("%s would write %s over %s %s, which lightlab reads: name another folder "
                                                           "(nothing was written)")
                                                : core::tr("%s would write %s over %s %s, which lightlab reads: name another file "
                                                           "(nothing was written)"),
                                            {out.what, core::quoted(out.path), in.what, core::quoted(in.path)}));
}

}  // namespace lightlab::app
