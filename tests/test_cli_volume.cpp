// `strahl volume` as a user meets it: the report, the JSON keys, the CSV convergence table, the
// thickness map, and the guard rails' exit code 2 with a hint and no map written.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <utility>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

const char* kSolids = R"(# Two solids, no camera needed for a fitted view.
material "m" { color 1 1 1 }
sphere "ball" { center 0 0 0  radius 1  material "m" }
cylinder "post" { base 3 0 0  top 3 2 0  radius 0.5  material "m" }
)";

const double kPi = 3.14159265358979323846;
const double kExact = 4.0 / 3.0 * kPi + kPi * 0.25 * 2.0;

}  // namespace

TEST_CASE("volume: the text report", "[volume]") {
    Sandbox box;
    box.write("solids.scene", kSolids);
    Result r = box.run(strahl("volume solids.scene --rays 512"));
    REQUIRE(r.code == 0);
    CHECK(r.err.empty());
    for (const char* line :
         {"solids        2 measured", "volume", "error         standard error", "centroid",
          "closed form", "'ball'", "'post'", "entry to exit", "miss"})
        CHECK_THAT(r.out, Catch::Contains(line));
}

TEST_CASE("volume: the method line names the projection used", "[volume]") {
    Sandbox box;
    box.write("solids.scene", kSolids);
    box.write("seen.scene", std::string(kSolids) +
                                "perspective { eye 1 1 -12  look_at 1 0.5 0  up 0 1 0  fov 40 }\n");
    CHECK_THAT(box.run(strahl("volume solids.scene --rays 64")).out,
               Catch::Contains("method        parallel projection, 64 rays per side"));
    CHECK_THAT(box.run(strahl("volume solids.scene --rays 64 --projection central")).out,
               Catch::Contains("central projection (exact solid-angle weights)"));
    // The scene's camera decides: a perspective camera is a central view, said so.
    Result r = box.run(strahl("volume seen.scene --rays 64 --camera scene --json"));
    REQUIRE(r.code == 0);
    CHECK(nlohmann::json::parse(r.out)["projection"] == "central");
    CHECK_THAT(box.run(strahl("volume seen.scene --rays 64 --camera scene")).out,
               Catch::Contains("central projection"));
}

TEST_CASE("volume: --json has the volume, its error, the rays and the time", "[volume]") {
    Sandbox box;
    box.write("solids.scene", kSolids);
    Result r = box.run(strahl("volume solids.scene --rays 512 --json"));
    REQUIRE(r.code == 0);
    auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"volume", "std_error", "rays", "seconds", "centroid", "segments",
                            "closed_form", "error_method"})
        CHECK(j.contains(key));
    double v = j["volume"].get<double>();
    CHECK(std::abs(v / kExact - 1.0) < 1e-4);
    CHECK(j["std_error"].get<double>() > 0.0);
    CHECK(j["rays"].get<long long>() > 4 * 500 * 500 / 2);
    CHECK(j["closed_form"]["sum_is_exact"].get<bool>());
    CHECK(j["segments"]["entry_to_exit"].get<long long>() > 0);
}

TEST_CASE("volume: --convergence csv prints the table", "[volume]") {
    Sandbox box;
    box.write("solids.scene", kSolids);
    Result r = box.run(strahl("volume solids.scene --rays 128 --replicas 2 --convergence csv"));
    REQUIRE(r.code == 0);
    CHECK(r.out.rfind("n,rays,volume,relative_error,relative_std_error,seconds\n", 0) == 0);
    CHECK_THAT(r.out, Catch::Contains("\n16,"));
    CHECK_THAT(r.out, Catch::Contains("\n128,"));
}

TEST_CASE("volume: --map writes the thickness image", "[volume]") {
    Sandbox box;
    box.write("solids.scene", kSolids);
    Result r = box.run(strahl("volume solids.scene --rays 64 --map thick.png --map-size 64"));
    REQUIRE(r.code == 0);
    CHECK(box.exists("thick.png"));
    CHECK_THAT(r.out, Catch::Contains("wrote thick.png"));
}

TEST_CASE("volume: guard rails exit 2 with a hint, and write nothing", "[volume]") {
    Sandbox box;
    SECTION("a solid not wholly in the scene camera's view") {
        box.write("narrow.scene",
                  std::string(kSolids) + "perspective { eye 0 0 -3  look_at 0 0 0  fov 10 }\n");
        Result r = box.run(strahl("volume narrow.scene --camera scene --rays 32 --map m.png"));
        CHECK(r.code == 2);
        // At the solid's statement, with what to change about the scene's camera.
        CHECK_THAT(r.err, Catch::StartsWith(
                              "narrow.scene:3:1: error: 'ball' is not wholly inside the view"));
        CHECK_THAT(r.err, Catch::Contains("leaving out --camera scene"));
        CHECK_THAT(r.err, !Catch::Contains("--margin"));  // which the scene's camera ignores
        CHECK_FALSE(box.exists("m.png"));
    }
    SECTION("the camera inside a solid") {
        box.write("inside.scene",
                  std::string(kSolids) + "perspective { eye 0 0 0  look_at 0 0 1  fov 60 }\n");
        Result r = box.run(strahl("volume inside.scene --camera scene --rays 32"));
        CHECK(r.code == 2);
        CHECK_THAT(r.err,
                   Catch::StartsWith("inside.scene:3:1: error: the camera is inside 'ball'"));
    }
    SECTION("flags the view would ignore are refused, each saying what it applies to") {
        box.write("camera.scene",
                  std::string(kSolids) + "perspective { eye 0 0 -30  look_at 0 0 0  fov 40 }\n");
        const std::pair<const char*, const char*> refused[] = {
            {"--camera scene --projection parallel", "contradicts --camera scene"},
            {"--camera scene --margin 2", "--margin sizes a fitted view"},
            {"--camera scene --distance 5", "--distance sizes a fitted view"},
            {"--distance 5", "add --projection central"},
            {"--split 3", "add --adaptive"},
            {"--views 3 --dir 0 0 1", "--views 3 takes 3 fixed directions"},
            {"--exact 4.2", "add --convergence"},
        };
        for (const auto& [flags, message] : refused) {
            CAPTURE(flags);
            Result r = box.run(strahl(std::string("volume camera.scene --rays 32 ") + flags));
            CHECK(r.code == 2);
            CHECK_THAT(r.err, Catch::StartsWith("strahl: error: "));
            CHECK_THAT(r.err, Catch::Contains(message));
            CHECK(r.out.empty());
        }
        // Where they agree or apply, the same flags are taken.
        for (const char* flags :
             {"--camera scene --projection central", "--projection central --distance 5",
              "--adaptive --split 3", "--views 1 --dir 0 0 1", "--views 3",
              "--exact 4.2 --convergence"})
            CHECK(box.run(strahl(std::string("volume camera.scene --rays 32 -q ") + flags)).code ==
                  0);
    }
    SECTION("an unbounded solid, positioned") {
        box.write("pipe.scene", "cylinder { base 0 0 0  top 0 1 0  radius 1  infinite }\n");
        Result r = box.run(strahl("volume pipe.scene --rays 32"));
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::StartsWith("pipe.scene:1:1: error: the cylinder"));
        CHECK_THAT(r.err, Catch::Contains("unbounded"));
    }
    SECTION("flags out of range, and the pyramid weights without central projection") {
        box.write("solids.scene", kSolids);
        CHECK(box.run(strahl("volume solids.scene --rays 1")).code == 2);
        CHECK(box.run(strahl("volume solids.scene --projection sideways")).code == 2);
        Result r = box.run(strahl("volume solids.scene --weights pyramid"));
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("--projection central"));
        Result d = box.run(strahl("volume solids.scene --dir 0 0 0"));
        CHECK(d.code == 2);
        CHECK_THAT(d.err, Catch::Contains("non-zero"));
    }
}

TEST_CASE("volume: notes and errors name a solid's kind once", "[volume]") {
    Sandbox box;
    // Each left-out or unbounded shape, with and without a name: the kind put before a label
    // that begins with it reads "the cylinder cylinder at ...", "the intersection intersection".
    box.write("open.scene", R"(sphere { center 0 0 0  radius 1 }
cylinder { base 3 0 0  top 3 1 0  radius 0.5  open }
cone "funnel" { base -3 0 0  top -3 1 0  base_radius 0.5  top_radius 0.2  open }
plane { point 0 -1 0  normal 0 1 0 }
plane "wall" { point 0 0 9  normal 0 0 -1 }
cylinder { base 0 5 0  top 1 5 0  radius 0.5  open  rotate 0 1 0 30 }
)");
    box.write("wedge.scene",
              "intersection {\n  plane { point 0 0 0  normal 0 1 0 }\n"
              "  plane { point 0 0 0  normal 1 0 0 }\n}\n");
    box.write("pipe.scene", "cylinder { base 0 0 0  top 0 1 0  radius 1  infinite }\n");
    box.write("named.scene", "cylinder \"pipe\" { base 0 0 0  top 0 1 0  radius 1  infinite }\n");
    Result open = box.run(strahl("volume open.scene --rays 32"));
    REQUIRE(open.code == 0);
    for (const char* note : {
             "  note: left out the open cylinder at open.scene:2:1: an open surface encloses "
             "no volume\n",
             "  note: left out the open cone 'funnel': an open surface encloses no volume\n",
             "  note: left out the plane at open.scene:4:1: a half-space has no finite volume\n",
             "  note: left out the plane 'wall': a half-space has no finite volume\n",
             "  note: left out the open cylinder at open.scene:6:1: an open surface encloses "
             "no volume\n",
         })
        CHECK_THAT(open.out, Catch::Contains(note));
    const std::pair<const char*, const char*> refused[] = {
        {"wedge", "wedge.scene:1:1: error: the intersection at wedge.scene:1:1 has no bound"},
        {"pipe", "pipe.scene:1:1: error: the cylinder at pipe.scene:1:1 is unbounded"},
        {"named", "named.scene:1:1: error: the cylinder 'pipe' is unbounded"},
    };
    for (const auto& [scene, message] : refused) {
        CAPTURE(scene);
        Result r = box.run(strahl(std::string("volume ") + scene + ".scene --rays 32"));
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::StartsWith(message));
    }
    // No word twice in a row anywhere in what the commands say about these scenes.
    const std::regex doubled(R"(\b([A-Za-z]+) \1\b)");
    box.write("csg.scene", R"(perspective { eye 0 0.5 -6  look_at 0 0.5 0 }
point_light { position 3 4 -5 }
intersection { sphere { center 0 0 0  radius 1 }  box { min -0.8 -0.8 -0.8  max 0.8 0.8 0.8 } }
cylinder { base 2 0 0  top 2 1 0  radius 0.5  open }
)");
    for (const char* command :
         {"volume open.scene --rays 32", "volume open.scene --rays 32 --json", "volume wedge.scene",
          "volume pipe.scene", "volume named.scene", "volume csg.scene --rays 32",
          "volume csg.scene --rays 32 --camera scene", "ray csg.scene --from 0 0 -6 --dir 0 0 1",
          "ray csg.scene --from 2 0.5 -6 --dir 0 0 1",
          "ray open.scene --from 3 0.5 -6 --dir 0 0 1 --json",
          "ray wedge.scene --from 0.5 0.5 -6 --dir 0 0 1"}) {
        CAPTURE(command);
        Result r = box.run(strahl(command));
        CHECK_FALSE(std::regex_search(r.out, doubled));
        CHECK_FALSE(std::regex_search(r.err, doubled));
    }
}

TEST_CASE("volume: what is left out is listed, in the text and in --json", "[volume]") {
    Sandbox box;
    box.write("floor.scene", R"(sphere "ball" { center 0 1 0  radius 1 }
polygon "floor" { vertices -5 0 -5  -5 0 5  5 0 5  5 0 -5 }
)");
    Result r = box.run(strahl("volume floor.scene --rays 128 --json"));
    REQUIRE(r.code == 0);
    auto j = nlohmann::json::parse(r.out);
    CHECK(std::abs(j["volume"].get<double>() / (4.0 / 3.0 * kPi) - 1.0) < 1e-3);
    REQUIRE(j["left_out"].size() == 1);
    CHECK(j["left_out"][0]["what"] == "'floor'");
    CHECK(j["left_out"][0]["at"] == "floor.scene:2:1");
    CHECK(j["left_out"][0]["surfaces"] == 1);
    CHECK(j["left_out"][0]["open_edges"] == 4);
    CHECK(j["warnings"].empty());
    Result t = box.run(strahl("volume floor.scene --rays 128"));
    CHECK_THAT(t.out, Catch::Contains("solids        1 measured, 1 left out (see the notes)"));
    CHECK_THAT(t.out, Catch::Contains("note: left out 'floor': it does not close a solid: 4 "
                                      "edges belong to one surface only"));
    // The sum of the solids is the ball's, never -inf from the surface's endless line.
    CHECK_THAT(t.out, !Catch::Contains("-inf") && !Catch::Contains("the solids overlap"));
    // Nothing left: exit 2, saying why.
    box.write("only.scene", "polygon { vertices -5 0 -5  -5 0 5  5 0 5  5 0 -5 }\n");
    Result none = box.run(strahl("volume only.scene"));
    CHECK(none.code == 2);
    CHECK_THAT(none.err,
               Catch::Contains("nothing to measure") && Catch::Contains("does not close a solid"));
}

TEST_CASE("volume: the groups are reported, each with its window's rays", "[volume]") {
    Sandbox box;
    box.write("far.scene",
              "sphere { center 0 0 0  radius 1 }\nsphere { center 100000 0 0  radius 1 }\n");
    Result r = box.run(strahl("volume far.scene --rays 256"));
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("groups        2 windows, one for each group of solids "
                                      "whose boxes overlap"));
    CHECK_THAT(r.out,
               Catch::Contains("1 solid from the sphere at far.scene:2:1, 181 rays per side"));
    auto j = nlohmann::json::parse(box.run(strahl("volume far.scene --rays 256 --json")).out);
    REQUIRE(j["groups"].size() == 2);
    CHECK(j["groups"][1]["rays_per_side"] == 181);
    CHECK(std::abs(j["volume"].get<double>() / (8.0 / 3.0 * kPi) - 1.0) < 1e-3);
}

TEST_CASE("volume: directions of any size, and a margin above 1", "[volume]") {
    Sandbox box;
    box.write("solids.scene", kSolids);
    Result huge = box.run(strahl("volume solids.scene --rays 64 --dir 1e300 1e300 0 --json"));
    CHECK(huge.code == 0);
    Result one = box.run(strahl("volume solids.scene --rays 64 --margin 1"));
    CHECK(one.code == 2);
    CHECK_THAT(one.err, Catch::Contains("--margin must be more than 1"));
    CHECK(box.run(strahl("volume solids.scene --rays 64 --margin 1.001 -q")).code == 0);
}

TEST_CASE("volume: hints under --camera scene point to what works with it", "[volume]") {
    Sandbox box;
    box.write("inside.scene",
              std::string(kSolids) + "perspective { eye 0 0 0  look_at 0 0 1  fov 60 }\n");
    Result r = box.run(strahl("volume inside.scene --camera scene --rays 32"));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("leave out --camera scene"));
    CHECK_THAT(r.err, !Catch::Contains("--projection parallel"));
    // --views with the scene's camera: positions around its look_at, not a refusal.
    box.write("seen.scene",
              std::string(kSolids) + "perspective { eye 1 1 -14  look_at 1 0.5 0  fov 40 }\n");
    Result v = box.run(strahl("volume seen.scene --camera scene --views 3 --rays 64 --json"));
    REQUIRE(v.code == 0);
    CHECK(nlohmann::json::parse(v.out)["views"].size() == 3);
}

TEST_CASE("volume: --adaptive needs more than one lattice to measure its error", "[volume]") {
    Sandbox box;
    box.write("solids.scene", kSolids);
    Result r = box.run(strahl("volume solids.scene --adaptive --replicas 1"));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--replicas 2 or more"));
}

TEST_CASE("volume: no NaN, no inf, and flags that cannot apply refused", "[volume]") {
    Sandbox box;
    box.write("empty.scene",
              "difference { box { min 0 0 0  max 1 1 1 }  box { min 0 0 0  max 1 1 1 } }\n");
    for (const char* flags : {"--convergence", "--convergence csv", "--convergence --json"}) {
        CAPTURE(flags);
        Result r = box.run(strahl(std::string("volume empty.scene --rays 64 ") + flags));
        CHECK(r.code == 0);
        CHECK_THAT(r.out,
                   !Catch::Contains("nan") && !Catch::Contains("inf ") && !Catch::Contains("inf,"));
    }
    box.write("ball.scene", "sphere { center 0 0 0  radius 1 }\n");
    Result tiny = box.run(strahl("volume ball.scene --exact 1e-320"));
    CHECK(tiny.code == 2);
    CHECK_THAT(tiny.err, Catch::Contains("--exact must be a positive volume from"));
    box.write(
        "ortho.scene",
        "orthographic { eye 0 0 -5  look_at 0 0 0  width 4 }\nsphere { center 0 0 0  radius 1 }\n");
    Result pyramid = box.run(strahl("volume ortho.scene --camera scene --weights pyramid"));
    CHECK(pyramid.code == 2);
    CHECK_THAT(pyramid.err, Catch::Contains("the scene's camera is orthographic"));
}
