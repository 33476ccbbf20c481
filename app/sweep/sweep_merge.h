// sweep-merge: the parts of a sharded sweep joined into the table one unsharded run gives.
#pragma once

#include "app/sweep/sweep_run.h"

#include <string>
#include <vector>

namespace rt {

// Joins tables of the same sweep (scene, --set, --vary and --repeat equal). Rows are ordered by point; the
// result's shard is 0/1. Throws InputError naming `names[i]` for a part of another sweep, a point outside the
// product or outside the part's own shard (p % N != I), a point whose values are not the product's for it, a
// point found twice, or (naming the first few) points no part holds.
SweepTable merge_tables(const std::vector<SweepTable>& parts, const std::vector<std::string>& names);

} // namespace rt
