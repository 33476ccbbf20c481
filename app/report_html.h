// report.html: raster, truth and error map side by side with the metrics and timings. Self-contained: the
// images are embedded as data URIs, every string that comes from a scene is HTML-escaped.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// PNG files' bytes, embedded in the page.
struct ReportImages {
    std::string raster_png;
    std::string truth_png;
    std::string error_png;
    std::string legend_png;
    std::string ssim_png;  // "" when SSIM was not computed
    std::string flip_png;  // "" when FLIP was not computed
    struct AttributionMaps {
        std::string effect;
        std::string alone_png;  // error map of the truth with only `effect` approximated
        std::string exact_png;  // error map of the raster with only `effect` exact
    };
    std::vector<AttributionMaps> attribution;  // with run --attribute, in report["attribution"]'s order
};

std::string html_escape(const std::string& text);

// `report` is the object report_json() returns.
std::string report_html(const nlohmann::json& report, const ReportImages& images);

} // namespace rt
