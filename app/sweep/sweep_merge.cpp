#include "app/sweep/sweep_merge.h"

#include "core/error.h"

#include <algorithm>
#include <set>

namespace rt {

namespace {

bool same_vary(const std::vector<VaryKey>& a, const std::vector<VaryKey>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].key != b[k].key || a[k].values != b[k].values) return false;
    return true;
}

bool same_sweep(const SweepTable& a, const SweepTable& b) {
    return a.spec.scene == b.spec.scene && a.spec.sets == b.spec.sets && same_vary(a.spec.vary, b.spec.vary) &&
           a.spec.repeat == b.spec.repeat && a.spec.attribute == b.spec.attribute && a.points_total == b.points_total;
}

std::string missing_points(const std::set<int>& have, int total) {
    std::string text;
    int listed = 0;
    for (int p = 0; p < total && listed < 8; ++p)
        if (!have.count(p)) text += (listed++ ? ", " : "") + std::to_string(p);
    return text;
}

// A part holds only the points of its own shard, each with the values the product gives that point.
void check_owned(const SweepRow& r, const SweepTable& part, const std::vector<SweepPoint>& points,
                 const std::string& name) {
    const Shard s = part.spec.shard;
    const std::string id = "point " + std::to_string(r.point);
    if (r.point < 0 || r.point >= part.points_total || std::size_t(r.point) >= points.size())
        throw InputError(name, "", id + " is outside the sweep's 0.." + std::to_string(part.points_total - 1));
    if (r.point % s.count != s.index)
        throw InputError(name, "", id + " is not of this part's shard " + std::to_string(s.index) + "/" +
                                       std::to_string(s.count) + " (its points p have p % " + std::to_string(s.count) +
                                       " == " + std::to_string(s.index) + ")");
    if (r.values != points[std::size_t(r.point)].values)
        throw InputError(name, "", id + "'s values are not those the sweep's --vary gives that point");
}

} // namespace

SweepTable merge_tables(const std::vector<SweepTable>& parts, const std::vector<std::string>& names) {
    if (parts.empty()) throw InputError("", "", "sweep-merge needs at least one sweep folder");
    SweepTable out = parts[0];
    out.rows.clear();
    out.spec.shard = {0, 1};
    std::set<int> have;
    const std::vector<SweepPoint> points = expand_points(parts[0].spec);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (!same_sweep(parts[0], parts[i]))
            throw InputError(names[i], "", "is a part of another sweep than " + names[0]);
        for (const SweepRow& r : parts[i].rows) {
            check_owned(r, parts[i], points, names[i]);
            if (!have.insert(r.point).second) throw InputError(names[i], "", "point " + std::to_string(r.point) + " is in two parts");
            out.rows.push_back(r);
        }
    }
    if (int(have.size()) != out.points_total)
        throw InputError("", "", "no part holds point(s) " + missing_points(have, out.points_total) + " of " +
                                     std::to_string(out.points_total));
    std::sort(out.rows.begin(), out.rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.point < b.point; });
    return out;
}

} // namespace rt
