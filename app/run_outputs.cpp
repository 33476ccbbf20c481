#include "app/run_outputs.h"

#include "app/report_html.h"
#include "compare/heatmap.h"
#include "core/error.h"
#include "core/image_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace rt {

namespace {

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void make_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string(), "", "cannot create the output folder: " + ec.message());
}

} // namespace

std::string write_run_outputs(const std::string& dir_name, const Comparison& c, const nlohmann::json& report) {
    const fs::path dir(dir_name);
    make_directory(dir);
    write_image((dir / "raster.exr").string(), c.raster.image);
    write_image((dir / "truth.exr").string(), c.truth.image);
    write_image((dir / "raster.png").string(), c.raster.image);
    write_image((dir / "truth.png").string(), c.truth.image);
    write_image((dir / "error.png").string(), c.heatmap);
    write_image((dir / "error_legend.png").string(), heatmap_legend(256, 16, c.heatmap_map));
    for (const auto& [name, image] : c.raster.side_images) write_image((dir / (name + ".exr")).string(), image);
    write_file_atomic((dir / "report.json").string(), report.dump(2) + "\n");
    ReportImages images{read_bytes(dir / "raster.png"), read_bytes(dir / "truth.png"), read_bytes(dir / "error.png"),
                        read_bytes(dir / "error_legend.png"), "", ""};
    if (c.ssim_image.width > 0) {
        write_image((dir / "ssim.png").string(), c.ssim_image);
        images.ssim_png = read_bytes(dir / "ssim.png");
    }
    if (c.flip_image.width > 0) {
        write_image((dir / "flip.png").string(), c.flip_image);
        images.flip_png = read_bytes(dir / "flip.png");
    }
    const fs::path html = dir / "report.html";
    write_file_atomic(html.string(), report_html(report, images));
    return html.string();
}

} // namespace rt
