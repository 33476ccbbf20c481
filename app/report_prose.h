// The report's explanation of each effect of the run's plan: what chapter 15 says the technique computes (with
// its section and figures), where this tool departs from the chapter's text, and what this run's numbers show.
// One explainer per row of the effect table (core/effects.h), so a paragraph exists exactly for the effects in
// the plan; parts that depend on the run (a mirror that saw only the environment ran no 15.5.1 pass) are chosen
// from report.json's counters, parameters and metrics, and every number quoted is this run's.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

struct EffectParagraph {
    std::string effect;  // the effect table's name
    std::string html;    // <p class="effect" data-effect="name">...</p>
};

// `report` is report_json()'s object; one paragraph per name in report["effects"], in the table's order.
std::vector<EffectParagraph> effect_paragraphs(const nlohmann::json& report);

} // namespace rt
