// The scissor rectangles over the unsure tiles: every flagged tile covered, never more
// rectangles than allowed, and no rectangle where no tile is flagged in its rows.
#include <catch2/catch.hpp>

#include "unsure_region.hpp"

#include <random>

using antumbra::hybrid::cover_flagged_tiles;
using antumbra::hybrid::TileRect;

TEST_CASE("flagged tiles are covered by at most max_rects rectangles", "[region]") {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const int tx = 1 + int(rng() % 40), ty = 1 + int(rng() % 30);
        const double density = (rng() % 100) / 400.0;
        std::vector<uint32_t> flags(size_t(tx) * size_t(ty));
        for (auto& f : flags) f = (rng() % 1000) < density * 1000 ? 1u : 0u;
        const size_t max_rects = 1 + rng() % 12;
        const std::vector<TileRect> rects = cover_flagged_tiles(flags, tx, ty, max_rects);
        INFO("trial " << trial << ": " << tx << "x" << ty << ", at most " << max_rects);
        CHECK(rects.size() <= max_rects);
        size_t uncovered = 0;
        for (int y = 0; y < ty; ++y)
            for (int x = 0; x < tx; ++x) {
                if (!flags[size_t(y) * tx + x]) continue;
                bool covered = false;
                for (const TileRect& r : rects) covered = covered || (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1);
                uncovered += !covered;
            }
        CHECK(uncovered == 0);
        for (const TileRect& r : rects) {
            CHECK((r.x0 >= 0 && r.y0 >= 0 && r.x1 <= tx && r.y1 <= ty && r.x0 < r.x1 && r.y0 < r.y1));
        }
    }
}

TEST_CASE("no flagged tile, no rectangle; one tile, its own rectangle", "[region]") {
    std::vector<uint32_t> flags(12 * 8, 0u);
    CHECK(cover_flagged_tiles(flags, 12, 8, 8).empty());
    flags[3 * 12 + 5] = 1u;
    const std::vector<TileRect> one = cover_flagged_tiles(flags, 12, 8, 8);
    REQUIRE(one.size() == 1);
    CHECK(one[0] == TileRect{5, 3, 6, 4});
}
