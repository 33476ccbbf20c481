#include "app/run_outputs.h"

#include "app/report_html.h"
#include "compare/heatmap.h"
#include "core/error.h"
#include "core/image_io.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace rt {

namespace {

void make_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string(), "", "cannot create the output folder: " + ec.message());
}

// Writes `image` as DIR/name (sRGB PNG) and returns the file's bytes, for embedding in report.html.
std::string png(const fs::path& dir, const std::string& name, const Image& image) {
    const std::string path = (dir / name).string();
    write_image(path, image);
    return read_file(path, name);
}

} // namespace

std::string write_run_outputs(const std::string& dir_name, const Comparison& c, const nlohmann::json& report) {
    const fs::path dir(dir_name);
    make_directory(dir);
    write_image((dir / "raster.exr").string(), c.raster.image);
    write_image((dir / "truth.exr").string(), c.truth.image);
    for (const auto& [name, image] : c.raster.side_images) write_image((dir / (name + ".exr")).string(), image);
    write_file_atomic((dir / "report.json").string(), report.dump(2) + "\n");
    ReportImages images{png(dir, "raster.png", c.raster.image), png(dir, "truth.png", c.truth.image),
                        png(dir, "error.png", c.heatmap), png(dir, "error_legend.png", heatmap_legend(256, 16, c.heatmap_map)),
                        "", ""};
    if (c.ssim_image.width > 0) images.ssim_png = png(dir, "ssim.png", c.ssim_image);
    if (c.flip_image.width > 0) images.flip_png = png(dir, "flip.png", c.flip_image);
    const fs::path html = dir / "report.html";
    write_file_atomic(html.string(), report_html(report, images));
    return html.string();
}

} // namespace rt
