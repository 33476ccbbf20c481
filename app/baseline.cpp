#include "app/baseline.h"

#include "compare/metrics.h"
#include "core/error.h"
#include "core/image_io.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace rt {
namespace {

fs::path case_dir(const std::string& dir, const std::string& case_name) { return fs::path(dir) / case_name; }

void require_file(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw InputError(path.string(), "", "no baseline file: write the baseline with check --update-baseline");
}

nlohmann::json image_metrics(const Image& baseline, const Image& now, const fs::path& file, float threshold) {
    if (baseline.width != now.width || baseline.height != now.height)
        throw InputError(file.string(), "", "the baseline is " + std::to_string(baseline.width) + "x" +
                                                std::to_string(baseline.height) + ", this run " +
                                                std::to_string(now.width) + "x" + std::to_string(now.height) +
                                                ": update it with check --update-baseline");
    return to_json(compute_metrics(baseline, now, threshold));
}

} // namespace

void write_baseline(const std::string& dir, const std::string& case_name, const std::string& renderer,
                    const Comparison& c, const nlohmann::json& report) {
    const fs::path out = case_dir(dir, case_name);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError(out.string(), "", "cannot create the baseline folder: " + ec.message());
    // The colour alone: the gates compare RGB, and a baseline meant for a repository stays small.
    write_image((out / (renderer + ".exr")).string(), colour_only(c.raster.image));
    write_image((out / "truth.exr").string(), colour_only(c.truth.image));
    write_file_atomic((out / "report.json").string(), report.dump(2) + "\n");
}

Baseline read_baseline(const std::string& dir, const std::string& case_name, const std::string& renderer) {
    const fs::path in = case_dir(dir, case_name);
    Baseline b;
    b.dir = in.string();
    for (const std::string& name : {renderer + ".exr", std::string("truth.exr"), std::string("report.json")})
        require_file(in / name);
    b.approximation = read_image((in / (renderer + ".exr")).string());
    b.truth = read_image((in / "truth.exr").string());
    const std::string text = read_file((in / "report.json").string(), "baseline report");
    try {
        b.report = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception&) {
        throw InputError((in / "report.json").string(), "", "malformed JSON in the baseline report");
    }
    if (!b.report.contains("metrics") || !b.report.contains("renderers"))
        throw InputError((in / "report.json").string(), "", "not a rastertruth report (no metrics or renderers)");
    return b;
}

nlohmann::json baseline_image_metrics(const Baseline& b, const std::string& renderer, const Comparison& c,
                                      float threshold) {
    const fs::path dir(b.dir);
    return {{renderer, image_metrics(b.approximation, c.raster.image, dir / (renderer + ".exr"), threshold)},
            {"truth", image_metrics(b.truth, c.truth.image, dir / "truth.exr", threshold)}};
}

} // namespace rt
