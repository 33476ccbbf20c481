// What a sweep is asked for (docs/sweep.md): a scene, fixed --set overrides, and the varied keys whose values
// span a cartesian product of points; --shard I/N keeps every N-th point. Plain data and free functions.
#pragma once

#include "core/scene_load.h"
#include "core/timing.h"

#include <string>
#include <vector>

namespace rt {

// One --vary KEY=V1,V2,...: a scene key path and its values as given (each parsed like a --set value).
struct VaryKey {
    std::string key;
    std::vector<std::string> values;
};

// --shard I/N: this run keeps the points whose index p has p % count == index; 0 <= index < count.
struct Shard {
    int index = 0;
    int count = 1;
};

struct SweepSpec {
    std::string scene;                  // scene file path (resolved) or built-in name
    std::vector<std::string> sets;      // --set key=value, applied before the varied keys
    std::vector<VaryKey> vary;          // in command-line order; the first varies slowest
    int repeat = default_repeat;        // timed renders of each renderer after one warm-up (core/timing.h)
    Shard shard;
    std::string renderer = "raster";    // the approximation swept: raster or gl (SweepRow::raster holds its times; its columns are named after it)
    bool attribute = false;             // --attribute: each point's error split per effect (app/attribution.h)
};

// One point of the product: its index in the full (unsharded) product and one value per varied key.
struct SweepPoint {
    int index = 0;
    std::vector<std::string> values;  // values[k] belongs to SweepSpec::vary[k]
};

// "KEY=V1,V2,...": values are split at commas outside brackets and quotes, so "eye=[0,1,5],[0,2,5]" has two.
// Throws InputError naming the argument for a missing '=', an empty key or an empty value.
VaryKey parse_vary(const std::string& text);

// "I/N" with 0 <= I < N. Throws InputError otherwise.
Shard parse_shard(const std::string& text);

// Throws InputError for no varied key, a key varied twice, repeat < 1, or --attribute with another renderer than
// raster (attribution's variants are the raster's and the truth's).
void validate_spec(const SweepSpec& spec);

// Every point of the cartesian product, the last varied key fastest; index = position in that order.
std::vector<SweepPoint> expand_points(const SweepSpec& spec);

// The points of `points` whose index belongs to the shard.
std::vector<SweepPoint> shard_points(const std::vector<SweepPoint>& points, Shard shard);

// The --set overrides followed by one override per varied key: what load_scene gets for this point.
std::vector<Override> point_overrides(const SweepSpec& spec, const SweepPoint& point);

} // namespace rt
