// Two kinds of failure, kept apart (STYLE.md habit 4):
//  - InputError: the user's bad input (missing file, malformed JSON, unknown key, out-of-range value).
//    It names the file, the key path and, where known, the line. The command maps it to exit code 4.
//  - RT_CHECK: a broken invariant of ours; it throws std::logic_error with the source location.
// Library code never prints or exits; it throws, and app/ decides what the user sees.
#pragma once

#include <stdexcept>
#include <string>

namespace rt {

struct InputError : std::runtime_error {
    std::string file;      // the file at fault, may be empty (e.g. a --set override)
    std::string key_path;  // e.g. "camera.width" or "objects.2.material"; may be empty
    int line = 0;          // 1-based line in `file`, 0 when unknown

    InputError(std::string file_, std::string key_path_, std::string message, int line_ = 0);

    // "scene.json:12: camera.width: must be a positive integer"
    static std::string format(const std::string& file, const std::string& key_path, int line,
                              const std::string& message);
};

[[noreturn]] void check_failed(const char* expr, const char* file, int line);

} // namespace rt

#define RT_CHECK(expr) ((expr) ? (void)0 : ::rt::check_failed(#expr, __FILE__, __LINE__))
