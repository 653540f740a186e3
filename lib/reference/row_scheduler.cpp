#include "reference/row_scheduler.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "reference/progress_line.hpp"

namespace antumbra::reference {

int resolve_thread_count(int requested) {
    if (requested > 0) return requested;
    return std::max(1u, std::thread::hardware_concurrency());
}

TraceStats run_rows(int height, int threads, const std::string& label, bool progress,
                    const std::function<void(int y, RayCounts& counts)>& trace_row) {
    const int thread_count = std::max(1, std::min(resolve_thread_count(threads), height));
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    std::atomic<int> next_row{0};
    std::atomic<int> rows_done{0};
    std::atomic<uint64_t> rays_so_far{0};
    std::atomic<bool> failed{false};
    std::exception_ptr first_failure;
    std::mutex failure_mutex;
    std::vector<RayCounts> counts(static_cast<size_t>(thread_count));
    ProgressLine line(label, progress);

    auto work = [&](int worker) {
        try {
            for (int y = next_row++; y < height && !failed; y = next_row++) {
                const uint64_t before = counts[size_t(worker)].total();
                trace_row(y, counts[size_t(worker)]);
                rays_so_far += counts[size_t(worker)].total() - before;
                ++rows_done;
                if (worker == 0) line.update(rows_done, height, rays_so_far, elapsed());
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(failure_mutex);
            if (!first_failure) first_failure = std::current_exception();
            failed = true;
        }
    };
    std::vector<std::thread> helpers;
    try {
        for (int worker = 1; worker < thread_count; ++worker) helpers.emplace_back(work, worker);
    } catch (...) {
        // No thread to spare: the threads already started and this one finish the rows.
    }
    work(0);
    for (std::thread& helper : helpers) helper.join();
    line.finish();
    if (first_failure) std::rethrow_exception(first_failure);

    TraceStats stats;
    for (const RayCounts& c : counts) {
        stats.primary_rays += c.primary;
        stats.shadow_rays += c.shadow;
        stats.ambient_rays += c.ambient;
    }
    stats.seconds = elapsed();
    stats.threads = int(helpers.size()) + 1;
    return stats;
}

}  // namespace antumbra::reference
