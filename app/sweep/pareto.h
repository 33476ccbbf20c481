// The Pareto front of (time, error) points, both to be minimised, with time known only within its spread: the
// points no other point beats reliably on time and at least matches on error.
#pragma once

#include <limits>
#include <vector>

namespace rt {

struct CostError {
    double cost = 0.0;   // e.g. raster time's median, ms
    double error = 0.0;  // e.g. RMSE
    // The cost's interquartile interval [cost_q1, cost_q3]; NaN (the default): no spread, [cost, cost].
    double cost_q1 = std::numeric_limits<double>::quiet_NaN();
    double cost_q3 = std::numeric_limits<double>::quiet_NaN();
};

// Indices of the points on the front, by increasing cost (then index). Point a dominates b when b's cost
// interval lies entirely above a's (a.cost_q3 < b.cost_q1) and b's error is not better (a.error <= b.error):
// a point within another's spread is never dominated by it, whatever its error, since the timings cannot tell
// which is faster. Points with a non-finite cost or error are never on the front and dominate nothing.
std::vector<int> pareto_front(const std::vector<CostError>& points);

} // namespace rt
