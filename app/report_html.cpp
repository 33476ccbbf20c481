#include "app/report_html.h"

#include "app/report_prose.h"
#include "compare/metric_table.h"

#include <OpenImageIO/strutil.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace rt {

namespace {

std::string data_uri(const std::string& png) {
    return "data:image/png;base64," + OIIO::Strutil::base64_encode(png);
}

std::string figure(const std::string& title, const std::string& png, const std::string& id) {
    return fmt::format("<figure><img id=\"{}\" src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                       id, data_uri(png), title, title);
}

std::string number(const nlohmann::json& v) {
    if (v.is_null()) return "&infin;";
    if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
    return html_escape(v.dump());
}

// Every metric the comparison holds, in compare's metric table's order (compare/metric_table.h).
std::string metrics_table(const nlohmann::json& m) {
    std::string rows;
    for (const MetricInfo& info : metric_table())
        if (m.contains(info.key)) rows += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", info.key, number(m[info.key]));
    if (m.contains("max_at")) rows += fmt::format("<tr><th>max_at</th><td>{}</td></tr>\n", html_escape(m["max_at"].dump()));
    return "<table class=\"kv\">\n" + rows + "</table>\n";
}

// The spread cells of one time (time_stats, docs/report.md); blank cells when the report has none.
std::string spread_cells(const nlohmann::json* stats) {
    if (!stats) return "<td></td><td></td><td></td><td></td><td></td>";
    const nlohmann::json& s = *stats;
    std::string note = s.contains("note") ? html_escape(s["note"].get<std::string>()) : "";
    if (s.value("estimate", false)) note = "<strong>estimate</strong>: " + note.substr(note.find(':') + 1);
    return fmt::format("<td>{:.2f} .. {:.2f}</td><td>{:.2f} .. {:.2f}</td><td>{:.2f}</td><td>{}</td><td>{}</td>",
                       s["q1"].get<double>(), s["q3"].get<double>(), s["min"].get<double>(), s["max"].get<double>(),
                       s["cold"].get<double>(), s["samples"].size(), note);
}

const nlohmann::json* stats_of(const nlohmann::json& r, const std::string& pass) {
    if (!r.contains("time_stats")) return nullptr;
    const nlohmann::json& t = r["time_stats"];
    if (pass.empty()) return &t["total"];
    return t["passes"].contains(pass) ? &t["passes"][pass] : nullptr;
}

std::string timing_rows(const std::string& renderer, const nlohmann::json& r) {
    std::string rows;
    for (const auto& [pass, ms] : r["time_ms"]["passes"].items())
        rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.2f}</td>{}</tr>\n", renderer, html_escape(pass),
                            ms.get<double>(), spread_cells(stats_of(r, pass)));
    rows += fmt::format("<tr class=\"total\"><td>{}</td><td>total</td><td>{:.2f}</td>{}</tr>\n", renderer,
                        r["time_ms"]["total"].get<double>(), spread_cells(stats_of(r, "")));
    return rows;
}

// The timing table's caption: how many runs, and what the columns are.
std::string timing_caption(const nlohmann::json& renderers, const std::string& approximation) {
    const nlohmann::json& r = renderers[approximation];
    if (!r.contains("time_stats")) return "<p>One run per renderer.</p>\n";
    return fmt::format("<p>Each renderer ran once to warm up (<em>cold</em>), then {} timed times: <em>median</em>, "
                       "<em>q1 .. q3</em> (quartiles, {}) and <em>min .. max</em> are over the timed runs. Rows "
                       "marked <strong>estimate</strong> are shares of another pass's thread time, not measured "
                       "intervals.</p>\n",
                       r["time_stats"]["repeat"].get<int>(), html_escape(r["time_stats"]["quantiles"].get<std::string>()));
}

std::string counter_rows(const std::string& renderer, const nlohmann::json& r) {
    std::string rows;
    for (const auto& [name, value] : r["counters"].items())
        rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", renderer, html_escape(name), value.dump());
    return rows;
}

// One of the three main images, linked to its full-size file, with every mask's overlay stacked on it (hidden
// until its toggle is ticked).
std::string stacked_figure(const std::string& title, const std::string& png, const std::string& id,
                           const std::string& file, const ReportImages& images, const std::string& extra = "") {
    std::string overlays = extra;
    for (const ReportImages::Overlay& o : images.overlays)
        overlays += fmt::format("<img class=\"overlay\" data-mask=\"{0}\" src=\"{1}\" alt=\"mask {0}\" hidden>",
                                html_escape(o.mask), data_uri(o.png));
    return fmt::format("<figure><div class=\"stack\"><a href=\"{0}\" target=\"_blank\" title=\"open {0} full size\">"
                       "<img id=\"{1}\" src=\"{2}\" alt=\"{3}\"></a>{4}</div><figcaption>{3}</figcaption></figure>\n",
                       file, id, data_uri(png), title, overlays);
}

// A checkbox per mask that shows its overlay on the raster, truth and error images.
std::string mask_toggles(const ReportImages& images) {
    if (images.overlays.empty() && images.frusta_svg.empty()) return "";
    std::string out = "<p id=\"mask-toggles\">Show the truth's mask over the images: ";
    if (!images.frusta_svg.empty())
        out += "<label><input type=\"checkbox\" class=\"mask-toggle\" id=\"toggle-projector_frustum\" "
               "data-mask=\"projector_frustum\"> projector frustum (yellow, on the raster)</label> ";
    for (const ReportImages::Overlay& o : images.overlays)
        out += fmt::format("<label><input type=\"checkbox\" class=\"mask-toggle\" id=\"toggle-{0}\" data-mask=\"{0}\"> "
                           "<code>{0}</code></label> ", html_escape(o.mask));
    return out + "(cyan; click an image to open it full size).</p>\n";
}

// Tick labels under the colour bar: five evenly spaced values, linear or log10.
std::string legend_ticks(const nlohmann::json& heat) {
    const bool log = heat.value("scale", "linear") == "log";
    const double lo = heat.value("min", 0.0), hi = heat["max"].get<double>();
    std::string out = "<div class=\"ticks\">";
    for (int k = 0; k <= 4; ++k) {
        double v = log ? std::pow(10.0, std::log10(lo) + (std::log10(hi) - std::log10(lo)) * k / 4.0) : lo + (hi - lo) * k / 4.0;
        out += fmt::format("<span class=\"tick\" style=\"left:{}px\">{:.3g}</span>", 105 * k, v);
    }
    return out + "</div>";
}

std::string legend(const nlohmann::json& heat, const ReportImages& images) {
    const bool log = heat.value("scale", "linear") == "log";
    return fmt::format("<div class=\"legend\" id=\"legend\"><img src=\"{}\" alt=\"colour scale\">{}"
                       "<p>Error map: {} on a fixed {} scale from {:.4g} to {:.4g} ({}); larger errors saturate{}.</p></div>\n",
                       data_uri(images.legend_png), legend_ticks(heat), html_escape(heat["map"].get<std::string>()),
                       log ? "log10" : "linear", heat.value("min", 0.0), heat["max"].get<double>(),
                       html_escape(heat["quantity"].get<std::string>()),
                       log ? ", smaller ones take the first colour" : " (<code>--heatmap-scale log</code> spreads 1e-4 .. 1)");
}

// Pixel counts per error bin, all pixels and each mask, as bars of each row's share.
std::string histogram_section(const nlohmann::json& h) {
    const nlohmann::json& e = h["edges"];
    std::string head = "<tr><th>pixels of</th>";
    for (std::size_t b = 0; b + 1 < e.size(); ++b)
        head += fmt::format("<th>{} .. {}</th>", e[b].dump(), e[b + 1].is_null() ? "&infin;" : e[b + 1].dump());
    auto row = [&](const std::string& name, const nlohmann::json& counts) {
        double total = 0.0;
        for (const auto& n : counts) total += n.get<double>();
        std::string r = "<tr><td>" + html_escape(name) + "</td>";
        for (const auto& n : counts)
            r += fmt::format("<td><span class=\"bar\" style=\"width:{:.0f}px\"></span> {}</td>",
                             total > 0 ? 60.0 * n.get<double>() / total : 0.0, n.dump());
        return r + "</tr>\n";
    };
    std::string rows = row("all", h["all"]);
    for (const auto& [name, counts] : h["masks"].items()) rows += row("mask " + name, counts);
    return "<h2>Error histogram per mask</h2>\n<p>Pixels by their error (max over R, G, B of |truth - raster|, "
           "linear), bins by decade.</p>\n<table id=\"histogram\">" + head + "</tr>\n" + rows + "</table>\n";
}

std::string product_figures(const std::vector<ReportImages::Product>& products, const char* id_prefix) {
    std::string out;
    for (const ReportImages::Product& p : products)
        out += fmt::format("<figure class=\"product\"><a href=\"{0}\" target=\"_blank\"><img id=\"{1}{0}\" src=\"{2}\" "
                           "alt=\"{0}\"></a><figcaption>{3}</figcaption></figure>\n",
                           p.file, id_prefix, data_uri(p.png), p.caption);
    return out;
}

// The intermediate products: shadow maps (15.5.2) and reflection cube maps (15.5.1).
std::string products_section(const ReportImages& images) {
    if (images.shadow_maps.empty() && images.reflection_maps.empty() && images.slides.empty()) return "";
    std::string out = "<h2 id=\"products\">What the techniques computed</h2>\n";
    const char* cross = "A cube's six faces are laid out as a cross: +y above; -x, +z, +x, -z across; -y below.";
    if (!images.shadow_maps.empty())
        out += fmt::format("<h3>Shadow maps as the light saw them (15.5.2, Figure 15.11 left)</h3>\n<p>Linear depth along "
                           "the light's view axis as grey, nearest light grey. {}</p>\n", cross) +
               product_figures(images.shadow_maps, "img-") +
               fmt::format("<div class=\"legend\"><img id=\"depth-legend\" src=\"{}\" alt=\"depth scale\"><span>near</span>"
                           "<span>far</span></div>\n", data_uri(images.depth_legend_png));
    if (!images.reflection_maps.empty())
        out += fmt::format("<h3>Reflection cube maps (15.5.1, Figure 15.7)</h3>\n<p>Each mirror's map, rendered from its "
                           "probe (the centre of the mirror's bounds, or <code>reflection.probe</code>) without the mirror. {}</p>\n",
                           cross) +
               product_figures(images.reflection_maps, "img-");
    if (!images.slides.empty())
        out += "<h3>Projector slides (15.4, Figure 15.4)</h3>\n<p>The image each projector throws (its frustum: the "
               "<em>projector frustum</em> toggle above).</p>\n" + product_figures(images.slides, "img-");
    return out;
}

// The raster image with a button (and hover) that swaps it in place for the truth, to flip between the two.
std::string flip_control(const ReportImages& images) {
    return fmt::format(
        "<figure><img id=\"flip\" src=\"{0}\" data-raster=\"{0}\" data-truth=\"{1}\" alt=\"raster / truth\">"
        "<figcaption><button id=\"flip-button\" type=\"button\">show truth</button> "
        "<span id=\"flip-label\">raster</span> (or hover the image)</figcaption></figure>\n",
        data_uri(images.raster_png), data_uri(images.truth_png));
}

const char* flip_script() {
    return R"(<script>
window.addEventListener('error', function () { document.title = 'rastertruth: script error'; });
(function () {
  var img = document.getElementById('flip'), button = document.getElementById('flip-button');
  var label = document.getElementById('flip-label'), showingTruth = false;
  function show(truth) {
    showingTruth = truth;
    img.src = truth ? img.dataset.truth : img.dataset.raster;
    label.textContent = truth ? 'truth' : 'raster';
    button.textContent = truth ? 'show raster' : 'show truth';
  }
  button.addEventListener('click', function () { show(!showingTruth); });
  var toggles = document.querySelectorAll('.mask-toggle');
  toggles.forEach(function (box) {
    box.addEventListener('change', function () {
      document.querySelectorAll('.overlay[data-mask="' + box.dataset.mask + '"]').forEach(function (o) {
        o.hidden = !box.checked;
        if (o.tagName.toLowerCase() === 'svg') o.style.display = box.checked ? '' : 'none';
      });
      document.body.dataset.masks = Array.prototype.filter.call(toggles, function (b) { return b.checked; })
        .map(function (b) { return b.dataset.mask; }).join(' ');
    });
  });
  // #show=mask1,mask2 ticks those toggles as a click would (for links and tests).
  var shown = /show=([^&]*)/.exec(location.hash);
  if (shown) shown[1].split(',').forEach(function (m) { var b = document.getElementById('toggle-' + m); if (b) b.click(); });
  img.addEventListener('mouseenter', function () { show(true); });
  img.addEventListener('mouseleave', function () { show(false); });
  window.addEventListener('load', function () {
    var images = document.images, ok = images.length > 0;
    for (var i = 0; i < images.length; ++i) ok = ok && images[i].complete && images[i].naturalWidth > 0;
    var status = document.getElementById('report-status');
    status.textContent = ok ? 'images-ok ' + images.length : 'images-broken';
    if (document.title.indexOf('script error') < 0) document.title = ok ? 'rastertruth: report ok' : 'rastertruth: images broken';
  });
})();
</script>
)";
}

std::string maps_section(const ReportImages& images) {
    std::string out;
    if (!images.ssim_png.empty()) out += figure("SSIM map (grey = 1 - SSIM, black: identical)", images.ssim_png, "ssim");
    if (!images.flip_png.empty()) out += figure("LDR-FLIP map (magma, 0 .. 1)", images.flip_png, "flipmap");
    if (out.empty()) return "";
    return "<h2>Perceptual maps</h2>\n" + out +
           "<p>SSIM and LDR-FLIP are computed on the images clamped to [0, 1] and sRGB-encoded, as they are defined; "
           "the other metrics on the linear, unclamped values.</p>\n";
}

// One row per mask (and "all"), one column per metric of the table's per-mask columns.
std::string mask_table(const nlohmann::json& metrics) {
    static const std::vector<std::string> keys = metric_keys(&MetricInfo::per_mask);
    std::string head = "<tr><th>pixels of</th>", rows;
    for (const std::string& k : keys) head += fmt::format("<th>{}</th>", k);
    auto row = [&](const std::string& name, const nlohmann::json& m) {
        std::string r = "<tr><td>" + html_escape(name) + "</td>";
        for (const std::string& k : keys) r += "<td>" + (m.contains(k) ? number(m[k]) : std::string("-")) + "</td>";
        return r + "</tr>\n";
    };
    rows += row("all", metrics["all"]);
    if (metrics.contains("masks"))
        for (const auto& [name, m] : metrics["masks"].items()) rows += row("mask " + name, m);
    return "<table class=\"masks\">\n" + head + "</tr>\n" + rows + "</table>\n";
}

std::string effects_section(const nlohmann::json& report) {
    if (report["effects"].empty())
        return "<p>The scene calls for none of chapter 15's effects: only chapter 14's shading is compared.</p>\n";
    std::string out;
    for (const EffectParagraph& p : effect_paragraphs(report)) out += p.html;
    return out;
}

// The error budget of run --attribute (app/attribution.h): one row per attributed effect with its error alone
// and what making it exact removes, as MSE (which adds up) with a bar of its share of the total, the RMSE, the
// variants' times, then the remainder, in MSE only (a difference of RMSEs is no part of anything, and can be
// negative); and each effect's two error maps.
std::string attribution_section(const nlohmann::json& a, const ReportImages& images) {
    const double total = a["total"]["all"]["mse"].get<double>();
    auto bar = [&](const nlohmann::json& mse) {
        if (!mse.is_number() || !(total > 0.0)) return std::string("-");
        double share = std::clamp(mse.get<double>() / total, 0.0, 1.0);
        return fmt::format("<span class=\"bar\" style=\"width:{:.0f}px\"></span> {:.1f}%", 200.0 * share, 100.0 * share);
    };
    std::string rows;
    for (const ReportImages::AttributionMaps& maps : images.attribution) {
        const nlohmann::json& e = a[maps.effect];
        const nlohmann::json& alone = e["alone_decomposed"]["all"];
        const nlohmann::json& removed = e["removed_by_exact"]["all"];
        rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                            html_escape(maps.effect), number(alone["mse"]), bar(alone["mse"]), number(alone["rmse"]),
                            number(removed["mse"]), bar(removed["mse"]), number(e["time_ms"]["alone"]),
                            number(e["time_ms"]["with_exact"]));
    }
    const nlohmann::json& rest = a["remainder"]["all"];
    rows += fmt::format("<tr><td>remainder</td><td>{}</td><td>{}</td><td>-</td><td colspan=\"4\">interactions, and "
                        "effects without variants{}</td></tr>\n",
                        number(rest["mse"]), bar(rest["mse"]),
                        a["not_attributed"].empty() ? std::string()
                                                    : ": " + html_escape(fmt::format("{}", fmt::join(a["not_attributed"].get<std::vector<std::string>>(), ", "))));
    std::string out = "<h2>Error budget (run --attribute)</h2>\n<p>Each effect alone approximated (the truth with only "
                      "it approximated) and each effect alone made exact (the raster with only it exact), against the "
                      "truth. Shares are of the total MSE, " + number(a["total"]["all"]["mse"]) + ".</p>\n"
                      "<table id=\"attribution\"><tr><th>effect</th><th>MSE alone</th><th>share</th><th>RMSE alone</th>"
                      "<th>MSE removed by exact</th><th>share</th><th>ms alone</th><th>ms exact</th></tr>\n" + rows + "</table>\n";
    for (const ReportImages::AttributionMaps& maps : images.attribution)
        out += figure(html_escape(maps.effect) + " alone approximated: error", maps.alone_png, "attribution-" + html_escape(maps.effect) + "-alone") +
               figure(html_escape(maps.effect) + " alone exact: error", maps.exact_png, "attribution-" + html_escape(maps.effect) + "-exact");
    return out;
}

// The two references (app/reference.h): the supersampled reference and the raster's error against it, and per
// mask the technique error (against the centre truth), the total error (against the reference) and what aliasing
// adds, in RMSE and FLIP.
std::string reference_section(const nlohmann::json& report, const ReportImages& images) {
    const nlohmann::json& ref = report["reference"];
    const nlohmann::json &technique = report["metrics"], &total = report["total_error"], &aliasing = report["aliasing"];
    auto cell = [](const nlohmann::json& m, const char* key) {
        return "<td>" + (m.contains(key) && m[key].is_number() ? number(m[key]) : std::string("-")) + "</td>";
    };
    auto row = [&](const std::string& name, const nlohmann::json& t, const nlohmann::json& a, const nlohmann::json& d) {
        return "<tr><td>" + html_escape(name) + "</td>" + cell(t, "rmse") + cell(a, "rmse") + cell(d, "rmse") +
               cell(t, "flip_mean") + cell(a, "flip_mean") + cell(d, "flip_mean") + "</tr>\n";
    };
    std::string rows = row("all", technique["all"], total["all"], aliasing["all"]);
    for (const auto& [name, m] : total["masks"].items())
        rows += row("mask " + name, technique["masks"][name], m, aliasing["masks"][name]);
    std::string out = fmt::format(
        "<h2>Two references: technique error and total error</h2>\n<p>The technique error is the raster's against "
        "the pixel-centre truth, which samples each pixel once as the raster does; the total error is against the "
        "anti-aliased reference, {} samples per pixel under a {} filter of radius {:g} pixels. The difference is what "
        "one sample per pixel costs: aliasing at edges, on minified textures and in shadow and mirror boundaries. It "
        "is negative where the raster's own filtering (mip-mapped lookups) comes closer to the anti-aliased "
        "reference than the centre truth, which aliases too. Masks are the centre truth's.</p>\n",
        ref["samples_per_pixel"].get<int>(), html_escape(ref["pixel_filter"].get<std::string>()),
        ref["pixel_filter_radius"].get<double>());
    out += figure("anti-aliased reference", images.reference_png, "reference") +
           figure("error |reference - raster|", images.error_total_png, "error-total");
    return out + "<table id=\"references\"><tr><th>pixels of</th><th>RMSE technique</th><th>RMSE total</th>"
                 "<th>total - technique</th><th>FLIP technique</th><th>FLIP total</th><th>total - technique</th></tr>\n" +
           rows + "</table>\n";
}

// m[key], or null (shown as "-" by value_or_dash) when absent.
nlohmann::json field(const nlohmann::json& m, const char* key) { return m.contains(key) ? m[key] : nlohmann::json(); }
std::string value_or_dash(const nlohmann::json& m, const char* key) { return m.contains(key) ? number(m[key]) : "-"; }

// Masks of parity.gl_vs_raster, largest RMSE first, as rows; the whole image first.
std::string parity_rows(const nlohmann::json& parity) {
    auto row = [](const std::string& name, const nlohmann::json& m) {
        return fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                           html_escape(name), value_or_dash(m, "pixels"), value_or_dash(m, "rmse"),
                           value_or_dash(m, "max"), value_or_dash(m, "percent_over"), value_or_dash(m, "ssim"));
    };
    std::vector<std::pair<double, std::string>> order;
    if (parity.contains("masks"))
        for (const auto& [name, m] : parity["masks"].items())
            order.push_back({field(m, "rmse").is_number() ? m["rmse"].get<double>() : 0.0, name});
    std::sort(order.rbegin(), order.rend());
    std::string rows = row("all", parity["all"]);
    for (const auto& [rmse, name] : order) rows += row("mask " + name, parity["masks"][name]);
    return rows;
}

// The mask where gl and raster parted most (largest RMSE), or "" when the report has no masks.
std::string largest_parity_mask(const nlohmann::json& parity) {
    std::string best;
    double most = -1.0;
    if (parity.contains("masks"))
        for (const auto& [name, m] : parity["masks"].items())
            if (field(m, "rmse").is_number() && m["rmse"].get<double>() > most) most = m["rmse"].get<double>(), best = name;
    return best;
}

std::string parity_sentence(const nlohmann::json& parity) {
    std::string out = fmt::format(
        "<p>The gl renderer runs the same techniques as GLSL on a real OpenGL driver. A GPU's filtering and "
        "rasterization rules may differ from ours: its fill rule and clipping, the derivatives and level-of-detail "
        "approximation it picks mip levels with (llvmpipe approximates the LOD per 2x2 quad), its fixed-point texel "
        "addressing and its depth comparison. On this scene gl and our raster differ by RMSE {} over all pixels "
        "(largest difference {}, {}% of pixels over the threshold)",
        value_or_dash(parity["all"], "rmse"), value_or_dash(parity["all"], "max"),
        value_or_dash(parity["all"], "percent_over"));
    std::string mask = largest_parity_mask(parity);
    if (!mask.empty())
        out += fmt::format("; most in the <code>{}</code> mask (RMSE {})", html_escape(mask),
                           value_or_dash(parity["masks"][mask], "rmse"));
    return out + ". The table lists every mask, reference: our raster.</p>\n";
}

std::string glsl_listings(const std::vector<TechniqueGlsl>& glsl) {
    std::string out;
    for (const TechniqueGlsl& t : glsl)
        out += fmt::format("<details class=\"glsl\" data-effect=\"{0}\"><summary>{0}: <code>{1}</code></summary><pre>{2}</pre>"
                           "</details>\n",
                           html_escape(t.effect), html_escape(t.file), html_escape(t.source));
    return out.empty() ? "<p>The plan calls for none of chapter 15's techniques: only chapter 14's shading ran.</p>\n" : out;
}

std::string context_text(const nlohmann::json& gl) {
    if (!gl.contains("context")) return "";
    const nlohmann::json& c = gl["context"];
    return fmt::format(" on {} ({}, EGL {})", html_escape(c.value("GL_RENDERER", "")), html_escape(c.value("GL_VERSION", "")),
                       html_escape(c.value("device", "")));
}

// The gl renderer's section: image, error map, GLSL of the plan's techniques, parity with our raster.
std::string gl_section(const nlohmann::json& report, const ReportImages& images, const std::vector<TechniqueGlsl>& glsl) {
    std::string out = "<section id=\"gl-section\">\n<h2>The gl renderer" + context_text(report["renderers"]["gl"]) + "</h2>\n";
    out += figure("gl (OpenGL approximation)", images.gl_png, "gl");
    out += figure("error |truth - gl| (same scale)", images.gl_error_png, "gl-error");
    out += "<h3>Metrics against the truth</h3>\n" + mask_table(report["metrics"]["gl"]);
    const nlohmann::json& parity = report["parity"]["gl_vs_raster"];
    out += "<h3>Where gl and our raster differ</h3>\n" + parity_sentence(parity);
    out += "<table id=\"gl-parity\"><tr><th>pixels of</th><th>pixels</th><th>rmse</th><th>max</th><th>percent_over</th>"
           "<th>ssim</th></tr>\n" + parity_rows(parity) + "</table>\n";
    out += "<h3>GLSL of each technique in the plan</h3>\n" + glsl_listings(glsl);
    return out + "</section>\n";
}

bool has_gl(const nlohmann::json& report) {
    return report.contains("metrics") && report["metrics"].contains("gl") && report.contains("renderers") &&
           report["renderers"].contains("gl");
}

const char* style() {
    return R"(body{font-family:sans-serif;margin:1.5em;max-width:1400px;color:#222}
figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}
figure img{max-width:420px;width:100%;image-rendering:pixelated;border:1px solid #ccc}
figcaption{text-align:center;font-size:90%}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ddd;padding:2px 8px;text-align:left}
tr.total td{font-weight:bold}.legend img{width:420px;height:16px;display:block}
.legend span{display:inline-block;width:210px}.legend span+span{text-align:right}
code,pre{background:#f4f4f4}pre{padding:0.5em;overflow:auto;max-height:20em}
.bar{display:inline-block;height:0.8em;background:#c0392b;vertical-align:middle}
.stack{position:relative;display:block;width:420px;max-width:100%}.stack img{width:100%;display:block}
.stack svg.overlay{position:absolute;left:0;top:0;width:100%;height:100%;pointer-events:none}
.stack img.overlay{position:absolute;left:0;top:0;border-color:transparent;pointer-events:none;
mix-blend-mode:screen;opacity:0.8}.stack img.overlay[hidden]{display:none}.ticks{position:relative;height:1.2em;width:440px;font-size:80%}
.legend span.tick{position:absolute;width:auto;transform:translateX(-50%)}.legend span.tick:first-child{transform:none}.legend span.tick:last-child{transform:translateX(-100%)}
figure.product img{max-width:640px})";
}

} // namespace

std::string html_escape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += ch;
        }
    }
    return out;
}

std::string report_html(const nlohmann::json& report, const ReportImages& images,
                        const std::vector<TechniqueGlsl>& glsl) {
    const bool gl = has_gl(report);
    const bool has_reference = report["renderers"].contains("reference");
    // The renderer compared with the truth: raster, or gl under `check --renderer gl` (app/gl_run.h).
    const std::string approximation = report.value("approximation", std::string("raster"));
    const std::string scene = html_escape(report["scene"].get<std::string>());
    const nlohmann::json& heat = report["heatmap"];
    std::string html = fmt::format("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                                   "<title>rastertruth: {}</title><style>{}</style></head><body>\n",
                                   scene, style());
    html += fmt::format("<h1>rastertruth: {}</h1>\n<p>{} x {} pixels, {} triangles. Reference: the ray-traced truth.</p>\n",
                        scene, report["width"].get<int>(), report["height"].get<int>(), report["triangles"].dump());
    html += "<div id=\"report-status\" hidden>loading</div>\n";
    html += mask_toggles(images);
    html += stacked_figure(approximation + " (approximation)", images.raster_png, "raster", "raster.png", images, images.frusta_svg);
    html += stacked_figure("truth (ray traced)", images.truth_png, "truth", "truth.png", images);
    html += stacked_figure("error |truth - raster|", images.error_png, "error", "error.png", images);
    html += legend(heat, images);
    html += "<h2>Flip between raster and truth</h2>\n" + flip_control(images);
    html += products_section(images);
    html += maps_section(images);
    html += "<h2>Effects in the plan</h2>\n" + effects_section(report);
    html += "<h2>Metrics (all pixels, R, G, B)</h2>\n" + metrics_table(report["metrics"]["all"]);
    html += "<h2>Metrics per effect mask</h2>\n" + mask_table(report["metrics"]);
    if (report.contains("error_histogram")) html += histogram_section(report["error_histogram"]);
    if (report.contains("total_error")) html += reference_section(report, images);
    if (report.contains("attribution")) html += attribution_section(report["attribution"], images);
    if (gl) html += gl_section(report, images, glsl);
    if (report.contains("check")) html += "<h2>Thresholds</h2>\n<pre>" + html_escape(report["check"].dump(2)) + "</pre>\n";
    html += "<h2>Timings (ms)</h2>\n" + timing_caption(report["renderers"], approximation) +
            "<table><tr><th>renderer</th><th>pass</th><th>median</th><th>q1 .. q3</th><th>min .. max</th><th>cold</th>"
            "<th>runs</th><th>note</th></tr>\n" +
            timing_rows(approximation, report["renderers"][approximation]) + timing_rows("truth", report["renderers"]["truth"]) +
            (has_reference ? timing_rows("reference", report["renderers"]["reference"]) : "") +
            (gl ? timing_rows("gl", report["renderers"]["gl"]) : "") + "</table>\n";
    html += "<h2>Counters</h2>\n<table><tr><th>renderer</th><th>counter</th><th>value</th></tr>\n" +
            counter_rows(approximation, report["renderers"][approximation]) + counter_rows("truth", report["renderers"]["truth"]) +
            (has_reference ? counter_rows("reference", report["renderers"]["reference"]) : "") +
            (gl ? counter_rows("gl", report["renderers"]["gl"]) : "") + "</table>\n";
    html += "<h2>Reproducibility</h2>\n<pre>" + html_escape(report["reproducibility"].dump(2)) + "</pre>\n";
    html += "<details><summary>Resolved parameters</summary><pre>" + html_escape(report["parameters"].dump(2)) +
            "</pre></details>\n" + flip_script() + "</body></html>\n";
    return html;
}

} // namespace rt
