// Loads a genome on a thread of its own, so that the window stays
// responsive (and shows the progress) while the built-in genome is made or
// a file is read.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/model/genome.hpp"
#include "options.hpp"

namespace st::viewer {

struct LoadResult {
    std::unique_ptr<Genome> genome;  // null on error
    std::string source;              // what was loaded
    std::string error;               // why not
    std::vector<std::string> notes;
};

class GenomeLoader {
public:
    GenomeLoader() = default;
    ~GenomeLoader();
    GenomeLoader(const GenomeLoader&) = delete;
    GenomeLoader& operator=(const GenomeLoader&) = delete;

    // Starts loading (a load in progress is finished first).
    void start(const cli::GenomeOptions& o, const std::string& label);
    bool busy() const { return busy_; }
    // 0..1 while the generator reports; -1 when nothing is known (reading a file).
    float progress() const { return progress_; }
    double seconds() const;
    const std::string& label() const { return label_; }
    // The finished load, once.
    std::optional<LoadResult> take();

private:
    std::thread thread_;
    std::mutex m_;
    std::optional<LoadResult> done_;
    std::atomic<bool> busy_{false};
    std::atomic<float> progress_{-1};
    std::string label_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace st::viewer
