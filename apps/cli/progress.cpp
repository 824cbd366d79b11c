#include "progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace st::cli {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()), tty_(::isatty(2) != 0) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(uint64_t done, uint64_t total) {
    if (!tty_ || total == 0) return;
    std::lock_guard lock(m_);
    const auto now = std::chrono::steady_clock::now();
    if (finished_ || (shown_ && now - last_ < std::chrono::milliseconds(100) && done < total)) return;
    last_ = now;
    shown_ = true;
    const double f = static_cast<double>(done) / static_cast<double>(total);
    const int width = 30, fill = static_cast<int>(f * width);
    const double secs = std::chrono::duration<double>(now - start_).count();
    std::string bar(static_cast<size_t>(fill), '#');
    bar.append(static_cast<size_t>(width - fill), '.');
    std::fprintf(stderr, "\r%s [%s] %3d%%  %.1f s", label_.c_str(), bar.c_str(), static_cast<int>(f * 100), secs);
    std::fflush(stderr);
}

void ProgressBar::finish() {
    std::lock_guard lock(m_);
    if (finished_) return;
    finished_ = true;
    if (tty_ && shown_) std::fprintf(stderr, "\n");
}

}  // namespace st::cli
