// report.html: raster, truth and error map side by side with the metrics and timings, and, when the run had
// the gl renderer (report.json's metrics.gl), its image, error map, each planned technique's GLSL and where
// it parted from our raster (parity.gl_vs_raster). Self-contained: the images are embedded as data URIs, every
// string that comes from a scene or a shader is HTML-escaped.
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
    std::string gl_png;        // "" when gl did not run
    std::string gl_error_png;  // |truth - gl| on the run's heat-map scale
    struct AttributionMaps {
        std::string effect;
        std::string alone_png;  // error map of the truth with only `effect` approximated
        std::string exact_png;  // error map of the raster with only `effect` exact
    };
    std::vector<AttributionMaps> attribution;  // with run --attribute, in report["attribution"]'s order
    // What a technique computed (app/report_products.h), each written as DIR/<file>.
    struct Product {
        std::string file;     // e.g. shadow_map_0_lamp.png
        std::string caption;  // HTML
        std::string png;
    };
    std::vector<Product> shadow_maps;      // depth as grey, a point light's six faces as a cross
    std::vector<Product> reflection_maps;  // each mirror's six faces as a cross
    std::string depth_legend_png;          // the grey ramp of the shadow maps; "" without shadow maps
    struct Overlay {
        std::string mask;
        std::string png;  // the mask in colour on black, shown with mix-blend-mode: screen
    };
    std::vector<Overlay> overlays;  // one per truth mask, in mask_names() order
    std::vector<Product> slides;    // each projector's image (15.4)
    std::string frusta_svg;         // the projectors' frusta over the raster image (app/report_products.h); ""
    std::string reference_png;      // the supersampled reference (app/reference.h); "" without one
    std::string error_total_png;    // |reference - raster| on the run's heat-map scale; "" without one
};

// One technique's GLSL as the gl renderer compiled it in (gl/shader_source.h technique_shaders).
struct TechniqueGlsl {
    std::string effect;  // EffectPlan name
    std::string file;    // e.g. shadow_15_5_2.glsl
    std::string source;
};

std::string html_escape(const std::string& text);

// `report` is the object report_json() returns.
// `glsl`: the techniques of the plan that gl ran (shown only when the report has metrics.gl).
std::string report_html(const nlohmann::json& report, const ReportImages& images,
                        const std::vector<TechniqueGlsl>& glsl = {});

} // namespace rt
