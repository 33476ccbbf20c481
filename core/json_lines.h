// Where things are in a JSON text, for error messages that name a line (pbrt-v4's FileLoc habit).
// The text is the one nlohmann::json parsed (comments allowed), so it is assumed well formed; on text that is
// not, the functions give up quietly and report fewer lines.
#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace rt {

// Key path ("camera.width", "objects.2", "objects.2.material") -> 1-based line where that key (or array
// element) starts. Paths use the same dotted form as InputError::key_path and `--set`.
using JsonLines = std::map<std::string, int>;

JsonLines json_key_lines(const std::string& text);

// The line of `key_path`, else of its nearest ancestor that appears in the text; 0 when none does.
int line_of(const JsonLines& lines, const std::string& key_path);

// 1-based line and column of a 0-based byte offset into `text`.
struct TextPosition {
    int line = 1;
    int column = 1;
};
TextPosition position_of(const std::string& text, std::size_t byte_offset);

// "a" + "b" -> "a.b"; "" + "b" -> "b".
std::string join_key(const std::string& path, const std::string& key);

} // namespace rt
