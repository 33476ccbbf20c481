// The names of chapter 15's effects and of their two evaluators, on their own so that the scene (which chooses
// an evaluator per effect) and the effect table (core/effects.h) can both use them.
#pragma once

#include <array>
#include <cstddef>

namespace rt {

// In the chapter's order: 15.1, 15.2, 15.3, 15.4, 15.5.1, 15.5.2.
enum class Effect { texture, normal_map, environment, projector, reflection, shadow };
inline constexpr std::size_t effect_count = 6;

// approx: the real-time approximation (the raster's default); exact: what it stands in for (the truth's).
enum class Evaluator { approx, exact };

// One evaluator per effect, indexed by Effect.
struct EvaluatorChoice {
    std::array<Evaluator, effect_count> of{};  // all approx

    Evaluator operator[](Effect e) const { return of[std::size_t(e)]; }
    Evaluator& operator[](Effect e) { return of[std::size_t(e)]; }
    bool operator==(const EvaluatorChoice&) const = default;

    static EvaluatorChoice all(Evaluator e) {
        EvaluatorChoice c;
        c.of.fill(e);
        return c;
    }
};

} // namespace rt
