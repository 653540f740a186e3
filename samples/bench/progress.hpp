// A progress bar with an ETA on the terminal (stderr), and silence when stderr is not one.
#pragma once

#include <chrono>
#include <string>

namespace bench {

class Progress {
public:
    explicit Progress(size_t total);
    ~Progress();
    // Marks one step done; `what` names the step now starting.
    void step(const std::string& what);
    void set_total(size_t total) { total_ = total; }

private:
    void draw(const std::string& what);
    size_t total_, done_ = 0;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace bench
