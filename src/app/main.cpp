// lightlab: the window (default), `render` (headless PNG), `export` (mesh files), `probe` (one pixel explained),
// `check` (a screenshot of one's own program against the equations), `eggs` (the measured species' eggs).
// Exit status: 0 success, 2 usage error (one line naming the option), 1 runtime failure (one line
// saying what failed and what to do). No exception leaves main.
#include "app/Commands.h"
#include "app/Options.h"
#include "core/Text.h"
#include "core/Texture.h"
#include "core/Translate.h"
#include "io/Jpeg.h"

#include <csignal>
#include <iostream>
#include <new>

namespace {

using namespace lightlab::app;

int fail(int status, const std::string& message) {
    std::cerr << "lightlab: " << lightlab::core::oneLine(message) << std::endl;
    return status;
}

int run(int argc, char** argv) {
    // MATERIALS.md's maps from files (--texture FILE): a PNG or JPEG, as a screenshot is read.
    lightlab::core::setTextureLoader([](const std::string& file) {
        return std::make_shared<const lightlab::core::Image>(lightlab::io::readPicture(file));
    });
    // The language of the messages: the environment's, as gettext reads it, unless --lang says another.
    lightlab::core::setLanguage(lightlab::core::languageFromEnvironment());
    std::optional<CommandLine> commandLine;
    try {
        commandLine = parseCommandLine(argc, argv);
    } catch (const UsageError& e) {
        return fail(2, e.what());
    } catch (const std::bad_alloc&) {
        return fail(1, lightlab::core::tr("out of memory reading the command line and its files; free some memory or raise ulimit -v"));
    } catch (const std::exception& e) {
        return fail(1, e.what());
    }
    if (!commandLine) return 0;
    for (const std::string& note : commandLine->notes) std::cerr << lightlab::core::fill(lightlab::core::tr("lightlab: note: %s"), {lightlab::core::oneLine(note)}) << "\n";
    try {
        switch (commandLine->command) {
            case Command::View: return runView(*commandLine);
            case Command::Render: return runRender(*commandLine);
            case Command::Export: return runExport(*commandLine);
            case Command::Probe: return runProbe(*commandLine);
            case Command::Check: return runCheck(*commandLine);
            case Command::Eggs: return runEggs(*commandLine);
        }
    } catch (const std::bad_alloc&) {
        return fail(1, lightlab::core::tr("out of memory; try smaller --stacks, --slices, --width or --height, or raise ulimit -v"));
    } catch (const std::exception& e) {
        return fail(1, e.what());
    } catch (...) {
        return fail(1, lightlab::core::tr("an unexpected failure"));
    }
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    // Past a file-size limit (ulimit -f) a write fails with EFBIG and says so, instead of the
    // signal ending lightlab without a word (and leaving a temporary file).
    std::signal(SIGXFSZ, SIG_IGN);
    const int status = run(argc, argv);
    // A full or closed standard output is a failure too.
    if (std::cout.flush()) return status;
    std::cerr << "lightlab: " << lightlab::core::tr("cannot write to standard output (a full disk, or a closed pipe?)") << std::endl;
    return status == 0 ? 1 : status;
}
