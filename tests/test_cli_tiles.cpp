// tools/render-tiles as a user runs it: an image split into --region tiles, rendered by GNU
// parallel on this machine or by the Slurm array it writes (run here task by task), and joined
// by oiiotool, equals a single render pixel for pixel.
#include <catch2/catch.hpp>
#include <string>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

// Odd sizes, so the tiles' edges fall unevenly; a mirror and glass, so every tile has work.
const std::string kScene =
    mirror_and_glass_scene("image { width 41 height 29 samples 1 background 0.2 0.3 0.5 }");

std::string render_tiles(const std::string& args) {
    return "'" STRAHL_SOURCE_DIR "/tools/render-tiles' --strahl '" + kStrahl + "' " + args;
}

}  // namespace

TEST_CASE("render-tiles: four tiles on two local jobs equal one render, EXR and PNG", "[cli]") {
    Sandbox box;
    box.write("s.scene", kScene);
    // Flags after -- reach every tile: 4 samples in the tiles and in the single render.
    REQUIRE(box.run(strahl("render s.scene -o full.exr -q --spp 4")).code == 0);
    REQUIRE(box.run(strahl("render s.scene -o full.png -q --spp 4")).code == 0);
    const size_t files = box.file_count();

    Result exr = box.run(render_tiles("s.scene -o joined.exr --tiles 4 -j 2 --keep -- --spp 4"));
    INFO(exr.err);
    REQUIRE(exr.code == 0);
    const std::string joined = "joined 4 tiles of 41x29 into " + (box.dir / "joined.exr").string();
    REQUIRE(exr.out.rfind(joined + "\ntiles kept in ", 0) == 0);
    Result diff = box.run("idiff -fail 0 -warn 0 full.exr joined.exr");
    INFO(diff.out);
    CHECK(diff.code == 0);
    // Each tile a proper part of the frame, together the whole: a join that copied one tile
    // over the frame, or a grid with a gap, would fail above or here. x y width height in the
    // 41x29 frame: columns split at 20 and rows at 14 (Python's round takes halves to even).
    std::string folder = exr.out.substr(joined.size() + std::string("\ntiles kept in ").size());
    folder.erase(folder.find_last_not_of('\n') + 1);
    Result info = box.run("for f in '" + folder +
                          "'/tile-?.exr; do oiiotool \"$f\" --echo '{TOP.x} {TOP.y} {TOP.width} "
                          "{TOP.height} {TOP.full_width} {TOP.full_height}'; done");
    INFO(info.err);
    CHECK(info.out ==
          "0 0 20 14 41 29\n"
          "20 0 21 14 41 29\n"
          "0 14 20 15 41 29\n"
          "20 14 21 15 41 29\n");
    std::filesystem::remove_all(folder);

    // 8-bit output goes through 8-bit TIFF tiles: the same pixels as a PNG rendered whole.
    Result png = box.run(render_tiles("s.scene -o joined.png --tiles 4 -j 2 -- --spp 4"));
    INFO(png.err);
    REQUIRE(png.code == 0);
    diff = box.run("idiff -fail 0 -warn 0 full.png joined.png");
    INFO(diff.out);
    CHECK(diff.code == 0);
    // Without --keep the tiles' folder is gone: only the two joined images are new.
    CHECK(box.file_count() == files + 2);
}

TEST_CASE("render-tiles: the Slurm array, run task by task, equals one render", "[cli]") {
    Sandbox box;
    box.write("s.scene", kScene);
    REQUIRE(box.run(strahl("render s.scene -o full.png -q")).code == 0);
    Result w = box.run(render_tiles("s.scene -o joined.png --tiles 6 --slurm slurm"));
    INFO(w.err);
    REQUIRE(w.code == 0);
    CHECK(w.out.find("sbatch --dependency=afterok:$job") != std::string::npos);
    const std::string tiles = box.read("slurm/tiles.sbatch");
    CHECK(tiles.find("\n#SBATCH --array=0-5\n") != std::string::npos);
    // What Slurm would do: each array task with its id, then the join.
    for (int task = 0; task < 6; ++task) {
        Result t = box.run("SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                           " SLURM_CPUS_PER_TASK=1 bash slurm/tiles.sbatch");
        INFO(task << ": " << t.err);
        REQUIRE(t.code == 0);
    }
    Result join = box.run("bash slurm/join.sbatch");
    INFO(join.err);
    REQUIRE(join.code == 0);
    Result diff = box.run("idiff -fail 0 -warn 0 full.png joined.png");
    INFO(diff.out);
    CHECK(diff.code == 0);
}

TEST_CASE("render-tiles: input it cannot use is exit 2 and writes nothing", "[cli]") {
    Sandbox box;
    box.write("s.scene", kScene);
    const size_t files = box.file_count();
    // 41 tiles of a 41x29 image make a 41x1 grid of 1-pixel columns; 43 is prime and too wide.
    Result wide = box.run(render_tiles("s.scene -o j.exr --tiles 43"));
    CHECK(wide.code == 2);
    CHECK(wide.err == "render-tiles: 43 tiles do not fit a 41x29 image as a 43x1 grid\n");
    Result ext = box.run(render_tiles("s.scene -o j.gif"));
    CHECK(ext.code == 2);
    CHECK(ext.err.find("-o j.gif: the extension must be one of") != std::string::npos);
    Result bad = box.run(render_tiles("missing.scene -o j.exr"));
    CHECK(bad.code == 2);
    CHECK(bad.err.find("render-tiles: strahl could not render") != std::string::npos);
    CHECK(box.file_count() == files);
}
