#include "app/sweep/pareto.h"

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

bool finite(const CostError& p) { return std::isfinite(p.cost) && std::isfinite(p.error); }

double low(const CostError& p) { return std::isfinite(p.cost_q1) ? p.cost_q1 : p.cost; }
double high(const CostError& p) { return std::isfinite(p.cost_q3) ? p.cost_q3 : p.cost; }

bool dominates(const CostError& a, const CostError& b) { return high(a) < low(b) && a.error <= b.error; }

bool dominated(const std::vector<CostError>& points, std::size_t i) {
    for (const CostError& q : points)
        if (finite(q) && dominates(q, points[i])) return true;
    return false;
}

} // namespace

std::vector<int> pareto_front(const std::vector<CostError>& points) {
    std::vector<int> front;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (finite(points[i]) && !dominated(points, i)) front.push_back(int(i));
    std::stable_sort(front.begin(), front.end(),
                     [&](int a, int b) { return points[std::size_t(a)].cost < points[std::size_t(b)].cost; });
    return front;
}

} // namespace rt
