#include "core/error.h"

#include <sstream>

namespace rt {

std::string InputError::format(const std::string& file, const std::string& key_path, int line,
                               const std::string& message) {
    std::ostringstream out;
    if (!file.empty()) {
        out << file;
        if (line > 0) out << ':' << line;
        out << ": ";
    }
    if (!key_path.empty()) out << key_path << ": ";
    out << message;
    return out.str();
}

InputError::InputError(std::string file_, std::string key_path_, std::string message, int line_)
    : std::runtime_error(format(file_, key_path_, line_, message)),
      file(std::move(file_)), key_path(std::move(key_path_)), line(line_) {}

void check_failed(const char* expr, const char* file, int line) {
    std::ostringstream out;
    out << "internal check failed: " << expr << " at " << file << ':' << line;
    throw std::logic_error(out.str());
}

} // namespace rt
