#include "app/run_outputs.h"

#include "app/output_lock.h"
#include "app/report_html.h"
#include "compare/heatmap.h"
#include "core/error.h"
#include "core/image_io.h"
#include "gl/shader_source.h"

#include <algorithm>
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

// The gl renderer's images (app/gl_run.h), written by add_gl_run before the rest when the run has gl.
const std::vector<std::string> gl_files = {"gl.exr", "gl.png", "gl_error.png"};

// The names of the files this run writes, in the order they are written.
std::string attribution_png(const std::string& effect, const char* variant) {
    return "attribution_" + effect + "_" + variant + ".png";
}

std::vector<std::string> output_files(const Comparison& c, const nlohmann::json& report, const Attribution* attribution) {
    std::vector<std::string> files{"raster.exr", "truth.exr"};
    if (report.contains("metrics") && report["metrics"].contains("gl"))
        files.insert(files.end(), gl_files.begin(), gl_files.end());
    for (const auto& [name, image] : c.raster.side_images) files.push_back(name + ".exr");
    for (const char* f : {"report.json", "raster.png", "truth.png", "error.png", "error_legend.png"}) files.push_back(f);
    if (c.ssim_image.width > 0) files.push_back("ssim.png");
    if (c.flip_image.width > 0) files.push_back("flip.png");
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
    return ((starts("shadow_map_") || starts("reflection_map_")) && exr) || (starts("attribution_") && png) ||
           name == "ssim.png" || name == "flip.png" || gl;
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

} // namespace

std::string write_run_outputs(const std::string& dir_name, const Comparison& c, const nlohmann::json& report_in,
                              const Attribution* attribution) {
    const fs::path dir(dir_name);
    make_directory(dir);
    OutputLock lock(dir_name);
    const std::vector<std::string> files = output_files(c, report_in, attribution);
    nlohmann::json report = report_in;
    report["files"] = files;
    remove_stale_outputs(dir, files);
    write_image((dir / "raster.exr").string(), c.raster.image);
    write_image((dir / "truth.exr").string(), c.truth.image);
    for (const auto& [name, image] : c.raster.side_images) write_image((dir / (name + ".exr")).string(), image);
    write_file_atomic((dir / "report.json").string(), report.dump(2) + "\n");
    ReportImages images{png(dir, "raster.png", c.raster.image), png(dir, "truth.png", c.truth.image),
                        png(dir, "error.png", c.heatmap), png(dir, "error_legend.png", heatmap_legend(256, 16, c.heatmap_map)),
                        "", "", "", "", {}};
    if (c.ssim_image.width > 0) images.ssim_png = png(dir, "ssim.png", c.ssim_image);
    if (c.flip_image.width > 0) images.flip_png = png(dir, "flip.png", c.flip_image);
    std::vector<TechniqueGlsl> glsl;
    if (ran_gl(report)) {  // gl.png and gl_error.png were written by add_gl_run (app/gl_run.h)
        images.gl_png = read_file((dir / "gl.png").string(), "gl.png");
        images.gl_error_png = read_file((dir / "gl_error.png").string(), "gl_error.png");
        glsl = planned_glsl(report);
    }
    if (attribution)
        for (const AttributionVariant& v : attribution->variants)
            images.attribution.push_back({v.effect, png(dir, attribution_png(v.effect, "alone"), v.alone.heatmap),
                                          png(dir, attribution_png(v.effect, "exact"), v.with_exact.heatmap)});
    const fs::path html = dir / "report.html";
    write_file_atomic(html.string(), report_html(report, images, glsl));
    return html.string();
}

} // namespace rt
