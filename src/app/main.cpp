// The strahl executable: parses the command line and runs one subcommand. The only place that
// turns errors into messages and exit codes: 0 success, 1 runtime failure, 2 bad input.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "app/commands.h"
#include "core/diag.h"
#include "io/image_module.h"

namespace {

int run(int argc, char** argv) {
    using namespace strahl;
    CLI::App app{"strahl: an educational Whitted raytracer, and volumes by ray casting", "strahl"};
    app.set_version_flag("--version", std::string("strahl ") + STRAHL_VERSION);
    app.require_subcommand(1);
    app.footer("Run 'strahl COMMAND --help' for a command's options.");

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

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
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
