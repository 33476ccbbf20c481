// The Pareto front on hand-made tables: dominated points, ties, non-finite points, time intervals.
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

TEST_CASE("pareto front: ties in time are never decided by error, ties in error by time", "[sweep][pareto]") {
    std::vector<CostError> t = {
        {2.0, 0.2},  // 0: tied exactly with 1: both on the front
        {2.0, 0.2},  // 1
        {2.0, 0.3},  // 2: same time as 0, worse error: not slower, so on the front
        {5.0, 0.2},  // 3: same error as 0, slower: dominated
        {1.0, 0.9},  // 4: fastest: on the front
        {6.0, 0.1},  // 5: best error: on the front
    };
    CHECK(pareto_front(t) == std::vector<int>{4, 0, 1, 2, 5});
}

TEST_CASE("pareto front: a point is dominated only when its time interval lies entirely above", "[sweep][pareto]") {
    // The 15.5.2 study at map size 2048 (README): medians 598.1, 599.0, 600.3 ms, RMSE .0154, .0146, .0175,
    // with quartiles about 10 ms either side (made up, and far narrower than the spread between identical runs
    // that issue 11 reports). Every interval overlaps the others, so no point is known to be slower than
    // another: all three are on the front, though pcf 2 has the worst error and pcf 0 does the least work.
    std::vector<CostError> t = {
        {598.1, 0.0154, 590.0, 610.0},  // 0: pcf 0
        {599.0, 0.0146, 592.0, 612.0},  // 1: pcf 1
        {600.3, 0.0175, 589.0, 611.0},  // 2: pcf 2
        {33.9, 0.0192, 33.0, 35.0},     // 3: 1024, pcf 0: faster than all of them, worse error
    };
    CHECK(pareto_front(t) == std::vector<int>{3, 0, 1, 2});
    // Interval dominance needs a gap: pcf 2's q1 above pcf 0's q3 (and its error not better) makes it dominated.
    t[2] = {620.0, 0.0175, 611.0, 625.0};
    CHECK(pareto_front(t) == std::vector<int>{3, 0, 1});
    // Touching intervals (pcf 0's q3 equal to pcf 2's q1) are not disjoint, and pcf 1's overlaps: pcf 2 stays.
    t[2] = {620.0, 0.0175, 610.0, 625.0};
    CHECK(pareto_front(t) == std::vector<int>{3, 0, 1, 2});
    // A better error is never dominated, however slow.
    t[2] = {5000.0, 0.0100, 4990.0, 5010.0};
    CHECK(pareto_front(t) == std::vector<int>{3, 0, 1, 2});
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
