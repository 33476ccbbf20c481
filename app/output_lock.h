// An exclusive lock on an output folder (flock(2) on DIR/.rastertruth.lock), held while a run writes into it,
// so two runs into one folder cannot interleave their files. A second run fails at once with an InputError
// naming the folder (exit 4) instead of waiting.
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
    int fd_ = -1;
};

} // namespace rt
