// strahl's ray counts on SPD's balls and rings are within 10% of SPD's published counts.
#include <catch2/catch.hpp>
#include <cstdint>
#include <sstream>
#include <string>

#include "render/render.h"
#include "scene/load.h"

using namespace strahl;

namespace {

// SPD's reference setup (Readme "Testing Procedures"): 512x512 pixels with rays at the pixel
// corners, i.e. 513x513 eye rays, no subdivision, tree depth 5 counting the eye ray.
constexpr int kCornerRays = 513;
constexpr int kSamples = 1;
constexpr int kMaxDepth = 5;
// The Readme: the counts "should all be within about 10%".
constexpr double kTolerance = 0.10;

struct PublishedCounts {
    std::uint64_t eye;
    std::uint64_t reflect;
    std::uint64_t refract;
    std::uint64_t shadow;
};

// SPD Readme statistics table, default sizes: balls -s 4 (7382 primitives), rings -s 7 (8401).
constexpr PublishedCounts kBallsPublished{263169, 175095, 0, 954368};
constexpr PublishedCounts kRingsPublished{263169, 315236, 0, 1085002};

double relative_difference(std::uint64_t measured, std::uint64_t published) {
    return (static_cast<double>(measured) - static_cast<double>(published)) /
           static_cast<double>(published);
}

bool within_tolerance(std::uint64_t measured, std::uint64_t published) {
    const double diff = relative_difference(measured, published);
    return diff <= kTolerance && diff >= -kTolerance;
}

std::string describe(const char* kind, std::uint64_t measured, std::uint64_t published) {
    std::ostringstream out;
    out << kind << ": measured " << measured << ", published " << published;
    if (published != 0) {
        out << ", relative difference " << 100.0 * relative_difference(measured, published) << "%";
    }
    return out.str();
}

RayCounts render_counts(const std::string& relative_path) {
    Scene scene = load_scene(std::string(STRAHL_SOURCE_DIR) + "/" + relative_path);
    scene.image.width = kCornerRays;
    scene.image.height = kCornerRays;
    scene.image.samples = kSamples;
    scene.image.max_depth = kMaxDepth;
    return render(scene, RenderOptions{}).counts;
}

void check_against_published(const std::string& relative_path, const PublishedCounts& published) {
    const RayCounts counts = render_counts(relative_path);
    INFO(relative_path);
    INFO(describe("camera", counts.camera, published.eye));
    INFO(describe("shadow", counts.shadow, published.shadow));
    INFO(describe("reflection", counts.reflection, published.reflect));
    INFO(describe("refraction", counts.refraction, published.refract));
    CHECK(within_tolerance(counts.camera, published.eye));
    CHECK(within_tolerance(counts.shadow, published.shadow));
    CHECK(within_tolerance(counts.reflection, published.reflect));
    CHECK(counts.refraction == published.refract);
}

}  // namespace

TEST_CASE("spd counts: balls size 4 is within 10% of the published ray counts", "[spd]") {
    check_against_published("scenes/spd/balls-s4.nff", kBallsPublished);
}

TEST_CASE("spd counts: rings size 7 is within 10% of the published ray counts", "[spd]") {
    check_against_published("scenes/spd/rings-s7.nff", kRingsPublished);
}
