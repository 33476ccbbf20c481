#include "app/figure_gallery.h"

#include "app/comparison.h"
#include "app/report_html.h"
#include "app/report_json.h"
#include "app/report_prose.h"
#include "app/run_outputs.h"
#include "app/scene_library.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/scene_load.h"

#include <fmt/format.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace rt {

namespace {

const char* page_style() {
    return "body{font-family:sans-serif;margin:1.5em;max-width:1400px;color:#222}"
           "figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}"
           "figure img{width:320px;image-rendering:pixelated;border:1px solid #ccc}"
           "figcaption{text-align:center;font-size:90%}table{border-collapse:collapse}"
           "td,th{border:1px solid #ddd;padding:2px 8px;text-align:left}code{background:#f4f4f4}"
           ".thumb img{width:160px}";
}

std::string page_head(const std::string& title) {
    return fmt::format("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>"
                       "<style>{}</style></head><body>\n",
                       html_escape(title), page_style());
}

// What one figure's run left for its page: the report, or why there is none.
struct FigureRun {
    nlohmann::json report;  // null when the scene could not be rendered
    std::string problem;    // the error message then
    double seconds = 0.0;
};

std::vector<Override> figure_overrides(const FigureSpec& f, const GalleryOptions& o) {
    std::vector<Override> out;
    for (const std::string& s : f.sets) out.push_back(parse_override(s));
    out.push_back({"camera.width", std::to_string(o.width)});
    out.push_back({"camera.height", std::to_string(o.height)});
    return out;
}

// Renders one figure into DIR/<page>/ (a full run's outputs) and returns its report.
FigureRun run_figure(const FigureSpec& f, const GalleryOptions& o) {
    FigureRun run;
    const auto start = std::chrono::steady_clock::now();
    try {
        Scene scene = load_scene(resolve_scene(f.scene), figure_overrides(f, o));
        Comparison c = run_comparison(scene);
        run.report = report_json(scene, c, RunInfo{f.sets, 0});
        write_run_outputs((fs::path(o.out_dir) / f.page).string(), c, run.report, {.scene = &scene});
    } catch (const InputError& e) {
        run.report = nullptr;
        run.problem = e.what();
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

std::string image(const FigureSpec& f, const char* file, const char* title) {
    return fmt::format("<figure><a href=\"{0}/{1}\"><img src=\"{0}/{1}\" alt=\"{2}\"></a><figcaption>{2}</figcaption>"
                       "</figure>\n",
                       f.page, file, title);
}

// The run's RMSE over all pixels and each mask, as a small table.
std::string numbers(const nlohmann::json& report) {
    const nlohmann::json& m = report["metrics"];
    auto row = [](const std::string& name, const nlohmann::json& v) {
        return fmt::format("<tr><td>{}</td><td>{}</td><td>{:.4g}</td></tr>\n", html_escape(name), v["pixels"].dump(),
                           v["rmse"].get<double>());
    };
    std::string rows = row("all pixels", m["all"]);
    for (const auto& [name, v] : m["masks"].items()) rows += row("mask " + name, v);
    return "<table><tr><th>pixels of</th><th>pixels</th><th>RMSE (linear RGB, against the truth)</th></tr>\n" + rows +
           "</table>\n";
}

std::string figure_body(const FigureSpec& f, const FigureRun& run) {
    if (run.report.is_null())
        return "<p><strong>Not rendered:</strong> " + html_escape(run.problem) + "</p>\n";
    const nlohmann::json& r = run.report;
    std::string out = image(f, "raster.png", "raster (the chapter's approximation)") +
                      image(f, "truth.png", "truth (ray traced)") + image(f, "error.png", "error |truth - raster|");
    out += fmt::format("<p><img src=\"{}/error_legend.png\" alt=\"error scale\" style=\"width:320px;height:12px\"> error "
                       "0 .. {:.3g} ({}), a fixed scale.</p>\n",
                       f.page, r["heatmap"]["max"].get<double>(), html_escape(r["heatmap"]["map"].get<std::string>()));
    out += fmt::format("<h2>This run's numbers</h2>\n<p>Scene <code>{}</code>{} at {} x {} pixels, rendered in {:.1f} s.</p>\n",
                       html_escape(f.scene), f.sets.empty() ? "" : " with <code>--set " + html_escape(fmt::format("{}", fmt::join(f.sets, " --set "))) + "</code>",
                       r["width"].get<int>(), r["height"].get<int>(), run.seconds);
    out += numbers(r) + "<h2>What the numbers show</h2>\n";
    for (const EffectParagraph& p : effect_paragraphs(r)) out += p.html;
    return out + fmt::format("<p>The whole report, with the techniques' intermediate products: "
                             "<a href=\"{0}/report.html\">{0}/report.html</a>.</p>\n",
                             f.page);
}

void write_figure_page(const GalleryOptions& o, const FigureSpec& f, const FigureRun& run) {
    std::string html = page_head("Figure " + f.figure) +
                       fmt::format("<p><a href=\"index.html\">All figures</a></p>\n<h1>Figure {}</h1>\n<p>{}</p>\n",
                                   f.figure, f.caption) +
                       figure_body(f, run) + "</body></html>\n";
    write_file_atomic((fs::path(o.out_dir) / (f.page + ".html")).string(), html);
}

std::string index_entry(const FigureSpec& f, const FigureRun& run) {
    std::string thumb = run.report.is_null()
                            ? "(not rendered)"
                            : fmt::format("<img src=\"{}/raster.png\" alt=\"raster\"> <img src=\"{}/truth.png\" alt=\"truth\">",
                                          f.page, f.page);
    return fmt::format("<tr><td><a href=\"{0}.html\">Figure {1}</a></td><td class=\"thumb\">{2}</td><td>{3}</td></tr>\n",
                       f.page, f.figure, thumb, f.caption);
}

} // namespace

std::string write_gallery(const GalleryOptions& o) {
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (ec || !fs::is_directory(o.out_dir)) throw InputError(o.out_dir, "", "cannot create the output folder");
    std::string rows;
    double total = 0.0;
    for (const FigureSpec& f : figure_specs()) {
        FigureRun run = run_figure(f, o);
        total += run.seconds;
        fmt::print("figure {}: {} ({:.1f} s){}\n", f.figure, f.scene, run.seconds, run.problem.empty() ? "" : ": " + run.problem);
        write_figure_page(o, f, run);
        rows += index_entry(f, run);
    }
    std::string html = page_head("rastertruth: chapter 15's figures") +
                       fmt::format("<h1>Chapter 15's figures, rendered twice</h1>\n<p>Each figure of Gortler's chapter 15 "
                                   "that shows a technique, reproduced by a scene: the rasterizer's approximation beside "
                                   "the ray-traced truth, {} x {} pixels, {:.1f} s in all. Figure 15.5 (a photograph, a "
                                   "model and a projector-mapped render of a building) uses 15.4's technique and has no "
                                   "page of its own.</p>\n<table><tr><th>figure</th><th>raster, truth</th><th>what it "
                                   "shows</th></tr>\n",
                                   o.width, o.height, total) +
                       rows + "</table>\n</body></html>\n";
    const std::string index = (fs::path(o.out_dir) / "index.html").string();
    write_file_atomic(index, html);
    return index;
}

const std::vector<FigureSpec>& figure_specs() {
    static const std::vector<FigureSpec> specs = {
        {"15.1", "fig15_1", "fig15_1_basic_texturing", {},
         "Texture coordinates given at each vertex are interpolated across the triangles, and each pixel shows the "
         "texel they point at. Here a checkered box, sphere and ground plane: interpolated varyings and mipmaps in "
         "the raster, the texture at the exact hit in the truth."},
        {"15.2", "fig15_2", "fig15_2_normal_mapping", {},
         "A coarse surface shaded with normals read from a high-resolution map looks as detailed as the fine "
         "geometry. Here a bumpy height field: one flat quad with the baked normal map in the raster, the fine "
         "displaced surface in the truth."},
        {"15.3", "fig15_3", "fig15_3_environment_mirror", {},
         "A mirrored object looks its surroundings up in a cube map along the reflected view vector. Here a "
         "mirrored sphere alone in an environment map: the lookup in the raster, the reflected ray in the truth."},
        {"15.4", "fig15_4", "fig15_4_projector", {},
         "A projector throws a checkerboard slide onto a cube's front and top faces. Here the same: the projector's "
         "matrix interpolated as a vec4 and divided per fragment in the raster, the exact mapping in the truth."},
        {"15.6", "fig15_6", "fig15_4_projector_occluded", {},
         "A point the eye sees is mapped to a point of the projector's image, whatever lies between. Here a ball "
         "stands between the projector and a wall: the raster projects through it, the truth's visibility ray "
         "leaves its shadow dark."},
        {"15.7", "fig15_7", "fig15_7_reflection_mapping", {},
         "The ground and a cube are rendered into a cube map from the centre of a mirrored sphere, which then uses "
         "it as its environment. Here the cube stands away from the sphere."},
        {"15.8", "fig15_8", "fig15_8_moved_cube", {},
         "The cube is moved next to the sphere and the cube map rendered again. The map is right only for the "
         "sphere's centre, so what is near the sphere shows in the wrong place on it."},
        {"15.9", "fig15_9", "fig15_8_moved_cube",
         {"reflection.mode=box_projected", "reflection.proxy_min=[-20,0,-20]", "reflection.proxy_max=[20,20,20]"},
         "A mirror's true reflected rays start at every point of it, not at one centre. Here 15.8's scene with the "
         "reflected ray intersected with a box whose floor is the ground (not in the chapter): the ground's "
         "reflection comes much nearer the truth, the cube's, inside the box, stays wrong (compare the mirror's "
         "error split with 15.8's)."},
        {"15.10", "fig15_10", "fig15_11_shadow_mapping",
         {"lights.0.shadow.bias=0", "lights.0.shadow.slope_bias=0", "lights.0.shadow.normal_offset=0"},
         "Each point the eye sees is lit when its depth from the light agrees with the depth the light stored, "
         "within a small tolerance. Here the tolerance is zero: lit surfaces shadow themselves (acne; compare the whole image's error "
         "with 15.11's)."},
        {"15.11", "fig15_11", "fig15_11_shadow_mapping", {},
         "The scene is rendered from the light into a depth map, which the second pass uses to decide what is "
         "lit. Here a point light's six depth maps (in the full report) and the shadows of a box, a sphere, a "
         "pillar and a plank."},
    };
    return specs;
}

} // namespace rt
