// `strahl ray`: the coursework's worked example (exercise 16) crossing by crossing, as text and
// as JSON, and its input errors.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

std::string exercise16() {
    return std::string("'") + STRAHL_SOURCE_DIR + "/scenes/exercise16.scene'";
}

}  // namespace

TEST_CASE("ray: the cylinder example enters at t = 0.5 and leaves at t = 0.75", "[ray]") {
    Sandbox box;
    Result r = box.run(strahl("ray " + exercise16() + " --from 61 -6 1 --dir -92 28 12"));
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("t = 0.5            enter     (15, 8, 7)"));
    CHECK_THAT(r.out, Catch::Contains("t = 0.75           exit      (-8, 15, 10)"));
    CHECK_THAT(r.out, Catch::Contains("'cylinder'"));
    CHECK_THAT(r.out, Catch::Contains("last exit to infinity"));
    // The shading tree: the camera ray's hit, its lights' shadow rays, the secondary rays.
    CHECK_THAT(r.out, Catch::Contains("ray at depth 1: hits 'cylinder' at t = 0.5, (15, 8, 7)"));
    CHECK_THAT(r.out, Catch::Contains("light 1: N.L = "));  // no label
    CHECK_THAT(r.out,
               Catch::Contains("light 2 'fill': N.L = -0.879070169: the surface faces away"));
    CHECK_THAT(r.out, Catch::Contains("refraction (x 0.7) at depth 2"));

    Result j = box.run(strahl("ray " + exercise16() + " --from 61 -6 1 --to -31 22 13 --json"));
    REQUIRE(j.code == 0);
    auto doc = nlohmann::json::parse(j.out);
    std::vector<double> ts;
    for (const auto& c : doc["crossings"])
        if (c["object"] == "'cylinder'") ts.push_back(c["t"].get<double>());
    REQUIRE(ts.size() == 2);
    CHECK(ts[0] == Approx(0.5).epsilon(1e-12));
    CHECK(ts[1] == Approx(0.75).epsilon(1e-12));
    auto p = doc["crossings"][1]["point"];
    CHECK(p[0].get<double>() == Approx(15.0).epsilon(1e-12));
    CHECK(p[1].get<double>() == Approx(8.0).epsilon(1e-12));
    CHECK(p[2].get<double>() == Approx(7.0).epsilon(1e-12));
    REQUIRE(doc["shading"]["hit"].get<bool>());
    CHECK(doc["shading"]["t"].get<double>() == Approx(0.5).epsilon(1e-12));
    CHECK(doc["shading"]["secondary"].size() == 2);
    REQUIRE(doc["shading"]["shadow_rays"].size() == 2);
    CHECK(doc["shading"]["shadow_rays"][0]["light_name"] == "");
    CHECK(doc["shading"]["shadow_rays"][1]["light_name"] == "fill");
}

TEST_CASE("ray: a ray needs exactly one of --dir and --to, and a direction", "[ray]") {
    Sandbox box;
    Result none = box.run(strahl("ray " + exercise16() + " --from 0 0 0"));
    CHECK(none.code == 2);
    CHECK_THAT(none.err, Catch::Contains("--dir X Y Z or a second point with --to"));
    Result same = box.run(strahl("ray " + exercise16() + " --from 1 2 3 --to 1 2 3"));
    CHECK(same.code == 2);
    CHECK_THAT(same.err, Catch::Contains("same point"));
}
