// Spreads the rows of an image over threads and keeps the count of rays they trace.
#ifndef ANTUMBRA_REFERENCE_ROW_SCHEDULER_HPP
#define ANTUMBRA_REFERENCE_ROW_SCHEDULER_HPP

#include <cstdint>
#include <functional>
#include <string>

#include "reference/images.hpp"

namespace antumbra::reference {

struct RayCounts {
    uint64_t primary = 0;
    uint64_t shadow = 0;
    uint64_t ambient = 0;
    uint64_t total() const { return primary + shadow + ambient; }
};

// Calls trace_row(y, counts) once for every row 0 .. height-1 on `threads` threads
// (0 = hardware concurrency), handing rows out one at a time: a band of penumbra costs
// far more than open floor, and static slices would leave a thread idle. The calling
// thread works too. The first exception a row throws stops the others and is rethrown.
// Returns the rays counted and the wall time.
TraceStats run_rows(int height, int threads, const std::string& label, bool progress,
                    const std::function<void(int y, RayCounts& counts)>& trace_row);

// The number of threads a Settings::threads value stands for.
int resolve_thread_count(int requested);

}  // namespace antumbra::reference

#endif
