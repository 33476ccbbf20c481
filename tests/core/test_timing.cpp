// The statistics of repeated timings against quartiles computed by hand (type 7: h = (n - 1) p), and the
// repeat loop's aggregation by pass name on a scripted renderer (no clock read by the checks).
#include "core/timing.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

namespace {

// A renderer whose pass times follow a script: run i reports main = main_ms[i], shadow = 1 + i, and the counter
// "run" = i (a counter measured during the run, as gl's CPU time per pass).
struct ScriptedRenderer {
    std::vector<double> main_ms;
    int runs = 0;

    rt::RenderResult operator()() {
        rt::RenderResult r;
        r.image = rt::Image(1, 1, glm::vec4(float(runs)));
        double main = main_ms[std::size_t(runs)], shadow = 1.0 + runs;
        r.passes = {{"shadow", shadow}, {"main", main}};
        r.total_ms = main + shadow;
        r.counters["passes.main"] = 1;
        r.counters["run"] = std::uint64_t(runs);
        ++runs;
        return r;
    }
};

} // namespace

TEST_CASE("quantile interpolates linearly between order statistics (type 7)", "[core][timing]") {
    std::vector<double> x = {1.0, 2.0, 4.0, 8.0};  // h = 3 p
    CHECK(rt::quantile(x, 0.0) == 1.0);
    CHECK(rt::quantile(x, 0.25) == Approx(1.75));  // h = 0.75: 1 + 0.75 (2 - 1)
    CHECK(rt::quantile(x, 0.5) == Approx(3.0));    // h = 1.5: 2 + 0.5 (4 - 2)
    CHECK(rt::quantile(x, 0.75) == Approx(5.0));   // h = 2.25: 4 + 0.25 (8 - 4)
    CHECK(rt::quantile(x, 1.0) == 8.0);
}

TEST_CASE("summarize an odd count: the median is the middle sample", "[core][timing]") {
    std::vector<double> x = {30.0, 10.0, 50.0, 20.0, 40.0};  // sorted 10 20 30 40 50, h = 4 p
    rt::TimeStats s = rt::summarize(x, 99.0);
    CHECK(s.median == 30.0);
    CHECK(s.q1 == 20.0);  // h = 1
    CHECK(s.q3 == 40.0);  // h = 3
    CHECK(s.min == 10.0);
    CHECK(s.max == 50.0);
    CHECK(s.samples == x);  // in the order they ran
    CHECK(s.cold == 99.0);
}

TEST_CASE("summarize an even count: the median is the mean of the middle two", "[core][timing]") {
    std::vector<double> x = {7.0, 3.0, 1.0, 5.0, 11.0, 9.0};  // sorted 1 3 5 7 9 11, h = 5 p
    rt::TimeStats s = rt::summarize(x, 0.0);
    CHECK(s.median == Approx(6.0));  // h = 2.5: 5 + 0.5 (7 - 5)
    CHECK(s.q1 == Approx(3.5));      // h = 1.25: 3 + 0.25 (5 - 3)
    CHECK(s.q3 == Approx(8.5));      // h = 3.75: 7 + 0.75 (9 - 7)
    CHECK(s.min == 1.0);
    CHECK(s.max == 11.0);
}

TEST_CASE("summarize two samples and one sample", "[core][timing]") {
    std::vector<double> two = {4.0, 2.0};  // h = p
    rt::TimeStats s2 = rt::summarize(two, 10.0);
    CHECK(s2.median == Approx(3.0));
    CHECK(s2.q1 == Approx(2.5));
    CHECK(s2.q3 == Approx(3.5));
    std::vector<double> one = {12.5};
    rt::TimeStats s1 = rt::summarize(one, 40.0);
    CHECK(s1.median == 12.5);
    CHECK(s1.q1 == 12.5);
    CHECK(s1.q3 == 12.5);
    CHECK(s1.min == 12.5);
    CHECK(s1.max == 12.5);
    CHECK(s1.cold == 40.0);
    CHECK_THROWS(rt::summarize(std::vector<double>{}, 0.0));
}

TEST_CASE("repeat_render: one warm-up, then repeat timed runs aggregated per pass name", "[core][timing]") {
    ScriptedRenderer script{{100.0, 30.0, 10.0, 20.0}};
    std::vector<int> seen;
    rt::TimedRender t = rt::repeat_render(std::ref(script), 3, [&](int run, int runs) {
        seen.push_back(run);
        CHECK(runs == 4);
    });
    CHECK(script.runs == 4);
    CHECK(seen == std::vector<int>{0, 1, 2, 3});
    CHECK(t.timing.repeat == 3);
    const rt::TimeStats& main = t.timing.passes.at("main");
    CHECK(main.cold == 100.0);
    CHECK(main.samples == std::vector<double>{30.0, 10.0, 20.0});
    CHECK(main.median == 20.0);
    CHECK(main.q1 == 15.0);
    CHECK(main.q3 == 25.0);
    const rt::TimeStats& shadow = t.timing.passes.at("shadow");
    CHECK(shadow.cold == 1.0);
    CHECK(shadow.samples == std::vector<double>{2.0, 3.0, 4.0});
    CHECK(t.timing.total.samples == std::vector<double>{32.0, 13.0, 24.0});
    CHECK(t.timing.total.cold == 101.0);
    // The result has the warm-up run's image, the last timed run's counters and the medians as its times.
    CHECK(t.result.image.at(0, 0).r == 0.0f);
    CHECK(t.result.counters.at("passes.main") == 1);
    CHECK(t.result.counters.at("run") == 3);
    REQUIRE(t.result.passes.size() == 2);
    CHECK(t.result.passes[0].name == "shadow");
    CHECK(t.result.passes[0].ms == 3.0);
    CHECK(t.result.passes[1].name == "main");
    CHECK(t.result.passes[1].ms == 20.0);
    CHECK(t.result.total_ms == 24.0);
    CHECK_THROWS(rt::repeat_render(std::ref(script), 0));
}

TEST_CASE("passes of one name within a run are summed", "[core][timing]") {
    auto render = [] {
        rt::RenderResult r;
        r.passes = {{"reflection", 2.0}, {"reflection", 3.0}};
        r.total_ms = 5.0;
        return r;
    };
    rt::TimedRender t = rt::repeat_render(render, 2);
    CHECK(t.timing.passes.at("reflection").samples == std::vector<double>{5.0, 5.0});
    REQUIRE(t.result.passes.size() == 1);
    CHECK(t.result.passes[0].ms == 5.0);
}

TEST_CASE("the truth's share-of-thread-time passes are labelled as estimates in one table", "[core][timing]") {
    for (const char* pass : {"shadow_rays", "projector_rays", "reflection_rays"}) {
        const rt::PassNote* n = rt::pass_note(pass);
        REQUIRE(n != nullptr);
        CHECK(n->estimate);
        CHECK_FALSE(n->note.empty());
    }
    for (const char* pass : {"main", "shadow", "reflection", "primary_rays", "bvh_build", "fine_mesh", "normal_map_bake"})
        CHECK(rt::pass_note(pass) == nullptr);  // the height fields' geometry is built by each render (15.2)
}
