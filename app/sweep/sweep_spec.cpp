#include "app/sweep/sweep_spec.h"

#include "core/error.h"

#include <set>

namespace rt {

namespace {

// Splits at commas that are not inside [...], {...} or "...".
std::vector<std::string> split_values(const std::string& text) {
    std::vector<std::string> out(1);
    int depth = 0;
    bool quoted = false;
    for (char c : text) {
        if (c == '"') quoted = !quoted;
        if (!quoted && (c == '[' || c == '{')) ++depth;
        if (!quoted && (c == ']' || c == '}')) --depth;
        if (c == ',' && depth == 0 && !quoted) out.emplace_back();
        else out.back() += c;
    }
    return out;
}

int parse_int(const std::string& text, const std::string& arg) {
    std::size_t used = 0;
    int v = -1;
    try {
        v = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size()) throw InputError("", "--shard", "\"" + arg + "\" is not of the form I/N");
    return v;
}

} // namespace

VaryKey parse_vary(const std::string& text) {
    Override ov = parse_override(text);
    VaryKey v{ov.key_path, split_values(ov.value)};
    for (const std::string& value : v.values)
        if (value.empty()) throw InputError("", v.key, "--vary " + text + " has an empty value");
    return v;
}

Shard parse_shard(const std::string& text) {
    std::size_t slash = text.find('/');
    if (slash == std::string::npos) throw InputError("", "--shard", "\"" + text + "\" is not of the form I/N");
    Shard s{parse_int(text.substr(0, slash), text), parse_int(text.substr(slash + 1), text)};
    if (s.count < 1 || s.index < 0 || s.index >= s.count)
        throw InputError("", "--shard", "\"" + text + "\": need 0 <= I < N");
    return s;
}

void validate_spec(const SweepSpec& spec) {
    if (spec.vary.empty()) throw InputError("", "--vary", "a sweep needs at least one --vary KEY=V1,V2,...");
    if (spec.repeat < 1) throw InputError("", "--repeat", "must be at least 1");
    if (spec.attribute && spec.renderer != "raster")
        throw InputError("", "--attribute", "splits the raster's error; it cannot be used with --renderer " + spec.renderer);
    std::set<std::string> seen;
    for (const VaryKey& v : spec.vary)
        if (!seen.insert(v.key).second) throw InputError("", v.key, "is varied twice");
}

std::vector<SweepPoint> expand_points(const SweepSpec& spec) {
    std::vector<SweepPoint> points(1);
    for (const VaryKey& v : spec.vary) {
        std::vector<SweepPoint> next;
        for (const SweepPoint& p : points)
            for (const std::string& value : v.values) {
                SweepPoint q = p;
                q.values.push_back(value);
                next.push_back(q);
            }
        points = std::move(next);
    }
    for (std::size_t i = 0; i < points.size(); ++i) points[i].index = int(i);
    return points;
}

std::vector<SweepPoint> shard_points(const std::vector<SweepPoint>& points, Shard shard) {
    std::vector<SweepPoint> out;
    for (const SweepPoint& p : points)
        if (p.index % shard.count == shard.index) out.push_back(p);
    return out;
}

std::vector<Override> point_overrides(const SweepSpec& spec, const SweepPoint& point) {
    std::vector<Override> out;
    for (const std::string& s : spec.sets) out.push_back(parse_override(s));
    for (std::size_t k = 0; k < spec.vary.size(); ++k) out.push_back({spec.vary[k].key, point.values[k]});
    return out;
}

} // namespace rt
