// Limits that keep hostile input from crashing, hanging or exhausting the machine. Each check names what it
// refused; the callers turn that into an InputError (exit 4) naming the file and key.
//  - Nesting: JSON texts (scenes, suites, --set values, glTF) and glTF node hierarchies may nest at most
//    max_nesting_depth levels, so no recursive walk can overflow the stack.
//  - Files: inputs are regular files only; a FIFO or a device (/dev/zero) would block or never end.
//  - Memory: an image, texture, map or mesh whose size is known before it is allocated must fit in the memory
//    budget (bytes; `--max-memory`, default a quarter of the machine's physical memory).
//    It bounds each single allocation that input sizes, not the sum over a run).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace rt {

inline constexpr int max_nesting_depth = 256;

// The deepest nesting of arrays and objects in a JSON text (strings and comments skipped), stopping early once
// it exceeds `limit`. Malformed text gives whatever depth was reached: the parser reports the syntax error.
int json_nesting_depth(const std::string& text, int limit = max_nesting_depth);

// Why `path` is not a readable regular file ("no such file", "is a directory", "is not a regular file
// (a FIFO, device or socket)"), or nothing when it is one.
std::optional<std::string> not_a_regular_file(const std::string& path);

// The process-wide memory budget in bytes. Set once by the command line before any work; read everywhere.
std::uint64_t memory_budget();
void set_memory_budget(std::uint64_t bytes);
std::uint64_t default_memory_budget();  // a quarter of physical memory (sysconf), at least 256 MiB

// A message when `bytes` (a double, so that products of hostile sizes cannot wrap) exceed the budget:
// "needs 4.8 GB for a 20000 x 20000 image, more than the memory budget of 3.9 GB (--max-memory)".
std::optional<std::string> over_memory_budget(double bytes, const std::string& what);

// "4.8 GB", "12 MB": a byte count for messages.
std::string byte_text(double bytes);

} // namespace rt
