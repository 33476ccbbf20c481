// The Pareto front of (time, error) points, both to be minimised: the points no other point beats on both.
#pragma once

#include <vector>

namespace rt {

struct CostError {
    double cost = 0.0;   // e.g. raster time, ms
    double error = 0.0;  // e.g. RMSE
};

// Indices of the points on the front, by increasing cost (then index). Point a dominates b when
// a.cost <= b.cost and a.error <= b.error with at least one strictly less; the front is every point that no
// point dominates, so exact ties (equal cost and error) are all on it. Points with a non-finite coordinate are
// never on it and dominate nothing.
std::vector<int> pareto_front(const std::vector<CostError>& points);

} // namespace rt
