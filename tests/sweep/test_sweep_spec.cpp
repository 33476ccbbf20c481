// --vary and --shard parsing, the cartesian product, shards and the truth-cache rule.
#include "app/sweep/sweep_spec.h"
#include "app/sweep/sweep_run.h"
#include "app/sweep/truth_config.h"
#include "core/error.h"

#include <catch2/catch.hpp>

using namespace rt;

TEST_CASE("parse_vary splits values at commas outside brackets and quotes", "[sweep][spec]") {
    VaryKey v = parse_vary("camera.eye=[0,1,5],[0,2,5]");
    CHECK(v.key == "camera.eye");
    CHECK(v.values == std::vector<std::string>{"[0,1,5]", "[0,2,5]"});
    CHECK(parse_vary("materials.0.filter=nearest,bilinear,trilinear").values.size() == 3);
    CHECK(parse_vary("name=\"a,b\",c").values == std::vector<std::string>{"\"a,b\"", "c"});
    CHECK_THROWS_AS(parse_vary("camera.width"), InputError);
    CHECK_THROWS_AS(parse_vary("camera.width=32,,64"), InputError);
}

TEST_CASE("parse_shard takes I/N with 0 <= I < N", "[sweep][spec]") {
    Shard s = parse_shard("2/4");
    CHECK(s.index == 2);
    CHECK(s.count == 4);
    for (const char* bad : {"4/4", "-1/2", "1/0", "1", "a/2", "1/2x"}) CHECK_THROWS_AS(parse_shard(bad), InputError);
}

TEST_CASE("the product varies the last key fastest and shards take every N-th point", "[sweep][spec]") {
    SweepSpec spec;
    spec.vary = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
    std::vector<SweepPoint> p = expand_points(spec);
    REQUIRE(p.size() == 6);
    CHECK(p[0].values == std::vector<std::string>{"1", "x"});
    CHECK(p[1].values == std::vector<std::string>{"1", "y"});
    CHECK(p[3].values == std::vector<std::string>{"2", "x"});
    CHECK(p[5].index == 5);
    std::vector<SweepPoint> s = shard_points(p, {1, 4});
    REQUIRE(s.size() == 2);
    CHECK(s[0].index == 1);
    CHECK(s[1].index == 5);
    spec.sets = {"camera.width=8"};
    std::vector<Override> ov = point_overrides(spec, p[4]);
    REQUIRE(ov.size() == 3);
    CHECK(ov[0].key_path == "camera.width");
    CHECK(ov[2].key_path == "b");
    CHECK(ov[2].value == "y");
}

TEST_CASE("validate_spec refuses no key, a key twice, repeat < 1", "[sweep][spec]") {
    SweepSpec spec;
    CHECK_THROWS_AS(validate_spec(spec), InputError);
    spec.vary = {{"a", {"1"}}, {"a", {"2"}}};
    CHECK_THROWS_AS(validate_spec(spec), InputError);
    spec.vary = {{"a", {"1"}}};
    spec.repeat = 0;
    CHECK_THROWS_AS(validate_spec(spec), InputError);
}

TEST_CASE("truth-cache rule: raster.* and compare.* don't affect the truth, the rest does", "[sweep][truth]") {
    CHECK_FALSE(affects_truth("raster.interpolation"));
    CHECK_FALSE(affects_truth("compare.threshold"));
    CHECK(affects_truth("materials.0.filter"));
    CHECK(affects_truth("camera.width"));
    CHECK_FALSE(affects_truth("lights.0.shadow.map_size"));  // shadow maps are the raster's alone
    CHECK(affects_truth("lights.0.cast_shadows"));           // but whether a light casts shadows is not
    CHECK(affects_truth("rasterize"));  // only the section "raster" itself is exempt
    CHECK_FALSE(affects_truth("environment.size"));    // the cube map's (15.3): the truth reads the source image
    CHECK_FALSE(affects_truth("environment.filter"));
    CHECK(affects_truth("environment.intensity"));

    nlohmann::json a = {{"camera", {{"width", 8}}}, {"raster", {{"interpolation", "affine"}}}, {"compare", {{"threshold", 0.1}}}};
    nlohmann::json b = a;
    b["raster"]["interpolation"] = "perspective";
    b["compare"]["threshold"] = 0.5;
    CHECK(truth_config_key(a) == truth_config_key(b));
    b["camera"]["width"] = 9;
    CHECK(truth_config_key(a) != truth_config_key(b));
}

TEST_CASE("truth-cache rule: the reference texture filter makes one truth serve every material filter",
          "[sweep][truth]") {
    nlohmann::json a = {{"materials", {{{"filter", "nearest"}, {"wrap_u", "repeat"}}}},
                        {"truth", {{"texture_filter", "match"}}}};
    nlohmann::json b = a;
    b["materials"][0]["filter"] = "trilinear";
    CHECK(truth_config_key(a) != truth_config_key(b));  // match: the truth filters as the material does
    a["truth"]["texture_filter"] = b["truth"]["texture_filter"] = "reference";
    CHECK(truth_config_key(a) == truth_config_key(b));
    b["materials"][0]["wrap_u"] = "clamp";  // a wrap mode still reaches the reference
    CHECK(truth_config_key(a) != truth_config_key(b));
}
