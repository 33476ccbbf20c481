// A progress line on stderr for work that takes over a second, shown only when stderr is a terminal
// (so logs, pipes and CI output stay clean). It names the stage and the time spent in it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace rt {

class ProgressLine {
public:
    ProgressLine();  // enabled only when stderr is a terminal
    ~ProgressLine(); // clears the line
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    void stage(const std::string& name);  // starts timing a new stage

private:
    void loop();
    void clear_line();

    bool enabled_ = false;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string stage_;
    std::chrono::steady_clock::time_point stage_start_;
    bool printed_ = false;
    bool stop_ = false;
    std::thread thread_;
};

} // namespace rt
