// Where the public test material lives (../shared/data from the project root), and a helper to skip a test
// with a message when it is absent.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

namespace rt::test {

inline std::string shared_data(const std::string& relative) {
    return std::string(RT_SHARED_DATA) + "/" + relative;
}

inline std::string source_dir(const std::string& relative) {
    return std::string(RT_SOURCE_DIR) + "/" + relative;
}

// True when the file exists; otherwise emits a WARN naming it so the skip is visible in the log.
inline bool have_shared_data(const std::string& relative) {
    if (std::filesystem::exists(shared_data(relative))) return true;
    WARN("skipped: test material " << shared_data(relative) << " is absent");
    return false;
}

} // namespace rt::test
