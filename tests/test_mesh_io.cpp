// Mesh files: round trips through every writer, each reader on small hand-written files, and
// the diagnostics for malformed ones: golden messages for the text files in
// tests/data/bad-mesh/ (NAME.EXT with NAME.expected), exact messages for binary files built
// here, and damaged files that must fail with an InputError and nothing else.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/diag.h"
#include "encode_mesh.h"
#include "generate_mesh.h"
#include "golden_diagnostics.h"
#include "mesh/mesh_analysis.h"
#include "mesh/read_mesh.h"
#include "mesh/stl_reader.h"

using namespace strahl;
namespace fs = std::filesystem;

namespace {

/// A scratch folder for the files of one test case (each test case is its own process).
struct TempDir {
    fs::path dir;
    TempDir() {
        dir = fs::temp_directory_path() / ("strahl-mesh-test-" + std::to_string(::getpid()));
        fs::create_directories(dir);
    }
    ~TempDir() { fs::remove_all(dir); }

    std::string write(const std::string& name, std::string_view bytes) const {
        fs::path p = dir / name;
        std::ofstream(p, std::ios::binary)
            .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return p.string();
    }
};

/// The diagnostic for reading `bytes` as `name`, or "(no error)".
std::string error_for(std::string_view bytes, const std::string& name) {
    try {
        read_mesh_from_bytes(bytes, name);
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    return "(no error)";
}

/// The icosphere with positions rounded to float, so binary STL holds them exactly. (Rounded
/// by a trip through binary STL: GCC 12.2 at -O2 and -O3 drops the conversions in a loop
/// like `for (Vec3& p : ps) p = Vec3(glm::vec3(p));` for all but one component.)
Mesh float_exact_sphere() {
    Mesh m = read_mesh_from_bytes(encode_stl_binary(make_icosphere(2, 1.5)), "rounded.stl");
    for (const Vec3& p : m.positions) {
        volatile float x = static_cast<float>(p.x), y = static_cast<float>(p.y);
        REQUIRE(p.x == static_cast<double>(x));
        REQUIRE(p.y == static_cast<double>(y));
    }
    return m;
}

/// Every triangle of `read` has the very corners of the same triangle of `original` (STL
/// gives every triangle its own three vertices, so indices differ).
void check_same_triangles(const Mesh& original, const Mesh& read) {
    REQUIRE(read.triangles.size() == original.triangles.size());
    for (std::size_t t = 0; t < original.triangles.size(); ++t)
        for (std::size_t k = 0; k < 3; ++k) {
            const Vec3& a = original.positions[static_cast<std::size_t>(original.triangles[t][k])];
            const Vec3& b = read.positions[static_cast<std::size_t>(read.triangles[t][k])];
            INFO("triangle " << t << " corner " << k);
            REQUIRE(a == b);
        }
}

/// A binary STL of `count` triangles in the header, with `triangles` triangles' worth of data.
std::string binary_stl(std::uint32_t count, std::size_t triangles, std::string_view header = "") {
    std::string out(header);
    out.resize(80, ' ');
    char raw[4];
    std::memcpy(raw, &count, 4);
    out.append(raw, 4);
    for (std::size_t i = 0; i < triangles; ++i) {
        float values[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
        out.append(reinterpret_cast<const char*>(values), sizeof values);
        out.append(2, '\0');
    }
    return out;
}

/// The arguments printed one after the other (fmt is not a dependency of the tests).
template <class... Args>
std::string cat(const Args&... args) {
    std::ostringstream out;
    (out << ... << args);
    return out.str();
}

/// Bytes of a float or int in big-endian order.
template <class T>
std::string big_endian(T v) {
    std::string s(sizeof(T), '\0');
    std::memcpy(s.data(), &v, sizeof(T));
    std::reverse(s.begin(), s.end());
    return s;
}

}  // namespace

// ---- Round trips.

TEST_CASE("mesh io: binary STL round trip keeps float32 positions exactly", "[mesh]") {
    Mesh m = float_exact_sphere();
    TempDir tmp;
    std::string path = (tmp.dir / "sphere.stl").string();
    write_stl_binary(m, path);
    CHECK(fs::file_size(path) == 84 + 50 * m.triangles.size());
    Mesh read = read_mesh(path);
    CHECK(read.source == path);
    CHECK(read.positions.size() == 3 * m.triangles.size());
    CHECK(read.normals.empty());
    check_same_triangles(m, read);
}

TEST_CASE("mesh io: a write that breaks off keeps the old file and leaves no temporary file",
          "[mesh]") {
    TempDir tmp;
    const fs::path path = tmp.dir / "ball.stl";
    const Mesh small = make_icosphere(1, 1.0);
    write_stl_binary(small, path.string());
    const std::string old_bytes = encode_stl_binary(small);
    {
        // A file-size limit below the bigger mesh's size makes its write fail part of the way
        // through (SIGXFSZ ignored, so the write reports it rather than killing the process).
        struct rlimit before {};
        REQUIRE(::getrlimit(RLIMIT_FSIZE, &before) == 0);
        struct rlimit limited = before;
        limited.rlim_cur = 4096;
        auto previous = std::signal(SIGXFSZ, SIG_IGN);
        REQUIRE(::setrlimit(RLIMIT_FSIZE, &limited) == 0);
        std::string error;
        try {
            write_stl_binary(make_icosphere(4, 1.0), path.string());
        } catch (const RuntimeFailure& e) {
            error = e.what();
        }
        ::setrlimit(RLIMIT_FSIZE, &before);
        std::signal(SIGXFSZ, previous);
        CHECK_THAT(error, Catch::Matchers::StartsWith("cannot write '" + path.string() + "': "));
    }
    CHECK(testing::read_text(path) == old_bytes);
    int files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(tmp.dir)) ++files;
    CHECK(files == 1);
}

TEST_CASE("mesh io: ASCII STL round trip keeps doubles exactly", "[mesh]") {
    Mesh m = make_icosphere(2, 1.0 / 3.0);
    std::string text = encode_stl_ascii(m);
    CHECK(!is_binary_stl(text));
    check_same_triangles(m, read_mesh_from_bytes(text, "sphere.stl"));
}

TEST_CASE("mesh io: PLY round trips in all three encodings, with normals", "[mesh]") {
    Mesh m = make_torus_mesh(2.0, 0.7, 12, 8);
    for (const Vec3& p : m.positions) m.normals.push_back(glm::normalize(p));
    for (PlyEncoding e :
         {PlyEncoding::ascii, PlyEncoding::binary_little_endian, PlyEncoding::binary_big_endian}) {
        INFO("encoding " << static_cast<int>(e));
        Mesh read = read_mesh_from_bytes(encode_ply(m, e), "torus.ply");
        CHECK(read.positions == m.positions);
        CHECK(read.normals == m.normals);
        CHECK(read.triangles == m.triangles);
    }
}

TEST_CASE("mesh io: OFF round trip, with and without normals", "[mesh]") {
    Mesh m = make_twisted_solid(5, 2.0, 0.8, 3.0, 0.3, 4);
    Mesh read = read_mesh_from_bytes(encode_off(m), "star.off");
    CHECK(read.positions == m.positions);
    CHECK(read.normals.empty());
    CHECK(read.triangles == m.triangles);
    for (const Vec3& p : m.positions) m.normals.push_back(p * 0.5);
    read = read_mesh_from_bytes(encode_off(m), "star.off");
    CHECK(read.normals == m.normals);
}

TEST_CASE("mesh io: OBJ round trip through tinyobjloader", "[mesh]") {
    Mesh m = make_icosphere(1, 2.0);
    for (const Vec3& p : m.positions) m.normals.push_back(p / 2.0);
    Mesh read = read_mesh_from_bytes(encode_obj(m), "sphere.obj");
    CHECK(read.triangles == m.triangles);
    REQUIRE(read.positions.size() == m.positions.size());
    REQUIRE(read.normals.size() == m.normals.size());
    // tinyobjloader's number parser is not correctly rounded: allow a few ulps.
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        CHECK(glm::length(read.positions[i] - m.positions[i]) < 1e-14);
        CHECK(glm::length(read.normals[i] - m.normals[i]) < 1e-14);
    }
}

TEST_CASE("mesh io: the extension chooses the reader, in any case", "[mesh]") {
    Mesh cube = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
    TempDir tmp;
    for (const auto& [name, bytes] :
         {std::pair<std::string, std::string>{"A.STL", encode_stl_binary(cube)},
          {"b.Ply", encode_ply(cube, PlyEncoding::ascii)},
          {"c.OFF", encode_off(cube)},
          {"d.oBj", encode_obj(cube)}}) {
        INFO(name);
        CHECK(read_mesh(tmp.write(name, bytes)).triangles.size() == 12);
    }
}

// ---- Each reader on small hand-written files.

TEST_CASE("mesh io: ASCII STL with capitals, odd spacing and two solids", "[mesh]") {
    std::string text =
        "SOLID first part\n"
        "FACET NORMAL 0 0 -1\n OUTER LOOP\n"
        "\tVERTEX 0 0 0\n  vertex 0 1 0\nvertex 1 0 0\r\n"
        " ENDLOOP\nENDFACET\n"
        "endsolid first part\n"
        "solid second\n"
        "facet normal nan nan nan\n"  // some exporters write this for degenerate facets
        "outer loop vertex 0 0 1 vertex 1 0 1 vertex 0 1 1 endloop endfacet\n"
        "endsolid\n";
    Mesh m = read_mesh_from_bytes(text, "two.stl");
    REQUIRE(m.triangles.size() == 2);
    CHECK(m.positions[1] == Vec3{0.0, 1.0, 0.0});
    CHECK(m.positions[5] == Vec3{0.0, 1.0, 1.0});
    CHECK(m.triangles[1] == std::array<std::int32_t, 3>{3, 4, 5});
}

TEST_CASE("mesh io: binary STL whose header starts with 'solid'", "[mesh]") {
    // The size says binary: 84 + 50·n bytes exactly.
    std::string bytes = binary_stl(2, 2, "solid but really binary");
    CHECK(is_binary_stl(bytes));
    Mesh m = read_mesh_from_bytes(bytes, "tricky.stl");
    REQUIRE(m.triangles.size() == 2);
    CHECK(m.positions[1] == Vec3{1.0, 0.0, 0.0});
}

TEST_CASE("mesh io: OFF with comments, polygons, colours and the counts on the OFF line",
          "[mesh]") {
    std::string text =
        "# a unit square pyramid\n"
        "OFF 5 5 8   # counts on the keyword's line\n"
        "\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
        "0.5 0.5 1  # apex\n"
        "4 0 3 2 1  0.5 0.5 0.5\n"  // the base as a quad with an RGB colour
        "3 0 1 4\n3 1 2 4 1\n3 2 3 4\n3 3 0 4\n";
    Mesh m = read_mesh_from_bytes(text, "pyramid.off");
    REQUIRE(m.positions.size() == 5);
    REQUIRE(m.triangles.size() == 6);
    CHECK(m.triangles[0] == std::array<std::int32_t, 3>{0, 3, 2});
    CHECK(m.triangles[1] == std::array<std::int32_t, 3>{0, 2, 1});

    // No keyword at all, a pentagon, and the COFF colours on vertices.
    Mesh pentagon = read_mesh_from_bytes(
        "5 1 0\n0 0 0\n1 0 0\n1 1 0\n0.5 2 0\n0 1 0\n"
        "5 0 1 2 3 4\n",
        "p.off");
    CHECK(pentagon.triangles.size() == 3);
    Mesh coloured = read_mesh_from_bytes(
        "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n", "c.off");
    CHECK(coloured.positions[2] == Vec3{0.0, 1.0, 0.0});
}

TEST_CASE("mesh io: ASCII PLY with extra properties, elements and count types", "[mesh]") {
    std::string text =
        "ply\r\n"
        "format ascii 1.0\n"
        "comment made by hand\n"
        "obj_info nothing\n"
        "element vertex 4\n"
        "property double x\nproperty double y\nproperty double z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face 2\n"
        "property uchar flags\n"
        "property list ushort uint vertex_index\n"
        "property list uchar float texcoord\n"
        "element edge 1\n"
        "property int vertex1\nproperty int vertex2\n"
        "end_header\n"
        "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 9 9 9\n"
        "7 3 0 1 2 6 0 0 1 0 1 1\n"
        "7 3 0 2 3 0\n"
        "0 1\n";
    Mesh m = read_mesh_from_bytes(text, "square.ply");
    REQUIRE(m.positions.size() == 4);
    CHECK(m.normals.empty());
    REQUIRE(m.triangles.size() == 2);
    CHECK(m.triangles[1] == std::array<std::int32_t, 3>{0, 2, 3});
    CHECK(m.positions[2] == Vec3{1.0, 1.0, 0.0});
}

TEST_CASE("mesh io: binary big-endian PLY with float coordinates and a quad", "[mesh]") {
    std::string bytes =
        "ply\nformat binary_big_endian 1.0\n"
        "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property short id\n"
        "element face 1\nproperty list int short vertex_indices\nend_header\n";
    const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.25f}, {0, 1, 0}};
    for (const auto& c : corners) {
        for (float f : c) bytes += big_endian(f);
        bytes += big_endian(std::int16_t{-1});
    }
    bytes += big_endian(std::int32_t{4});
    for (int i = 0; i < 4; ++i) bytes += big_endian(static_cast<std::int16_t>(i));
    Mesh m = read_mesh_from_bytes(bytes, "quad.ply");
    REQUIRE(m.triangles.size() == 2);
    CHECK(m.positions[2] == Vec3{1.0, 1.0, 0.25});
    CHECK(m.triangles[1] == std::array<std::int32_t, 3>{0, 2, 3});
}

TEST_CASE("mesh io: OBJ with quads, negative indices, normals, texture coordinates, groups",
          "[mesh]") {
    std::string text =
        "# two squares\n"
        "mtllib nowhere.mtl\n"
        "o squares\n"
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\n"
        "vn 0 0 1\n"
        "g first\nusemtl red\ns off\n"
        "f 1/1/1 2/2/1 3/3/1 4//1\n"
        "v 2 0 0\nv 3 0 0\nv 3 1 0\n"
        "g second\n"
        "f -3/1 -2/2 -1/3\n"
        "l 1 2\n";
    Mesh m = read_mesh_from_bytes(text, "squares.obj");
    REQUIRE(m.positions.size() == 7);
    REQUIRE(m.triangles.size() == 3);
    CHECK(m.triangles[0] == std::array<std::int32_t, 3>{0, 1, 2});
    CHECK(m.triangles[1] == std::array<std::int32_t, 3>{0, 2, 3});
    CHECK(m.triangles[2] == std::array<std::int32_t, 3>{4, 5, 6});
    // The second face names no normals, so normals cannot be per vertex.
    CHECK(m.normals.empty());

    // A byte order mark from a Windows editor is not a statement.
    CHECK(read_mesh_from_bytes("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "bom.obj")
              .triangles.size() == 1);

    Mesh with_normals = read_mesh_from_bytes(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 -1\nf 1//2 2//2 3//2\n", "n.obj");
    REQUIRE(with_normals.normals.size() == 3);
    CHECK(with_normals.normals[1] == Vec3{0.0, 0.0, -1.0});
}

// ---- Diagnostics.

TEST_CASE("mesh io: every bad mesh file gives its expected message", "[mesh][diagnostics]") {
    fs::path dir = fs::path(STRAHL_TEST_DATA_DIR) / "bad-mesh";
    std::vector<fs::path> expected_files;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".expected") expected_files.push_back(entry.path());
    std::sort(expected_files.begin(), expected_files.end());
    for (const fs::path& expected_file : expected_files) {
        // The mesh is the one other file with the same stem.
        fs::path file;
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.path().stem() == expected_file.stem() && entry.path() != expected_file)
                file = entry.path();
        INFO("file: " << expected_file.stem().string());
        REQUIRE(!file.empty());
        std::string message;
        try {
            read_mesh(file.string());
            message = "(loaded without error)";
        } catch (const InputError& e) {
            message = e.diagnostic();
        }
        std::string prefix = dir.string() + "/";
        for (std::size_t at = message.find(prefix); at != std::string::npos;
             at = message.find(prefix))
            message.erase(at, prefix.size());
        CHECK(message == testing::without_trailing_newlines(testing::read_text(expected_file)));
    }
    CHECK(expected_files.size() >= 40);
}

TEST_CASE("mesh io: missing, unreadable and misnamed files", "[mesh][diagnostics]") {
    TempDir tmp;
    std::string missing = (tmp.dir / "missing.stl").string();
    try {
        read_mesh(missing);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.diagnostic() ==
              missing + ": error: cannot read mesh file: No such file or directory");
    }
    fs::create_directories(tmp.dir / "folder.obj");
    std::string folder = (tmp.dir / "folder.obj").string();
    try {
        read_mesh(folder);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.diagnostic() == folder + ": error: cannot read mesh file: Is a directory");
    }
    CHECK(error_for("v 0 0 0", "mesh") ==
          "mesh: error: mesh file has no extension (supported: .obj, .stl, .ply, .off)");
    // Unreadable by permissions (meaningless when the tests run as root).
    std::string locked = tmp.write("locked.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    fs::permissions(locked, fs::perms::none);
    if (!std::ifstream(locked)) {
        try {
            read_mesh(locked);
            FAIL("no error");
        } catch (const InputError& e) {
            CHECK(e.diagnostic() == locked + ": error: cannot read mesh file: Permission denied");
        }
    }
}

TEST_CASE("mesh io: binary STL diagnostics name the byte", "[mesh][diagnostics]") {
    // 40 triangles announced, the file cut 6 bytes into the 25th.
    std::string cut = binary_stl(40, 40).substr(0, 84 + 24 * 50 + 6);
    CHECK(error_for(cut, "cut.stl") ==
          "cut.stl: error: byte 1284: truncated triangle 25 of 40 (the file ends at byte 1290)");
    // A count of four billion is refused before anything is allocated.
    CHECK(error_for(binary_stl(4000000000u, 1), "huge.stl") ==
          "huge.stl: error: byte 80: triangle count 4000000000 is above the limit of 50000000");
    // Below the limit but far more than the file holds.
    CHECK(error_for(binary_stl(40000000u, 3), "big.stl") ==
          "big.stl: error: byte 234: truncated triangle 4 of 40000000 (the file ends at byte "
          "234)");
    CHECK(error_for(binary_stl(2, 2) + "xyz", "long.stl") ==
          "long.stl: error: byte 184: 3 bytes after the last of 2 triangles (binary STL is 84 "
          "bytes plus 50 per triangle)");
    CHECK(error_for(binary_stl(0, 0), "none.stl") ==
          "none.stl: error: byte 80: the triangle count is 0: the mesh is empty");
    CHECK(error_for("garbage", "short.stl") ==
          "short.stl: error: byte 7: file too short for a binary STL (84 bytes of header and "
          "count) and not ASCII STL (which starts with 'solid')");

    // NaN and infinity, and a number beyond the coordinate limit, in the second triangle.
    std::string bytes = binary_stl(3, 3);
    float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&bytes[84 + 50 + 12 + 4], &nan, 4);
    CHECK(error_for(bytes, "nan.stl") ==
          "nan.stl: error: byte 150: triangle 2 of 3: coordinate nan is not a finite number");
    float inf = -std::numeric_limits<float>::infinity();
    std::memcpy(&bytes[84 + 50 + 12 + 4], &inf, 4);
    CHECK(error_for(bytes, "inf.stl") ==
          "inf.stl: error: byte 150: triangle 2 of 3: coordinate -inf is not a finite number");
    float big = 3e12f;
    std::memcpy(&bytes[84 + 50 + 12 + 4], &big, 4);
    CHECK(error_for(bytes, "big.stl") ==
          "big.stl: error: byte 150: triangle 2 of 3: coordinate 3000000000000 is too large (the "
          "limit is 1e+12)");
}

TEST_CASE("mesh io: binary garbage and NUL bytes", "[mesh][diagnostics]") {
    // Bytes that are no text: each text reader stops at the first control byte.
    std::string garbage;
    for (int i = 0; i < 300; ++i) garbage += static_cast<char>((i * 37 + 11) % 256);
    // The first byte, 0x0b, is a vertical tab: white space.
    CHECK(error_for(garbage, "g.off") ==
          "g.off:1:8: error: unexpected byte 0x0e in a text file (is it binary?)");
    CHECK(error_for("v 0 0 0\nv 1 0\x01 0\n", "g.obj") ==
          "g.obj:2:6: error: unexpected byte 0x01 in a text file (is it binary?)");
    CHECK(error_for(garbage, "g.ply") ==
          "g.ply:1:1: error: not a PLY file: the first line must be 'ply'");
    // 300 bytes that are neither 84 + 50·n long nor begin with "solid".
    CHECK(error_for(garbage, "g.stl").starts_with("g.stl: error: byte 80: triangle count "));

    // A NUL in an ASCII STL after its first 84 bytes (earlier, it would pass for binary).
    std::string text = encode_stl_ascii(make_cube_mesh(Vec3{0.0}, Vec3{1.0}));
    std::size_t at = text.find("vertex", 200);
    text[at + 7] = '\0';
    std::string message = error_for(text, "nul.stl");
    CHECK(message.starts_with("nul.stl:"));
    CHECK(message.ends_with(": error: unexpected byte 0x00 in a text file (is it binary?)"));
    CHECK(error_for(std::string("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1\0 0\n3 0 1 2\n", 35), "n.off") ==
          "n.off:5:4: error: unexpected byte 0x00 in a text file (is it binary?)");
}

TEST_CASE("mesh io: binary PLY diagnostics name the byte", "[mesh][diagnostics]") {
    Mesh cube = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
    for (PlyEncoding e : {PlyEncoding::binary_little_endian, PlyEncoding::binary_big_endian}) {
        std::string ply = encode_ply(cube, e);
        std::endian order =
            e == PlyEncoding::binary_big_endian ? std::endian::big : std::endian::little;
        auto put = [&](std::size_t at, auto value) {
            char raw[sizeof value];
            std::memcpy(raw, &value, sizeof value);
            if (order != std::endian::native) std::reverse(raw, raw + sizeof value);
            std::memcpy(&ply[at], raw, sizeof value);
        };
        std::size_t body = ply.find("end_header\n") + 11;
        std::size_t faces = body + 8 * 24;  // 8 vertices of three doubles
        INFO("body at " << body);

        // Cut inside the sixth face (13 bytes each: a count and three ints).
        std::string cut = ply.substr(0, faces + 5 * 13 + 7);
        CHECK(error_for(cut, "cut.ply") ==
              cat("cut.ply: error: byte ", faces + 5 * 13,
                  ": truncated face 6 of 12 (its list 'vertex_indices' has 3 items)"));
        // Cut inside the vertices: the header's counts already ask for more.
        CHECK(error_for(ply.substr(0, body + 100), "short.ply") ==
              "short.ply:4:16: error: element 'vertex' claims 8 entries, more than the 100 bytes "
              "after the header can hold");
        CHECK(error_for(ply + "\n", "long.ply") ==
              cat("long.ply: error: byte ", ply.size(), ": 1 byte after the last element"));

        std::string bad = ply;
        std::swap(bad, ply);
        put(faces + 13 + 1 + 4, std::int32_t{8});  // the second face's second index
        CHECK(error_for(ply, "index.ply") ==
              cat("index.ply: error: byte ", faces + 13 + 1 + 4,
                  ": face 2 of 12: vertex index 8 is out of range (there are 8 vertices)"));
        ply = bad;
        put(faces + 2 * 13, std::uint8_t{2});  // the third face's count
        CHECK(error_for(ply, "two.ply") ==
              cat("two.ply: error: byte ", faces + 2 * 13,
                  ": face 3 of 12 has 2 vertices (a face needs at least 3)"));
        ply = bad;
        put(body + 2 * 24 + 8, std::numeric_limits<double>::quiet_NaN());  // vertex 3's y
        CHECK(error_for(ply, "nan.ply") == cat("nan.ply: error: byte ", body + 2 * 24 + 8,
                                               ": vertex 3 of 8: y nan is not a finite number"));
        ply = bad;
        put(body + 7 * 24, 1e300);  // vertex 8's x
        CHECK(error_for(ply, "big.ply") ==
              cat("big.ply: error: byte ", body + 7 * 24,
                  ": vertex 8 of 8: x 1e+300 is too large (the limit is 1e+12)"));
    }
}

TEST_CASE("mesh io: damaged files fail with an InputError and nothing else",
          "[mesh][diagnostics]") {
    // Every prefix of a small file in every encoding, and every byte replaced by characters
    // that often break things: each must load or throw InputError, positioned in the file.
    Mesh cube = make_cube_mesh(Vec3{-1.0}, Vec3{1.0});
    const std::pair<std::string, std::string> files[] = {
        {"c.stl", encode_stl_binary(cube)},
        {"c.stl", encode_stl_ascii(cube)},
        {"c.ply", encode_ply(cube, PlyEncoding::ascii)},
        {"c.ply", encode_ply(cube, PlyEncoding::binary_little_endian)},
        {"c.ply", encode_ply(cube, PlyEncoding::binary_big_endian)},
        {"c.off", encode_off(cube)},
        {"c.obj", encode_obj(cube)},
    };
    const std::string replacements[] = {
        "", " ", "\n", "-", "9", "x", "#", "/", std::string(1, '\0'), std::string(1, '\xff')};
    std::size_t failures = 0;
    auto attempt = [&](const std::string& bytes, const std::string& name) {
        try {
            read_mesh_from_bytes(bytes, name);
        } catch (const InputError& e) {
            ++failures;
            // Without a line, a message names the byte, or has nothing to point at.
            std::string m = e.what();
            bool located = e.loc().valid() || m.starts_with("byte ") || m == "mesh file is empty" ||
                           m == "the OBJ file has no faces";
            if (!located) FAIL_CHECK("unlocated: " << e.diagnostic());
        }
    };
    for (const auto& [name, bytes] : files) {
        for (std::size_t n = 0; n < bytes.size(); ++n) attempt(bytes.substr(0, n), name);
        for (std::size_t i = 0; i < bytes.size(); ++i)
            for (const std::string& r : replacements)
                attempt(bytes.substr(0, i) + r + bytes.substr(i + 1), name);
    }
    CHECK(failures > 0);
}

TEST_CASE("mesh io: concave faces are cut along their own diagonals in OBJ, OFF and PLY",
          "[mesh]") {
    // An L-shaped prism of volume 3. Its outline is concave, and from its first corner, at the
    // top of the L's upright, the fan covers the notch (1, 1)-(2, 2) and misses part of the L.
    const double outline[6][2] = {{1, 2}, {0, 2}, {0, 0}, {2, 0}, {2, 1}, {1, 1}};
    std::ostringstream vertices;
    for (double z : {0.0, 1.0})
        for (const auto& p : outline) vertices << p[0] << ' ' << p[1] << ' ' << z << '\n';
    // Corners 0-5 at z = 0, 6-11 at z = 1. The bottom runs clockwise seen from above (facing
    // down), the top counter-clockwise, and each side quad outwards.
    std::vector<std::vector<int>> faces = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
    for (int i = 0; i < 6; ++i) faces.push_back({i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6});
    std::ostringstream obj, off, ply;
    obj << "# L prism\n";
    {
        std::istringstream in(vertices.str());
        std::string line;
        while (std::getline(in, line)) obj << "v " << line << '\n';
    }
    off << "OFF\n12 " << faces.size() << " 0\n" << vertices.str();
    ply << "ply\nformat ascii 1.0\nelement vertex 12\nproperty float x\nproperty float y\n"
           "property float z\nelement face "
        << faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n"
        << vertices.str();
    for (const auto& f : faces) {
        obj << 'f';
        off << f.size();
        ply << f.size();
        for (int v : f) {
            obj << ' ' << v + 1;
            off << ' ' << v;
            ply << ' ' << v;
        }
        obj << '\n';
        off << '\n';
        ply << '\n';
    }
    for (const auto& [name, text] : {std::pair{"l.obj", obj.str()}, std::pair{"l.off", off.str()},
                                     std::pair{"l.ply", ply.str()}}) {
        CAPTURE(name);
        Mesh m = read_mesh_from_bytes(text, name);
        CHECK(m.triangles.size() == 2 * 4 + 6 * 2);
        CHECK(divergence_volume(m) == Approx(3.0).epsilon(1e-12));
        MeshTopology top = analyse_topology(m);
        CHECK(top.watertight());
        // The top face's triangles cover the L exactly once: their areas sum to 3 and none
        // reaches into the notch (centroids inside the L).
        double area = 0.0;
        for (const auto& t : m.triangles) {
            const Vec3& a = m.positions[static_cast<std::size_t>(t[0])];
            const Vec3& b = m.positions[static_cast<std::size_t>(t[1])];
            const Vec3& c = m.positions[static_cast<std::size_t>(t[2])];
            if (a.z != 1.0 || b.z != 1.0 || c.z != 1.0) continue;
            Vec3 n = glm::cross(b - a, c - a);
            CHECK(n.z > 0.0);
            area += 0.5 * n.z;
            Vec3 mid = (a + b + c) / 3.0;
            CHECK_FALSE((mid.x > 1.0 && mid.y > 1.0));
        }
        CHECK(area == Approx(3.0).epsilon(1e-12));
    }
}
