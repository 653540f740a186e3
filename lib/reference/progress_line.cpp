#include "reference/progress_line.hpp"

#include <cstdio>
#include <utility>

#include <unistd.h>

namespace antumbra::reference {

ProgressLine::ProgressLine(std::string label, bool wanted)
    : label_(std::move(label)), enabled_(wanted && isatty(STDERR_FILENO) == 1) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(int rows_done, int rows_total, uint64_t rays, double seconds) {
    if (!enabled_ || seconds < 1.0 || seconds - last_print_ < 0.25) return;
    last_print_ = seconds;
    printed_ = true;
    const double percent = rows_total > 0 ? 100.0 * rows_done / rows_total : 100.0;
    std::fprintf(stderr, "\r%s: %5.1f%% of rows, %.2f Mrays/s, %.0f s  ", label_.c_str(), percent,
                 rays / seconds * 1e-6, seconds);
    std::fflush(stderr);
}

void ProgressLine::finish() {
    if (!printed_) return;
    std::fprintf(stderr, "\n");
    printed_ = false;
}

}  // namespace antumbra::reference
