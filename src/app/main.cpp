// The strahl executable: parses the command line and runs one subcommand. The only place that
// turns errors into messages and exit codes: 0 success, 1 runtime failure, 2 bad input.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "app/commands.h"
#include "core/diag.h"
#include "io/image_module.h"
#include "scene/suggest.h"

namespace {

/// The command line's errors in the form of every other error of strahl's.
std::string failure_message(const CLI::App*, const CLI::Error& e) {
    return fmt::format("strahl: error: {}\nRun with --help for more information.\n", e.what());
}

std::vector<std::string> command_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands(std::function<bool(const CLI::App*)>{}))
        names.push_back(sub->get_name());
    return names;
}

/// A first argument that is neither an option nor a command: CLI11 would only say that a
/// command is required. Named, with the nearest command, or how to render it if it is a file.
std::string unknown_command(const std::string& word, const std::vector<std::string>& names) {
    std::vector<std::string_view> candidates(names.begin(), names.end());
    std::string message = fmt::format("strahl: error: unknown command '{}'", word);
    if (auto near = strahl::suggest(word, candidates))
        message += fmt::format(" (did you mean '{}'?)", *near);
    else if (std::filesystem::is_regular_file(word))
        message += fmt::format(" (to render that file: strahl render {})", word);
    message += "; the commands are";
    for (size_t i = 0; i < names.size(); ++i)
        message += (i == 0 ? " " : i + 1 == names.size() ? " and " : ", ") + names[i];
    return message;
}

int run_command(int argc, char** argv) {
    using namespace strahl;
    CLI::App app{"strahl: an educational Whitted raytracer, and volumes by ray casting", "strahl"};
    app.set_version_flag("--version", std::string("strahl ") + STRAHL_VERSION);
    app.require_subcommand(1);
    app.footer("Run 'strahl COMMAND --help' for a command's options.");
    app.failure_message(failure_message);

    std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
    auto render = add_render_command(app);
    commands.emplace_back(app.get_subcommand("render"), render);
    auto volume = add_volume_command(app);
    commands.emplace_back(app.get_subcommand("volume"), volume);
    auto ray = add_ray_command(app);
    commands.emplace_back(app.get_subcommand("ray"), ray);
    auto view = add_view_command(app);
    commands.emplace_back(app.get_subcommand("view"), view);

    // Over a file-size limit (ulimit -f) a write should fail with an error the writer reports
    // and cleans up after, not kill the process half-way through a file.
    std::signal(SIGXFSZ, SIG_IGN);

    if (const std::vector<std::string> names = command_names(app);
        argc > 1 && argv[1][0] != '-' &&
        std::find(names.begin(), names.end(), argv[1]) == names.end()) {
        fmt::print(stderr, "{}\n", unknown_command(argv[1], names));
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Help and version go to stdout as the reports do, so that run() checks them too.
        std::ostringstream out, err;
        int code = app.exit(e, out, err);
        fmt::print(stdout, "{}", out.str());
        fmt::print(stderr, "{}", err.str());
        return code == 0 ? 0 : 2;
    }

    try {
        for (auto& [cmd, run] : commands)
            if (cmd->parsed()) return run();
    } catch (const InputError& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return 2;
    } catch (const RuntimeFailure& e) {
        fmt::print(stderr, "strahl: error: {}\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "strahl: error: out of memory\n");
        return 1;
    }
    return 0;
}

/// The command, and then the check that what it printed reached stdout: a report that cannot
/// be written (a full disk, `--json > /dev/full`) is a failure, not exit 0 with an empty file.
/// A write that fails part-way through a report throws (fmt); the last of it fails in the flush.
int run(int argc, char** argv) {
    int code = 0;
    int write_error = 0;
    try {
        code = run_command(argc, argv);
    } catch (const std::system_error& e) {
        if (!std::ferror(stdout)) {
            fmt::print(stderr, "strahl: error: {}\n", e.what());
            return 1;
        }
        write_error = e.code().value();
    }
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout) || write_error != 0) {
        // A write that failed earlier, in a flush of the command's own, left no reason.
        if (write_error == 0) write_error = errno;
        fmt::print(stderr, "strahl: error: cannot write to standard output{}\n",
                   write_error != 0 ? std::string(": ") + std::strerror(write_error) : "");
        return code == 0 ? 1 : code;
    }
    return code;
}

}  // namespace

int main(int argc, char** argv) {
    const int code = run(argc, argv);
    // With the image library in the process (or still loading, after bad input), end at once:
    // every file is written and closed by now, and a normal exit would wait for the loader and
    // then run its ~260 libraries' destructors. Sanitizer builds exit normally where they can,
    // so that LeakSanitizer still checks.
    if (strahl::image_module_started()) {
        std::fflush(nullptr);
#if defined(__SANITIZE_ADDRESS__)
        if (!strahl::image_module_loading()) return code;
#endif
        std::_Exit(code);
    }
    return code;
}
