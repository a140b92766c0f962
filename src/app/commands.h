// The subcommands of the strahl executable: each registers its flags on the CLI11 app and
// runs when chosen. Commands throw InputError or RuntimeFailure; main() picks the exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace strahl {

/// The help of every command's scene argument: the files load_scene reads, by extension.
inline constexpr const char* kSceneFileHelp =
    "Scene file (.scene, .nff, or a mesh: .obj .stl .ply .off)";

/// `strahl render`: registers the subcommand; the returned function runs it.
std::function<int()> add_render_command(CLI::App& app);

/// `strahl volume`.
std::function<int()> add_volume_command(CLI::App& app);

/// `strahl ray`.
std::function<int()> add_ray_command(CLI::App& app);

/// `strahl view`.
std::function<int()> add_view_command(CLI::App& app);

}  // namespace strahl
