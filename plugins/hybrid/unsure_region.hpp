// Where the volumes must be rasterized: the screen tiles holding at least one unsure pixel
// (flagged by the classification pass), covered by a few scissor rectangles. Few, because
// every rectangle re-submits the volume geometry (vertex work); tight, because what the
// rectangles cover is the volumes' fill. docs/hybrid.md gives the measurement behind it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace antumbra::hybrid {

struct TileRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // tiles, half-open
    bool operator==(const TileRect& o) const { return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1; }
};

// Rectangles covering every tile with flags[y * tiles_x + x] != 0, at most max_rects of
// them (max_rects >= 1), none covering a row band without a flagged tile. Bands of tile
// rows are grown (1, 2, 4, ... rows) and gaps between runs bridged until the count fits;
// equal runs of consecutive bands merge into one rectangle.
std::vector<TileRect> cover_flagged_tiles(const std::vector<uint32_t>& flags, int tiles_x, int tiles_y,
                                          size_t max_rects);

}  // namespace antumbra::hybrid
