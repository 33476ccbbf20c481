// An exclusive lock on an output folder (flock(2) on DIR/.rastertruth.lock), held while a run writes into it,
// so two runs into one folder cannot interleave their files. A second run fails at once with an InputError
// naming the folder (exit 4) instead of waiting. The lock file is removed when the run ends, and by a SIGINT or
// SIGTERM (core/temp_files.h): a finished or interrupted run leaves no .rastertruth.lock behind.
#pragma once

#include <string>

namespace rt {

class OutputLock {
public:
    explicit OutputLock(const std::string& dir);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

private:
    std::string path_;
    int fd_ = -1;
    int slot_ = -1;  // in core/temp_files.h's table, so a signal removes the file too
};

} // namespace rt
