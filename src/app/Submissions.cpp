#include "app/Submissions.h"

#include "app/Options.h"
#include "core/Text.h"
#include "core/Translate.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace lightlab::app {

namespace {

namespace fs = std::filesystem;

bool isPictureName(const fs::path& p) {
    const std::string name = p.filename().string();
    return core::endsWithIgnoringCase(name, ".png") || core::endsWithIgnoringCase(name, ".jpg") ||
           core::endsWithIgnoringCase(name, ".jpeg");
}

// A folder's entries, sorted by name (the order a file manager shows, the same on every run).
std::vector<fs::path> entries(const fs::path& folder) {
    std::vector<fs::path> out;
    std::error_code error;
    for (fs::directory_iterator i(folder, error), end; !error && i != end; i.increment(error)) out.push_back(i->path());
    std::sort(out.begin(), out.end());
    return out;
}

bool isFolder(const fs::path& p) {
    std::error_code error;
    return fs::is_directory(p, error);
}

}  // namespace

std::vector<Submission> submissions(const std::vector<std::string>& paths) {
    std::vector<Submission> out;
    for (const std::string& path : paths) {
        if (!isFolder(path)) {
            const fs::path p(path);
            const std::string parent = p.parent_path().filename().string();
            out.push_back({path, parent.empty() || parent == "." ? p.stem().string() : parent, ""});
            continue;
        }
        const std::size_t before = out.size();
        for (const fs::path& entry : entries(path)) {
            if (isFolder(entry)) {
                std::vector<fs::path> scenes, pictures;
                for (const fs::path& inner : entries(entry)) {
                    if (isFolder(inner)) continue;
                    if (core::endsWithIgnoringCase(inner.filename().string(), ".toml")) scenes.push_back(inner);
                    else if (isPictureName(inner)) pictures.push_back(inner);
                }
                if (scenes.size() > 1)
                    throw UsageError(core::fill(core::trn("check: the student's folder %s holds %d scene file (%s, %s): leave "
                                                          "one, the scene that student's screenshots show",
                                                          "check: the student's folder %s holds %d scene files (%s, %s): leave "
                                                          "one, the scene that student's screenshots show",
                                                          static_cast<long long>(scenes.size())),
                                                {core::quoted(entry.string()), core::quoted(scenes[0].string()),
                                                 core::quoted(scenes[1].string())}));
                for (const fs::path& picture : pictures)
                    out.push_back({picture.string(), entry.filename().string(), scenes.empty() ? "" : scenes[0].string()});
            } else if (isPictureName(entry)) {
                out.push_back({entry.string(), entry.stem().string(), ""});
            }
        }
        // A folder with no screenshot: refused where it is all there is, else a row of its own
        // (reading it says it is a folder) while the others are checked.
        if (out.size() == before && paths.size() == 1)
            throw UsageError(core::fill(core::tr("check: the folder %s holds no screenshot: .png, .jpg or .jpeg files, or students' "
                                                 "folders of them"),
                                        {core::quoted(path)}));
        if (out.size() == before) out.push_back({path, fs::path(path).filename().string(), ""});
    }
    return out;
}

}  // namespace lightlab::app
