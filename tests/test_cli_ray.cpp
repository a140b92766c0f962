// `strahl ray`: the coursework's worked example (exercise 16) crossing by crossing, as text and
// as JSON, with the Probe; camera rays through a pixel against the render and its `object`
// AOV; the segment categories; the SVG figure; and the input errors.
#include <array>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

std::string exercise16() {
    return std::string("'") + STRAHL_SOURCE_DIR + "/scenes/exercise16.scene'";
}

using Rgb = std::array<int, 3>;

/// An 8-bit binary PPM (P6) as strahl writes it: width, height, then RGB rows from the top.
struct Ppm {
    int width = 0, height = 0;
    std::string rgb;
    Rgb at(int x, int y) const {
        size_t i =
            3 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
        return {static_cast<unsigned char>(rgb[i]), static_cast<unsigned char>(rgb[i + 1]),
                static_cast<unsigned char>(rgb[i + 2])};
    }
};

Ppm read_ppm(const std::string& bytes) {
    std::istringstream in(bytes);
    auto next_int = [&] {
        in >> std::ws;
        while (in.peek() == '#') {  // a comment line
            std::string skip;
            std::getline(in, skip);
            in >> std::ws;
        }
        int v = 0;
        in >> v;
        return v;
    };
    std::string magic;
    in >> magic;
    REQUIRE(magic == "P6");
    Ppm p;
    p.width = next_int();
    p.height = next_int();
    REQUIRE(next_int() == 255);
    in.get();  // the one whitespace byte before the pixels
    p.rgb.assign(std::istreambuf_iterator<char>(in), {});
    REQUIRE(p.rgb.size() == 3 * static_cast<size_t>(p.width) * static_cast<size_t>(p.height));
    return p;
}

/// Three objects and the background, small enough to check pixel by pixel.
/// A colour PFM ("PF") as strahl writes it: width, height, scale -1 (little-endian), then RGB
/// floats in rows from the bottom.
struct Pfm {
    int width = 0, height = 0;
    std::string data;
    /// Pixel (x, y), y counted from the top as in the render.
    std::array<float, 3> at(int x, int y) const {
        std::array<float, 3> rgb{};
        const size_t row = static_cast<size_t>(height - 1 - y);
        for (size_t c = 0; c < 3; ++c) {
            const size_t at =
                4 * (3 * (row * static_cast<size_t>(width) + static_cast<size_t>(x)) + c);
            std::uint32_t bits = 0;
            for (size_t i = 0; i < 4; ++i)
                bits |= std::uint32_t{static_cast<unsigned char>(data[at + i])} << (8 * i);
            rgb[c] = std::bit_cast<float>(bits);
        }
        return rgb;
    }
};

Pfm read_pfm(const std::string& bytes) {
    std::istringstream in(bytes);
    std::string magic, scale;
    Pfm p;
    in >> magic >> p.width >> p.height >> scale;
    REQUIRE(magic == "PF");
    REQUIRE(scale == "-1.0");
    in.get();  // the one whitespace byte before the samples
    p.data.assign(std::istreambuf_iterator<char>(in), {});
    REQUIRE(p.data.size() == 12 * static_cast<size_t>(p.width) * static_cast<size_t>(p.height));
    return p;
}

std::string objects_scene(const std::string& camera) {
    return "image { width 40 height 30 samples 4 background 0.2 0.3 0.5 }\n" + camera +
           "\npoint_light { position 4 6 -5 }\n"
           "sphere \"left\" { center -1.2 0 0  radius 1 }\n"
           "box \"right\" { min 0.6 -0.9 -0.5  max 2.1 0.4 0.7 }\n"
           "cylinder \"post\" { base 0 -2 1.5  top 0 2 1.5  radius 0.3 }\n";
}

const char* kPerspective = "perspective { eye 0.4 1.1 -6  look_at 0 0 0  fov 40 }";
const char* kOrthographic = "orthographic { eye 0.4 1.1 -6  look_at 0 0 0  width 5.5 }";

/// Eight pairs of neighbours, spread over the image, that show different things in the object
/// AOV (where a ray half a pixel off, or a flipped row, names the other one), and the four
/// corners. Each pixel costs a run of strahl: a second under the sanitizers.
std::vector<std::pair<int, int>> pixels_to_check(const Ppm& aov) {
    std::vector<std::array<int, 4>> edges;  // x, y and its differing neighbour
    for (int y = 0; y < aov.height; ++y)
        for (int x = 0; x < aov.width; ++x) {
            if (x + 1 < aov.width && aov.at(x, y) != aov.at(x + 1, y))
                edges.push_back({x, y, x + 1, y});
            else if (y + 1 < aov.height && aov.at(x, y) != aov.at(x, y + 1))
                edges.push_back({x, y, x, y + 1});
        }
    std::vector<std::pair<int, int>> picked{
        {0, 0}, {aov.width - 1, 0}, {0, aov.height - 1}, {aov.width - 1, aov.height - 1}};
    for (size_t i = 0; i < 8 && !edges.empty(); ++i) {
        const auto& e = edges[i * edges.size() / 8];
        picked.push_back({e[0], e[1]});
        picked.push_back({e[2], e[3]});
    }
    return picked;
}

/// `strahl ray --pixel` names the object the AOV shows at every picked pixel: one colour per
/// object, a different one for each, black exactly where the ray misses.
void check_against_object_aov(const std::string& camera) {
    Sandbox box;
    box.write("s.scene", objects_scene(camera));
    REQUIRE(box.run(strahl("render s.scene --aov object -o aov.ppm --quiet")).code == 0);
    Ppm aov = read_ppm(box.read("aov.ppm"));
    REQUIRE(aov.width == 40);
    std::vector<std::pair<int, int>> pixels = pixels_to_check(aov);
    REQUIRE(pixels.size() == 20);
    const Rgb black{0, 0, 0};
    std::map<std::string, Rgb> color_of;
    int misses = 0;
    for (auto [x, y] : pixels) {
        Result r = box.run(
            strahl("ray s.scene --json --pixel " + std::to_string(x) + " " + std::to_string(y)));
        REQUIRE(r.code == 0);
        auto doc = nlohmann::json::parse(r.out);
        INFO("pixel " << x << " " << y);
        CHECK(doc["pixel"]["position"][0].get<double>() == x + 0.5);
        CHECK(doc["pixel"]["position"][1].get<double>() == y + 0.5);
        Rgb seen = aov.at(x, y);
        if (!doc["shading"]["hit"].get<bool>()) {
            ++misses;
            CHECK(seen == black);
            continue;
        }
        CHECK(seen != black);
        auto [it, fresh] = color_of.emplace(doc["shading"]["object"].get<std::string>(), seen);
        CHECK(it->second == seen);
    }
    CHECK(misses > 0);
    REQUIRE(color_of.size() == 3);
    std::vector<Rgb> colors;
    for (const auto& [object, c] : color_of) colors.push_back(c);
    CHECK(colors[0] != colors[1]);
    CHECK(colors[0] != colors[2]);
    CHECK(colors[1] != colors[2]);
}

/// The segment categories of the ray `flags` through `scene`, by name.
std::vector<std::string> categories(const Sandbox& box, const std::string& scene,
                                    const std::string& flags) {
    box.write("c.scene", scene);
    Result r = box.run(strahl("ray c.scene --json " + flags));
    INFO(r.err);
    REQUIRE(r.code == 0);
    std::vector<std::string> names;
    auto doc = nlohmann::json::parse(r.out);
    for (const auto& s : doc["segments"])
        names.push_back((s["letter"].is_null() ? "" : s["letter"].get<std::string>() + ") ") +
                        s["category"].get<std::string>());
    return names;
}

}  // namespace

TEST_CASE("ray: the cylinder example enters at t = 0.5 and leaves at t = 0.75", "[ray]") {
    Sandbox box;
    Result r = box.run(strahl("ray " + exercise16() + " --from 61 -6 1 --dir -92 28 12"));
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("t = 0.5            enter     (15, 8, 7)"));
    CHECK_THAT(r.out, Catch::Contains("t = 0.75           exit      (-8, 15, 10)"));
    CHECK_THAT(r.out, Catch::Contains("'cylinder'"));
    CHECK_THAT(r.out, Catch::Contains("d) last exit to infinity"));
    // The Probe: x² + y² − r² at I1 and I2, in the cylinder's frame (the world's here).
    CHECK_THAT(r.out, Catch::Contains("probe     F = x^2 + y^2 - r^2 with r = 17"));
    CHECK_THAT(r.out, Catch::Contains("F(15, 8, 7) = 0, about 0 from the surface"));
    CHECK_THAT(r.out, Catch::Contains("F(-8, 15, 10) = 0, about 0 from the surface"));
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
        if (c["object"] == "'cylinder'") {
            ts.push_back(c["t"].get<double>());
            // F is r² = 289 in size where the point is wrong by a unit.
            CHECK(std::abs(c["probe"]["value"].get<double>()) <= 1e-9);
            CHECK(c["probe"]["equation"] == "x^2 + y^2 - r^2");
        }
    REQUIRE(ts.size() == 2);
    CHECK(ts[0] == Approx(0.5).epsilon(1e-12));
    CHECK(ts[1] == Approx(0.75).epsilon(1e-12));
    auto p = doc["crossings"][1]["point"];
    CHECK(p[0].get<double>() == Approx(15.0).epsilon(1e-12));
    CHECK(p[1].get<double>() == Approx(8.0).epsilon(1e-12));
    CHECK(p[2].get<double>() == Approx(7.0).epsilon(1e-12));
    auto local = doc["crossings"][1]["probe"]["local_point"];
    CHECK(local[0].get<double>() == Approx(15.0).epsilon(1e-12));
    CHECK(local[2].get<double>() == Approx(7.0).epsilon(1e-12));
    REQUIRE(doc["shading"]["hit"].get<bool>());
    CHECK(doc["shading"]["t"].get<double>() == Approx(0.5).epsilon(1e-12));
    CHECK(doc["shading"]["secondary"].size() == 2);
    REQUIRE(doc["shading"]["shadow_rays"].size() == 2);
    CHECK(doc["shading"]["shadow_rays"][0]["light_name"] == "");
    CHECK(doc["shading"]["shadow_rays"][1]["light_name"] == "fill");
}

TEST_CASE("ray: the Probe gives F = 0 at the crossings of every quadric and the torus", "[ray]") {
    // One line through a sphere, a cone, a torus (through both sides of its tube) and an open
    // cylinder, off every axis: F / |grad F| is 0 to rounding at each crossing. (F at points
    // off the surface is tested in the core tests.)
    Sandbox box;
    box.write("q.scene",
              "sphere { center 0 0 0 radius 2 }\n"
              "cone { base 5 -1 0 base_radius 1 top 5 1 0 top_radius 0.5 }\n"
              "torus { center 10 0 0 axis 0 1 0 major 1 minor 0.25 }\n"
              "cylinder { base 15 -1 0 top 15 1 0 radius 0.5 open }\n");
    Result r = box.run(strahl("ray q.scene --from -5 0.1 0.05 --dir 1 0 0 --json"));
    REQUIRE(r.code == 0);
    auto doc = nlohmann::json::parse(r.out);
    REQUIRE(doc["crossings"].size() == 10);
    std::map<std::string, int> seen;
    for (const auto& c : doc["crossings"]) {
        std::string eq = c["probe"]["equation"];
        ++seen[eq];
        INFO(eq);
        CHECK(std::abs(c["probe"]["distance_estimate"].get<double>()) <= 1e-12);
        CHECK(c["probe"]["gradient_length"].get<double>() > 0.0);
    }
    CHECK(seen["x^2 + y^2 + z^2 - r^2"] == 2);
    CHECK(seen["x^2 + y^2 - (r0 + s z)^2"] == 2);
    CHECK(seen["(x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2)"] == 4);
    CHECK(seen["x^2 + y^2 - r^2"] == 2);
}

TEST_CASE("ray: --pixel is the ray of the object AOV, perspective and orthographic", "[ray]") {
    SECTION("perspective") {
        check_against_object_aov(kPerspective);
    }
    SECTION("orthographic") {
        check_against_object_aov(kOrthographic);
    }
}

TEST_CASE("ray: --pixel gives the very float a PFM render stores", "[ray]") {
    Sandbox box;
    box.write("s.scene", objects_scene(kPerspective));
    REQUIRE(box.run(strahl("render s.scene -o linear.pfm --quiet")).code == 0);
    Pfm linear = read_pfm(box.read("linear.pfm"));
    REQUIRE(linear.width == 40);
    REQUIRE(linear.height == 30);
    int lit = 0;
    for (auto [x, y] : {std::pair{20, 15}, {9, 14}, {31, 20}, {0, 0}, {39, 29}, {3, 27}}) {
        INFO("pixel " << x << " " << y);
        Result r = box.run(
            strahl("ray s.scene --json --pixel " + std::to_string(x) + " " + std::to_string(y)));
        REQUIRE(r.code == 0);
        auto color = nlohmann::json::parse(r.out)["pixel"]["color"];
        const std::array<float, 3> stored = linear.at(x, y);
        for (size_t c = 0; c < 3; ++c) {
            CHECK(color[c].get<double>() == static_cast<double>(stored[c]));
            lit += stored[c] > 0.0f;
        }
    }
    CHECK(lit > 3);  // not a black image, where any row order would agree
}

TEST_CASE("ray: --pixel traces the render's samples and gives the colour it writes", "[ray]") {
    Sandbox box;
    box.write("s.scene", objects_scene(kPerspective));
    REQUIRE(box.run(strahl("render s.scene -o shaded.ppm --quiet")).code == 0);
    Ppm shaded = read_ppm(box.read("shaded.ppm"));
    for (auto [x, y] : {std::pair{20, 15}, {9, 14}, {31, 20}}) {
        INFO("pixel " << x << " " << y);
        Result r = box.run(
            strahl("ray s.scene --json --pixel " + std::to_string(x) + " " + std::to_string(y)));
        REQUIRE(r.code == 0);
        auto pixel = nlohmann::json::parse(r.out)["pixel"];
        Rgb written{pixel["srgb8"][0], pixel["srgb8"][1], pixel["srgb8"][2]};
        CHECK(written == shaded.at(x, y));
        // Its colour is what the image stores: the mean of the traced samples, as a float
        // (through a volatile, as g++ 12 drops a paired double -> float -> double rounding).
        for (int c = 0; c < 3; ++c) {
            double sum = 0.0;
            for (const auto& sample : pixel["traced"]) sum += sample["color"][c].get<double>();
            volatile float stored = static_cast<float>(sum * (1.0 / 4.0));
            CHECK(pixel["color"][c].get<double>() == static_cast<double>(stored));
        }
        // The 2x2 grid of the render, each sample's ray explained by --sample K.
        REQUIRE(pixel["traced"].size() == 4);
        const double grid[4][2] = {{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
        for (int k = 0; k < 4; ++k) {
            CHECK(pixel["traced"][k]["position"][0].get<double>() == x + grid[k][0]);
            CHECK(pixel["traced"][k]["position"][1].get<double>() == y + grid[k][1]);
            Result one = box.run(strahl("ray s.scene --json --pixel " + std::to_string(x) + " " +
                                        std::to_string(y) + " --sample " + std::to_string(k)));
            REQUIRE(one.code == 0);
            auto doc = nlohmann::json::parse(one.out);
            CHECK(doc["pixel"]["position"] == pixel["traced"][k]["position"]);
            CHECK(doc["shading"]["color"] == pixel["traced"][k]["color"]);
        }
    }
    Result text = box.run(strahl("ray s.scene --pixel 20 15 --sample 3"));
    REQUIRE(text.code == 0);
    CHECK_THAT(text.out, Catch::StartsWith("strahl ray: s.scene --pixel 20 15 --sample 3\n"
                                           "  pixel         (20, 15) of 40x30 through the "
                                           "perspective camera: sample 3 of 4 (counted from 0), "
                                           "at (20.75, 15.75)\n"));
    CHECK_THAT(text.out, Catch::Contains("pixel (20, 15) as rendered: the mean of its 4 samples\n"
                                         "  sample 0 at (20.25, 15.25): hits "));
    CHECK_THAT(text.out, Catch::Contains("  = ("));
}

TEST_CASE("ray: --pixel and --sample are checked against the scene's image", "[ray]") {
    Sandbox box;
    box.write("s.scene", objects_scene(kPerspective));
    for (const char* bad :
         {"--pixel 40 0", "--pixel 0 30", "--pixel -1 0", "--pixel 0 0 --sample 4",
          "--pixel 0 0 --sample -1", "--from 0 0 -5 --dir 0 0 1 --sample 0",
          "--pixel 1 1 --from 0 0 -5", "--pixel 1 1 --dir 0 0 1", "--pixel 1", ""}) {
        INFO(bad);
        Result r = box.run(strahl(std::string("ray s.scene ") + bad));
        CHECK(r.code == 2);
        CHECK(r.out.empty());
    }
    CHECK_THAT(box.run(strahl("ray s.scene --pixel 40 0")).err,
               Catch::Contains("x must be 0 to 39 and y 0 to 29"));
    CHECK_THAT(box.run(strahl("ray s.scene --pixel 0 0 --sample 4")).err,
               Catch::Contains("the pixel has 4 samples (counted from 0), so the sample must be "
                               "0 to 3"));
    // A scene for volume mode may have no camera, but a pixel needs one.
    box.write("nocam.scene", "sphere { center 0 0 0 radius 1 }\n");
    Result r = box.run(strahl("ray nocam.scene --pixel 0 0"));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("scene has no camera"));
}

TEST_CASE("ray: the pieces' categories, with the sheet's letters", "[ray]") {
    Sandbox box;
    const std::string two = "sphere { center 0 0 0 radius 1 }\nsphere { center 4 0 0 radius 1 }\n";
    using V = std::vector<std::string>;
    CHECK(categories(box, two, "--from -5 0 0 --dir 1 0 0") ==
          V{"a) camera to first entry", "b) entry to exit", "g) exit to next entry",
            "b) entry to exit", "d) last exit to infinity"});
    // Starting inside: no entry, the first piece runs from the start to the first exit.
    CHECK(categories(box, two, "--from 0 0 0 --dir 1 0 0") ==
          V{"inside from the start to the first exit", "g) exit to next entry", "b) entry to exit",
            "d) last exit to infinity"});
    CHECK(categories(box, two, "--from -5 0 0 --dir -1 0 0") == V{"f) miss"});
    CHECK(categories(box, two, "--from -5 1 0 --dir 1 0 0") == V{"e) touches only"});
    CHECK(categories(box, "box { min -1 -1 -1 max 1 1 1 }\nsphere { center 0 0 0 radius 1 }\n",
                     "--from -5 1 0 --dir 1 0 0") == V{"a) camera to first entry",
                                                       "c) entry to exit with touches between",
                                                       "d) last exit to infinity"});
    // A half-space is left only at infinity: no piece after it.
    CHECK(categories(box, "plane { point 0 0 0 normal 0 1 0 }\n", "--from 0 1 0 --dir 1 -1 0") ==
          V{"a) camera to first entry", "inside to infinity, never leaving"});
    // An open surface crossed is crossed, not touched: along its normal it is never inside,
    // against it the winding count stays up.
    const std::string sheet = "triangle { a -1 -1 0  b 1 -1 0  c 0 1 0 }\n";  // normal +z
    CHECK(categories(box, sheet, "--from 0 0 -5 --dir 0 0 1") ==
          V{"through surfaces only, never inside"});
    CHECK(categories(box, sheet, "--from 0 0 5 --dir 0 0 -1") ==
          V{"a) camera to first entry", "inside to infinity, never leaving"});
    // In through the open top of a pipe, out through its wall: one exit, no entry.
    CHECK(categories(box, "cylinder { base 0 0 0 top 0 0 4 radius 1 open }\n",
                     "--from 0 0 5 --dir 1 0 -1.5") == V{"through surfaces only, never inside"});
}

TEST_CASE("ray: --svg draws the ray as a well-formed SVG figure", "[ray]") {
    Sandbox box;
    {
        Result which = box.run("command -v xmllint");
        INFO("xmllint is missing: install libxml2-utils (tools/install-deps.sh)");
        REQUIRE(which.code == 0);
    }
    Result r =
        box.run(strahl("ray " + exercise16() + " --from 61 -6 1 --dir -92 28 12 --svg fig.svg"));
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::EndsWith("wrote fig.svg\n"));
    Result lint = box.run("xmllint --noout fig.svg");
    INFO(lint.err);
    CHECK(lint.code == 0);
    std::string svg = box.read("fig.svg");
    CHECK_THAT(svg, Catch::StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "));
    for (const char* label :
         {"enter t = 0.5", "exit t = 0.75", "(15, 8, 7)", "(-8, 15, 10)", "&apos;cylinder&apos;",
          "F = 0", "b) 96.9123", "d) to infinity", "a) camera to first entry",
          "g) exit to next entry", "h) a touch point", "Seen along the z axis"})
        CHECK_THAT(svg, Catch::Contains(label));
    // JSON stays one document on stdout.
    Result j = box.run(
        strahl("ray " + exercise16() + " --from 61 -6 1 --dir -92 28 12 --svg fig2.svg --json"));
    REQUIRE(j.code == 0);
    CHECK_NOTHROW(nlohmann::json::parse(j.out));
    CHECK(box.exists("fig2.svg"));

    // Labels with XML's special characters and bytes that are not UTF-8 stay well-formed.
    box.write("odd.scene",
              "perspective { eye 0 0 -5 look_at 0 0 0 }\n"
              "sphere \"<a & b>\xff\" { center 0 0 0 radius 1 }\n");
    REQUIRE(box.run(strahl("ray odd.scene --pixel 320 240 --svg odd.svg")).code == 0);
    CHECK(box.run("xmllint --noout odd.svg").code == 0);
    CHECK_THAT(box.read("odd.svg"), Catch::Contains("&lt;a &amp; b&gt;?"));

    // Written whole or not at all: cut short by a file-size limit, the old figure stays.
    box.write("old.svg", "old");
    size_t before = box.file_count();
    Result cut = box.run(
        "(ulimit -f 1 && " +
        strahl("ray " + exercise16() + " --from 61 -6 1 --dir -92 28 12 --svg old.svg") + ")");
    CHECK(cut.code == 1);
    CHECK_THAT(cut.err, Catch::StartsWith("strahl: error: cannot write 'old.svg'"));
    CHECK(box.read("old.svg") == "old");
    CHECK(box.file_count() == before);  // no temporary file left

    // Checked before any work: the extension, the folder; nothing is left behind.
    size_t files = box.file_count();
    Result ext = box.run(strahl("ray " + exercise16() + " --from 0 0 0 --dir 1 0 0 --svg f.png"));
    CHECK(ext.code == 2);
    CHECK_THAT(ext.err, Catch::Contains("extension .svg"));
    Result dir =
        box.run(strahl("ray " + exercise16() + " --from 0 0 0 --dir 1 0 0 --svg missing/f.svg"));
    CHECK(dir.code == 2);
    CHECK_THAT(dir.err, Catch::Contains("there is no folder 'missing'"));
    CHECK(box.file_count() == files);
}

TEST_CASE("ray: --help shows every flag", "[ray]") {
    Sandbox box;
    Result h = box.run(strahl("ray --help"));
    REQUIRE(h.code == 0);
    for (const char* flag :
         {"--from", "--dir", "--to", "--pixel", "--sample", "--count", "--svg", "--json"})
        CHECK_THAT(h.out, Catch::Contains(flag));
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
