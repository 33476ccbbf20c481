// Shared by the libFuzzer targets: the fuzzer's bytes as a file (the loaders read paths), in /dev/shm, and
// the error types a loader may throw on bad input. Anything else that escapes (another exception, a crash,
// a sanitizer report) is a finding.
#pragma once

#include "core/error.h"
#include "core/input_limits.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

namespace rt::fuzz {

// A file /dev/shm/rt-fuzz-PID<suffix> holding `bytes`, removed when done.
struct TempInput {
    std::string path;
    TempInput(const std::string& bytes, const std::string& suffix)
        : path("/dev/shm/rt-fuzz-" + std::to_string(::getpid()) + suffix) {
        std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
    }
    ~TempInput() { std::remove(path.c_str()); }
};

// Small budget: the fuzzer must find the checks, not exhaust the machine.
inline void limit_memory() { set_memory_budget(std::uint64_t(64) << 20); }

} // namespace rt::fuzz
