#include "app/progress.h"

#include <fmt/format.h>

#include <cstdio>
#include <unistd.h>

namespace rt {

ProgressLine::ProgressLine() : enabled_(isatty(STDERR_FILENO) == 1) {
    if (enabled_) thread_ = std::thread([this] { loop(); });
}

ProgressLine::~ProgressLine() {
    if (!enabled_) return;
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    clear_line();
}

void ProgressLine::stage(const std::string& name) {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    stage_ = name;
    stage_start_ = std::chrono::steady_clock::now();
}

void ProgressLine::clear_line() {
    if (printed_) std::fputs("\r\033[K", stderr);
    printed_ = false;
}

void ProgressLine::loop() {
    std::unique_lock lock(mutex_);
    while (!stop_) {
        wake_.wait_for(lock, std::chrono::milliseconds(250));
        if (stop_ || stage_.empty()) continue;
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start_).count();
        if (s < 1.0) continue;
        std::fputs(fmt::format("\r\033[K[rastertruth] {}: {:.1f} s", stage_, s).c_str(), stderr);
        std::fflush(stderr);
        printed_ = true;
    }
}

} // namespace rt
