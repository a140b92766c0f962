// The containers of the set-up's large data: BigArray (huge pages, elements constructed as
// usual) and FileName (each name stored once).
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "core/bounds.h"
#include "core/diag.h"
#include "core/zeroed_pages.h"

using namespace strahl;

TEST_CASE("BigArray: elements get their default values, small and large", "[memory]") {
    // Bounds' default is the empty box (lo = +inf): zero bits would be a box around the origin.
    for (std::size_t n : {std::size_t{3}, std::size_t{200000}}) {
        CAPTURE(n);
        BigArray<Bounds> boxes(n);
        int wrong = 0;
        for (const Bounds& b : boxes) wrong += b.empty() && b.lo.x == kInfinity ? 0 : 1;
        CHECK(wrong == 0);
        boxes.resize(2 * n);
        wrong = 0;
        for (const Bounds& b : boxes) wrong += b.empty() ? 0 : 1;
        CHECK(wrong == 0);
    }
    SECTION("strings, which zero bits do not make") {
        BigArray<std::string> names(100000, "a name longer than fifteen bytes");
        names.emplace_back();
        CHECK(names.front() == "a name longer than fifteen bytes");
        CHECK(names.back().empty());
        BigArray<std::string> copy = names;
        CHECK(copy == names);
    }
}

TEST_CASE("FileName: one name is one string, on any thread", "[memory]") {
    const FileName a = std::string("some/dir/scene-with-a-long-name.scene");
    const FileName b = "some/dir/scene-with-a-long-name.scene";
    CHECK(a == b);
    CHECK(&a.str() == &b.str());
    CHECK(a.str() == "some/dir/scene-with-a-long-name.scene");
    CHECK_FALSE(a == FileName("some/dir/other.scene"));
    CHECK(FileName() == FileName(""));
    CHECK(FileName().empty());
    CHECK(to_string(SourceLoc{a, 3, 7}) == "some/dir/scene-with-a-long-name.scene:3:7");
    CHECK(to_string(SourceLoc{a, 0, 0}) == "some/dir/scene-with-a-long-name.scene");

    std::vector<const std::string*> seen(8);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < seen.size(); ++t)
        threads.emplace_back([&seen, t] {
            for (int k = 0; k < 1000; ++k)
                seen[t] = &FileName("threaded/" + std::to_string(k % 10)).str();
        });
    for (std::thread& t : threads) t.join();
    for (const std::string* s : seen) CHECK(s == &FileName("threaded/9").str());
}
