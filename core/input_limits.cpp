#include "core/input_limits.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>

#include <sys/stat.h>
#include <unistd.h>

namespace rt {

namespace {

std::atomic<std::uint64_t> budget{0};  // 0: not set, use the default

// Skips a string starting at text[i] == '"'; returns the index after its closing quote.
std::size_t skip_string(const std::string& text, std::size_t i) {
    for (++i; i < text.size(); ++i) {
        if (text[i] == '\\') ++i;
        else if (text[i] == '"') return i + 1;
    }
    return i;
}

// Skips a // or /* */ comment starting at text[i] == '/'; returns the index after it.
std::size_t skip_comment(const std::string& text, std::size_t i) {
    if (i + 1 >= text.size()) return i + 1;
    if (text[i + 1] == '/') {
        std::size_t end = text.find('\n', i);
        return end == std::string::npos ? text.size() : end + 1;
    }
    if (text[i + 1] != '*') return i + 1;
    std::size_t end = text.find("*/", i + 2);
    return end == std::string::npos ? text.size() : end + 2;
}

} // namespace

int json_nesting_depth(const std::string& text, int limit) {
    int depth = 0, deepest = 0;
    for (std::size_t i = 0; i < text.size();) {
        char c = text[i];
        if (c == '"') { i = skip_string(text, i); continue; }
        if (c == '/') { i = skip_comment(text, i); continue; }
        if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
        else if (c == ']' || c == '}') depth = std::max(0, depth - 1);
        if (deepest > limit) return deepest;
        ++i;
    }
    return deepest;
}

std::optional<std::string> not_a_regular_file(const std::string& path) {
    struct stat st {};
    if (path.empty()) return std::string("no such file");
    if (::stat(path.c_str(), &st) != 0)
        return std::string(errno == ENAMETOOLONG ? "no such file (the name is longer than the system allows)" : "no such file");
    if (S_ISDIR(st.st_mode)) return std::string("is a directory, not a file");
    if (!S_ISREG(st.st_mode)) return std::string("is not a regular file (a FIFO, device or socket); only regular files are read");
    return std::nullopt;
}

std::uint64_t default_memory_budget() {
    long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    std::uint64_t physical = pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
    return std::max<std::uint64_t>(physical / 4, std::uint64_t(256) << 20);
}

std::uint64_t memory_budget() {
    std::uint64_t b = budget.load();
    return b ? b : default_memory_budget();
}

void set_memory_budget(std::uint64_t bytes) { budget.store(bytes); }

std::string byte_text(double bytes) {
    const char* units[] = {"bytes", "KB", "MB", "GB", "TB", "PB", "EB"};
    int u = 0;
    while (bytes >= 1000.0 && u < 6) bytes /= 1000.0, ++u;
    char buf[64];
    std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
    return buf;
}

std::optional<std::string> over_memory_budget(double bytes, const std::string& what) {
    if (bytes <= double(memory_budget())) return std::nullopt;
    return "needs " + byte_text(bytes) + " for " + what + ", more than the memory budget of " +
           byte_text(double(memory_budget())) + " (--max-memory)";
}

} // namespace rt
