// Errors that add up: the metrics of which differences between two comparisons mean something (0 = no error),
// as report.json's attribution (attribution.h) and the supersampled reference's aliasing (reference.h) take them.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// mae, mse, rmse, percent_over, flip_mean, dssim (= 1 - ssim): the metrics of which differences are taken.
const std::vector<std::string>& decomposed_metrics();

// The decomposed metrics of one metrics object (pair_metrics_json): null where it lacks one.
nlohmann::json decomposed(const nlohmann::json& metrics);

// {all, masks: {name: ...}} of decomposed metrics, from comparison_metrics_json's {all, masks}.
nlohmann::json decomposed_all_and_masks(const nlohmann::json& m);

// a - b per metric, over all and per mask of a ({all, masks} of decomposed metrics; null where either is null).
nlohmann::json difference_all_and_masks(const nlohmann::json& a, const nlohmann::json& b);

} // namespace rt
