// The Pareto front on hand-made tables: dominated points, ties, non-finite points.
#include "app/sweep/pareto.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using rt::CostError;
using rt::pareto_front;

TEST_CASE("pareto front keeps the points nothing beats on both time and error", "[sweep][pareto]") {
    //               0: fast, bad   1: dominated by 2   2: mid       3: slow, exact   4: dominated by 3
    std::vector<CostError> t = {{1.0, 0.50}, {3.0, 0.40}, {2.0, 0.30}, {8.0, 0.0}, {9.0, 0.0}};
    CHECK(pareto_front(t) == std::vector<int>{0, 2, 3});
}

TEST_CASE("pareto front: exact ties are all on it, a tie in one coordinate is decided by the other", "[sweep][pareto]") {
    std::vector<CostError> t = {
        {2.0, 0.2},  // 0: tied exactly with 1: both on the front
        {2.0, 0.2},  // 1
        {2.0, 0.3},  // 2: same time as 0, worse error: dominated
        {5.0, 0.2},  // 3: same error as 0, slower: dominated
        {1.0, 0.9},  // 4: fastest: on the front
        {6.0, 0.1},  // 5: best error: on the front
    };
    CHECK(pareto_front(t) == std::vector<int>{4, 0, 1, 5});
}

TEST_CASE("pareto front ignores non-finite points and handles the trivial cases", "[sweep][pareto]") {
    double nan = std::numeric_limits<double>::quiet_NaN();
    double inf = std::numeric_limits<double>::infinity();
    CHECK(pareto_front({}).empty());
    CHECK(pareto_front({{3.0, 1.0}}) == std::vector<int>{0});
    CHECK(pareto_front({{1.0, nan}, {2.0, 0.5}, {inf, 0.0}}) == std::vector<int>{1});
    // Increasing time with decreasing error: every point is on the front, ordered by time.
    CHECK(pareto_front({{4.0, 0.1}, {1.0, 0.4}, {2.0, 0.2}}) == std::vector<int>{1, 2, 0});
}
