#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace bench {

Progress::Progress(size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
    if (tty_) std::fputs("\r\033[K", stderr);
}

void Progress::step(const std::string& what) {
    draw(what);
    ++done_;
}

void Progress::draw(const std::string& what) {
    if (!tty_ || total_ == 0) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double fraction = double(done_) / double(total_);
    const int width = 28;
    const int filled = int(fraction * width);
    std::string bar(size_t(filled), '#');
    bar.append(size_t(width - filled), '.');
    char eta[32] = "--:--";
    if (done_ > 0) {
        const int s = int(elapsed / double(done_) * double(total_ - done_));
        std::snprintf(eta, sizeof eta, "%02d:%02d", s / 60, s % 60);
    }
    std::fprintf(stderr, "\r\033[K[%s] %3zu/%zu  ETA %s  %.50s", bar.c_str(), done_, total_, eta, what.c_str());
    std::fflush(stderr);
}

}  // namespace bench
