// strahl's ray counts on SPD's balls, rings, gears and mount are within 10% of SPD's published
// counts: the eye rays that hit, and the reflected, refracted and shadow rays.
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

// SPD Readme statistics table, default sizes: balls -s 4 (7382 primitives), rings -s 7 (8401),
// gears -s 4 (9345), mount -s 6 (8196). `eye` counts the eye rays that hit something.
// scenes/spd/mount.nff is mount at size 4 (512 triangles and the 4 glass spheres): the counts
// follow the mountain's outline and the spheres, which size 4 already has, so it is held to the
// size-6 figures.
constexpr PublishedCounts kBallsPublished{263169, 175095, 0, 954368};
constexpr PublishedCounts kRingsPublished{263169, 315236, 0, 1085002};
constexpr PublishedCounts kGearsPublished{245086, 304643, 207564, 2246955};
constexpr PublishedCounts kMountPublished{173125, 354769, 354769, 412922};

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
    INFO(describe("camera hits", counts.camera_hits, published.eye));
    INFO(describe("shadow", counts.shadow, published.shadow));
    INFO(describe("reflection", counts.reflection, published.reflect));
    INFO(describe("refraction", counts.refraction, published.refract));
    CHECK(counts.camera == static_cast<std::uint64_t>(kCornerRays * kCornerRays));
    CHECK(within_tolerance(counts.camera_hits, published.eye));
    CHECK(within_tolerance(counts.shadow, published.shadow));
    CHECK(within_tolerance(counts.reflection, published.reflect));
    // No transmitter, no refracted ray; otherwise within the tolerance too.
    if (published.refract == 0)
        CHECK(counts.refraction == 0);
    else
        CHECK(within_tolerance(counts.refraction, published.refract));
}

}  // namespace

TEST_CASE("spd counts: balls size 4 is within 10% of the published ray counts", "[spd]") {
    check_against_published("scenes/spd/balls-s4.nff", kBallsPublished);
}

TEST_CASE("spd counts: rings size 7 is within 10% of the published ray counts", "[spd]") {
    check_against_published("scenes/spd/rings-s7.nff", kRingsPublished);
}

TEST_CASE("spd counts: gears size 4 is within 10% of the published ray counts", "[spd]") {
    // Its glass has Ks 0, yet SPD counts more reflected rays than eye rays that hit: every
    // transmitter spawns a reflected ray (docs/nff.md).
    check_against_published("scenes/spd/gears-s4.nff", kGearsPublished);
}

TEST_CASE("spd counts: mount size 4 is within 10% of the published ray counts", "[spd]") {
    check_against_published("scenes/spd/mount.nff", kMountPublished);
}
