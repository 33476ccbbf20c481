#include "core/json_lines.h"

#include <cctype>

namespace rt {

namespace {

// A minimal walk over JSON text that records the line of every key and array element.
class LineScanner {
public:
    explicit LineScanner(const std::string& text) : s_(text) {}

    JsonLines run() {
        value("");
        return std::move(lines_);
    }

private:
    const std::string& s_;
    std::size_t i_ = 0;
    int line_ = 1;
    JsonLines lines_;

    bool more() const { return i_ < s_.size(); }
    char peek() const { return more() ? s_[i_] : '\0'; }
    void advance() {
        if (s_[i_] == '\n') ++line_;
        ++i_;
    }

    void skip_comment() {
        bool block = s_[i_ + 1] == '*';
        i_ += 2;
        while (more() && !(block ? s_.compare(i_, 2, "*/") == 0 : s_[i_] == '\n')) advance();
        if (block && more()) i_ += 2;
    }

    void skip_space() {
        while (more()) {
            if (std::isspace((unsigned char)s_[i_])) advance();
            else if (s_[i_] == '/' && i_ + 1 < s_.size() && (s_[i_ + 1] == '/' || s_[i_ + 1] == '*')) skip_comment();
            else return;
        }
    }

    // Returns the raw text between the quotes (escapes are kept as written).
    std::string string() {
        std::size_t start = ++i_;
        while (more() && s_[i_] != '"') i_ += (s_[i_] == '\\') ? 2 : 1;
        std::string out = s_.substr(start, std::min(i_, s_.size()) - start);
        if (more()) ++i_;
        return out;
    }

    void scalar() {
        while (more() && (std::isalnum((unsigned char)s_[i_]) || s_[i_] == '-' || s_[i_] == '+' || s_[i_] == '.')) ++i_;
    }

    void value(const std::string& path) {
        skip_space();
        lines_.emplace(path, line_);
        char c = peek();
        if (c == '{') object(path);
        else if (c == '[') array(path);
        else if (c == '"') string();
        else scalar();
    }

    void object(const std::string& path) {
        ++i_;
        for (skip_space(); more() && peek() != '}'; skip_space()) {
            if (peek() != '"') return;  // not JSON we understand: stop
            int key_line = line_;
            std::string key = join_key(path, string());
            lines_[key] = key_line;
            skip_space();
            if (peek() != ':') return;
            ++i_;
            value(key);
            skip_space();
            if (peek() == ',') ++i_;
        }
        if (more()) ++i_;
    }

    void array(const std::string& path) {
        ++i_;
        int index = 0;
        for (skip_space(); more() && peek() != ']'; skip_space()) {
            std::size_t before = i_;
            value(join_key(path, std::to_string(index++)));
            skip_space();
            if (peek() == ',') ++i_;
            else if (i_ == before) return;  // no progress: not JSON we understand
        }
        if (more()) ++i_;
    }
};

} // namespace

std::string join_key(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

JsonLines json_key_lines(const std::string& text) { return LineScanner(text).run(); }

int line_of(const JsonLines& lines, const std::string& key_path) {
    for (std::string p = key_path;;) {
        auto it = lines.find(p);
        if (it != lines.end() && !p.empty()) return it->second;
        std::size_t dot = p.rfind('.');
        if (dot == std::string::npos) return 0;
        p.resize(dot);
    }
}

TextPosition position_of(const std::string& text, std::size_t byte_offset) {
    TextPosition pos;
    for (std::size_t i = 0; i < byte_offset && i < text.size(); ++i) {
        if (text[i] == '\n') ++pos.line, pos.column = 1;
        else ++pos.column;
    }
    return pos;
}

} // namespace rt
