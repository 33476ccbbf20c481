#include "app/run_outputs.h"

#include "app/output_lock.h"
#include "app/report_html.h"
#include "app/report_products.h"
#include "compare/heatmap.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/image_io.h"
#include "gl/shader_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace rt {

namespace {

void make_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string(), "", "cannot create the output folder: " + ec.message());
    if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "", "cannot create the output folder: not a folder");
}

// Writes `image` as DIR/name (sRGB PNG) and returns the file's bytes, for embedding in report.html.
std::string png(const fs::path& dir, const std::string& name, const Image& image) {
    const std::string path = (dir / name).string();
    write_image(path, image);
    return read_file(path, name);
}

bool is_shadow_map(const std::string& name) { return name.rfind("shadow_map_", 0) == 0; }

bool has_shadow_maps(const Comparison& c) {
    for (const auto& [name, image] : c.raster.side_images)
        if (is_shadow_map(name)) return true;
    return false;
}

// The truth's masks, in mask_names() order.
std::vector<std::string> overlay_masks(const Comparison& c) {
    std::vector<std::string> out;
    for (const std::string& m : mask_names())
        if (c.truth.image.aovs.count(m)) out.push_back(m);
    return out;
}

// The gl renderer's images (app/gl_run.h), written by add_gl_run before the rest when the run has gl.
const std::vector<std::string> gl_files = {"gl.exr", "gl.png", "gl_error.png"};

// The names of the files this run writes, in the order they are written.
std::string attribution_png(const std::string& effect, const char* variant) {
    return "attribution_" + effect + "_" + variant + ".png";
}

std::string slide_file(const Scene& scene, std::size_t i) {
    return "projector_slide_" + file_name_part(i, scene.projectors[i].name) + ".png";
}

std::vector<std::string> output_files(const Comparison& c, const nlohmann::json& report, const RunExtras& extras) {
    const Attribution* attribution = extras.attribution;
    const Scene* scene = extras.scene;
    std::vector<std::string> files{"raster.exr", "truth.exr"};
    if (extras.reference) files.push_back("reference.exr");
    if (report.contains("metrics") && report["metrics"].contains("gl"))
        files.insert(files.end(), gl_files.begin(), gl_files.end());
    for (const auto& [name, image] : c.raster.side_images) files.push_back(name + ".exr");
    for (const char* f : {"report.json", "raster.png", "truth.png", "error.png", "error_legend.png"}) files.push_back(f);
    for (const auto& [name, image] : c.raster.side_images) files.push_back(name + ".png");
    if (has_shadow_maps(c)) files.push_back("shadow_map_legend.png");
    for (const std::string& mask : overlay_masks(c)) files.push_back("mask_" + mask + ".png");
    if (scene)
        for (std::size_t i = 0; i < scene->projectors.size(); ++i)
            if (scene->projectors[i].image >= 0) files.push_back(slide_file(*scene, i));
    if (c.ssim_image.width > 0) files.push_back("ssim.png");
    if (c.flip_image.width > 0) files.push_back("flip.png");
    if (extras.reference) files.insert(files.end(), {"reference.png", "error_total.png"});
    if (attribution)
        for (const AttributionVariant& v : attribution->variants)
            for (const char* variant : {"alone", "exact"}) files.push_back(attribution_png(v.effect, variant));
    files.push_back("report.html");
    return files;
}

// A file an earlier run may have written that this one would not overwrite: a map of a light or mirror
// the scene no longer has, or an SSIM / FLIP image of a metric not computed now.
bool is_run_output(const std::string& name) {
    auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
    bool exr = name.size() > 4 && name.compare(name.size() - 4, 4, ".exr") == 0;
    bool gl = std::find(gl_files.begin(), gl_files.end(), name) != gl_files.end();
    bool png = name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0;
    return ((starts("shadow_map_") || starts("reflection_map_")) && (exr || png)) ||
           ((starts("attribution_") || starts("mask_") || starts("projector_slide_")) && png) ||
           name == "ssim.png" || name == "flip.png" || name == "reference.exr" || name == "reference.png" ||
           name == "error_total.png" || gl;
}

void remove_stale_outputs(const fs::path& dir, const std::vector<std::string>& written) {
    std::set<std::string> keep(written.begin(), written.end());
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (is_run_output(name) && !keep.count(name) && e.is_regular_file(ec)) fs::remove(e.path(), ec);
    }
}

bool ran_gl(const nlohmann::json& report) { return report.contains("metrics") && report["metrics"].contains("gl"); }

// The GLSL file of each technique in the run's plan (report.json's effects), in the chapter's order.
std::vector<TechniqueGlsl> planned_glsl(const nlohmann::json& report) {
    std::vector<TechniqueGlsl> out;
    const nlohmann::json& effects = report["effects"];
    for (const gl::TechniqueShader& t : gl::technique_shaders())
        if (std::find(effects.begin(), effects.end(), t.effect) != effects.end())
            out.push_back({t.effect, t.file, gl::shader_file(t.file)});
    return out;
}

std::string depth_caption(const std::string& name, float near, float far) {
    return fmt::format("{}: light depth, light grey {:.3g} to black {:.3g} (scene units), blue where the light saw nothing",
                       html_escape(name), near, far);
}

// The side images as PNGs a reader can look at: shadow maps as grey depth, cube faces as crosses.
void add_products(const fs::path& dir, const Comparison& c, ReportImages& images) {
    for (const auto& [name, image] : c.raster.side_images) {
        const std::string file = name + ".png";
        if (is_shadow_map(name)) {
            float near = 0.0f, far = 0.0f;
            Image grey = cube_cross(depth_grey(image, near, far));
            images.shadow_maps.push_back({file, depth_caption(name, near, far), png(dir, file, grey)});
        } else {
            images.reflection_maps.push_back({file, html_escape(name) + ": the six faces the probe saw",
                                              png(dir, file, cube_cross(image))});
        }
    }
    if (has_shadow_maps(c)) images.depth_legend_png = png(dir, "shadow_map_legend.png", depth_legend(256, 16));
    for (const std::string& mask : overlay_masks(c))
        images.overlays.push_back({mask, png(dir, "mask_" + mask + ".png", mask_overlay(c.truth.image, mask))});
}

// Each projector's slide, and the frusta to draw over the raster image.
void add_projector_products(const fs::path& dir, const Scene& scene, ReportImages& images) {
    for (std::size_t i = 0; i < scene.projectors.size(); ++i) {
        const Projector& p = scene.projectors[i];
        if (p.image < 0) continue;
        const std::string file = slide_file(scene, i);
        images.slides.push_back({file, fmt::format("{}: the slide, thrown with a {:g}-degree vertical field of view", html_escape(p.name), p.fov_y_deg),
                                 png(dir, file, projector_slide(scene, p))});
    }
    images.frusta_svg = projector_frusta_svg(scene, "display:none");
    for (ReportImages::Product& p : images.reflection_maps) {  // reflection_map_<object index>_<name>.png
        const int object = std::atoi(p.file.c_str() + std::string("reflection_map_").size());
        const glm::vec3 c = reflection_probe(scene, object);
        p.caption += fmt::format(", from the probe at ({:.3g}, {:.3g}, {:.3g})", c.x, c.y, c.z);
    }
}

} // namespace

std::string write_run_outputs(const std::string& dir_name, const Comparison& c, const nlohmann::json& report_in,
                              const RunExtras& extras) {
    const fs::path dir(dir_name);
    make_directory(dir);
    OutputLock lock(dir_name);
    const std::vector<std::string> files = output_files(c, report_in, extras);
    nlohmann::json report = report_in;
    report["files"] = files;
    remove_stale_outputs(dir, files);
    write_image((dir / "raster.exr").string(), c.raster.image);
    write_image((dir / "truth.exr").string(), c.truth.image);
    if (extras.reference)  // its AOVs are the centre truth's, already in truth.exr
        write_image((dir / "reference.exr").string(), colour_only(extras.reference->total.truth.image));
    for (const auto& [name, image] : c.raster.side_images) write_image((dir / (name + ".exr")).string(), image);
    write_file_atomic((dir / "report.json").string(), report.dump(2) + "\n");
    ReportImages images;
    images.raster_png = png(dir, "raster.png", c.raster.image);
    images.truth_png = png(dir, "truth.png", c.truth.image);
    images.error_png = png(dir, "error.png", c.heatmap);
    images.legend_png = png(dir, "error_legend.png", heatmap_legend(256, 16, c.heatmap_map));
    add_products(dir, c, images);
    if (extras.scene) add_projector_products(dir, *extras.scene, images);
    if (c.ssim_image.width > 0) images.ssim_png = png(dir, "ssim.png", c.ssim_image);
    if (c.flip_image.width > 0) images.flip_png = png(dir, "flip.png", c.flip_image);
    if (extras.reference) {
        images.reference_png = png(dir, "reference.png", extras.reference->total.truth.image);
        images.error_total_png = png(dir, "error_total.png", extras.reference->total.heatmap);
    }
    std::vector<TechniqueGlsl> glsl;
    if (ran_gl(report)) {  // gl.png and gl_error.png were written by add_gl_run (app/gl_run.h)
        images.gl_png = read_file((dir / "gl.png").string(), "gl.png");
        images.gl_error_png = read_file((dir / "gl_error.png").string(), "gl_error.png");
        glsl = planned_glsl(report);
    }
    if (extras.attribution)
        for (const AttributionVariant& v : extras.attribution->variants)
            images.attribution.push_back({v.effect, png(dir, attribution_png(v.effect, "alone"), v.alone.heatmap),
                                          png(dir, attribution_png(v.effect, "exact"), v.with_exact.heatmap)});
    const fs::path html = dir / "report.html";
    write_file_atomic(html.string(), report_html(report, images, glsl));
    return html.string();
}

} // namespace rt
