#include "core/file_names.h"

namespace rt {

namespace {

constexpr std::size_t max_name_chars = 48;

bool is_safe(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

} // namespace

std::string file_name_part(std::size_t index, const std::string& name) {
    std::string safe = name.substr(0, max_name_chars);
    for (char& c : safe)
        if (!is_safe(c)) c = '_';
    return std::to_string(index) + "_" + safe;
}

} // namespace rt
