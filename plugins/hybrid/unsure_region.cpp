#include "unsure_region.hpp"

#include <algorithm>

namespace antumbra::hybrid {

namespace {

// Runs of columns holding a flagged tile within rows [y0, y1), gaps up to `bridge` tiles
// joined, appended to `out` (or extending the previous band's equal run).
void band_runs(const std::vector<uint32_t>& flags, int tiles_x, int y0, int y1, int bridge,
               std::vector<TileRect>& previous_band, std::vector<TileRect>& out) {
    std::vector<TileRect> band;
    int run_start = -1, last = -1;
    for (int x = 0; x < tiles_x; ++x) {
        bool any = false;
        for (int y = y0; y < y1 && !any; ++y) any = flags[size_t(y) * size_t(tiles_x) + size_t(x)] != 0;
        if (!any) continue;
        if (run_start >= 0 && x - last - 1 <= bridge) {
            last = x;
            continue;
        }
        if (run_start >= 0) band.push_back({run_start, y0, last + 1, y1});
        run_start = last = x;
    }
    if (run_start >= 0) band.push_back({run_start, y0, last + 1, y1});
    std::vector<TileRect> kept;
    for (TileRect r : band) {
        // A run equal to one of the band above continues that rectangle downward.
        auto same = std::find_if(out.begin(), out.end(), [&](const TileRect& o) {
            return o.x0 == r.x0 && o.x1 == r.x1 && o.y1 == r.y0 &&
                   std::find(previous_band.begin(), previous_band.end(), o) != previous_band.end();
        });
        if (same != out.end()) {
            same->y1 = r.y1;
            kept.push_back(*same);
        } else {
            out.push_back(r);
            kept.push_back(r);
        }
    }
    previous_band = kept;
}

}  // namespace

std::vector<TileRect> cover_flagged_tiles(const std::vector<uint32_t>& flags, int tiles_x, int tiles_y,
                                          size_t max_rects) {
    max_rects = std::max<size_t>(max_rects, 1);
    for (int band = 1, bridge = 0;; band *= 2, bridge = std::max(1, bridge * 2)) {
        std::vector<TileRect> out, previous;
        for (int y0 = 0; y0 < tiles_y; y0 += band) band_runs(flags, tiles_x, y0, std::min(tiles_y, y0 + band), bridge, previous, out);
        if (out.size() <= max_rects || (band >= tiles_y && bridge >= tiles_x)) return out;
    }
}

}  // namespace antumbra::hybrid
