// A progress bar on the terminal (stderr), safe to update from many threads;
// silent when stderr is not a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace st::cli {

class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();
    void update(uint64_t done, uint64_t total);
    void finish();

private:
    std::string label_;
    std::mutex m_;
    std::chrono::steady_clock::time_point start_, last_;
    bool tty_, shown_ = false, finished_ = false;
};

}  // namespace st::cli
