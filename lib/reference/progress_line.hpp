// A one-line progress report on stderr for renders long enough to wonder about, shown only
// when stderr is a terminal so logs and ctest output stay clean.
#ifndef ANTUMBRA_REFERENCE_PROGRESS_LINE_HPP
#define ANTUMBRA_REFERENCE_PROGRESS_LINE_HPP

#include <cstdint>
#include <string>

namespace antumbra::reference {

class ProgressLine {
public:
    ProgressLine(std::string label, bool wanted);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    // Called by one thread only; prints at most four times a second, and nothing during
    // the first second.
    void update(int rows_done, int rows_total, uint64_t rays, double seconds);
    // Ends the line if anything was printed.
    void finish();

private:
    std::string label_;
    bool enabled_ = false;
    bool printed_ = false;
    double last_print_ = 0.0;
};

}  // namespace antumbra::reference

#endif
