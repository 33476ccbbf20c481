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
           a.spec.repeat == b.spec.repeat && a.points_total == b.points_total;
}

std::string missing_points(const std::set<int>& have, int total) {
    std::string text;
    int listed = 0;
    for (int p = 0; p < total && listed < 8; ++p)
        if (!have.count(p)) text += (listed++ ? ", " : "") + std::to_string(p);
    return text;
}

} // namespace

SweepTable merge_tables(const std::vector<SweepTable>& parts, const std::vector<std::string>& names) {
    if (parts.empty()) throw InputError("", "", "sweep-merge needs at least one sweep folder");
    SweepTable out = parts[0];
    out.rows.clear();
    out.spec.shard = {0, 1};
    std::set<int> have;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (!same_sweep(parts[0], parts[i]))
            throw InputError(names[i], "", "is a part of another sweep than " + names[0]);
        for (const SweepRow& r : parts[i].rows) {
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
