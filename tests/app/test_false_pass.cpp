// compare and check never pass by mistake (docs/metrics.md, "Channels" and "Thresholds"): each class of false
// pass of issue 14 reproduced end to end, with its exit code, its message and its values.
#include "tests/app/run_command.h"

#include "core/error.h"
#include "core/image.h"
#include "core/image_io.h"

#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace fs = std::filesystem;
using Catch::Contains;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

// Channel `c` of pixel (x, y).
using ChannelValue = std::function<float(int x, int y, int c)>;

// A float EXR of w x h with the given channel names (layered "diffuse.R" names included), written with
// OpenImageIO as any other tool would.
std::string write_channels(const fs::path& path, int w, int h, const std::vector<std::string>& names,
                           const ChannelValue& value, int alpha = -1) {
    OIIO::ImageSpec spec(w, h, int(names.size()), OIIO::TypeDesc::FLOAT);
    spec.channelnames = names;
    spec.alpha_channel = alpha;
    std::vector<float> px(std::size_t(w) * std::size_t(h) * names.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (std::size_t c = 0; c < names.size(); ++c)
                px[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * names.size() + c] = value(x, y, int(c));
    auto out = OIIO::ImageOutput::create(path.string());
    REQUIRE(out);
    REQUIRE(out->open(path.string(), spec));
    REQUIRE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    REQUIRE(out->close());
    return path.string();
}

ChannelValue constant(std::vector<float> v) {
    return [v](int, int, int c) { return v[std::size_t(c)]; };
}

// `base` everywhere, `odd` in channel `c` of pixel (3, 2).
ChannelValue one_pixel(std::vector<float> base, int c, float odd) {
    return [base, c, odd](int x, int y, int ch) { return x == 3 && y == 2 && ch == c ? odd : base[std::size_t(ch)]; };
}

nlohmann::json metrics_all(const fs::path& json) { return nlohmann::json::parse(slurp(json))["metrics"]["all"]; }

// idiff's analytic pair (../shared/data/oracles/EXPECTED.md): 64 x 64 at 0.1, a 121-px box with G = 0.6.
std::string idiff_image(const fs::path& path, bool with_box) {
    return write_channels(path, 64, 64, {"R", "G", "B"}, [with_box](int x, int y, int c) {
        const bool box = with_box && x >= 5 && x <= 15 && y >= 17 && y <= 27 && c == 1;
        return box ? 0.6f : 0.1f;
    });
}

} // namespace

TEST_CASE("layered EXR channels are never read as black", "[app][false_pass]") {
    const fs::path dir = temp_dir("layered");
    const std::vector<std::string> layer = {"diffuse.R", "diffuse.G", "diffuse.B"};
    const std::string a = write_channels(dir / "a_layer.exr", 8, 8, layer, constant({0.2f, 0.2f, 0.2f}));
    const std::string b = write_channels(dir / "b_layer.exr", 8, 8, layer, constant({0.7f, 0.2f, 0.2f}));
    const auto r = run_rastertruth("compare " + a + " " + b, dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains("a_layer.exr") && Contains("no R, G, B") && Contains("diffuse.R, diffuse.G, diffuse.B") &&
                          Contains("--channels diffuse.R,diffuse.G,diffuse.B"));
    const auto named = run_rastertruth("compare " + a + " " + b + " --channels diffuse.R,diffuse.G,diffuse.B --json " +
                                           (dir / "m.json").string(), dir);
    CHECK(named.exit_code == 2);
    CHECK(metrics_all(dir / "m.json")["mae"].get<double>() == Approx(0.5 / 3.0));
    // The library reader refuses them too, instead of filling colour with zeros.
    CHECK_THROWS_WITH(rt::read_image(a), Contains("no colour channels") && Contains("diffuse.R"));
}

TEST_CASE("a 2-channel image is not compared on its first channel only", "[app][false_pass]") {
    const fs::path dir = temp_dir("twochannel");
    const std::string a = write_channels(dir / "a.exr", 8, 8, {"R", "G"}, constant({0.2f, 0.2f}));
    const std::string b = write_channels(dir / "b.exr", 8, 8, {"R", "G"}, constant({0.2f, 0.7f}));  // G differs
    const auto r = run_rastertruth("compare " + a + " " + b, dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains("channels: R, G") && Contains("3 channels, or 1 as grey"));
    const auto g = run_rastertruth("compare " + a + " " + b + " --channels G --json " + (dir / "m.json").string(), dir);
    CHECK(g.exit_code == 2);
    CHECK(metrics_all(dir / "m.json")["max"].get<double>() == Approx(0.5));
    CHECK_THROWS_AS(rt::read_image(a), rt::InputError);
}

TEST_CASE("a --mask with a dotted channel name is read, not taken as empty", "[app][false_pass]") {
    const fs::path dir = temp_dir("dottedmask");
    const std::string a = write_channels(dir / "a.exr", 8, 8, {"R", "G", "B"}, constant({0.1f, 0.1f, 0.1f}));
    const std::string b = write_channels(dir / "b.exr", 8, 8, {"R", "G", "B"}, one_pixel({0.1f, 0.1f, 0.1f}, 1, 0.6f));
    auto at_odd = [](int x, int y, int) { return x == 3 && y == 2 ? 1.0f : 0.0f; };
    const std::string mask = write_channels(dir / "mask.exr", 8, 8, {"shadow_boundary.mask"}, at_odd);
    const std::string ab = "compare " + a + " " + b + " --json " + (dir / "m.json").string();
    CHECK(run_rastertruth(ab + " --mask " + mask, dir).exit_code == 2);
    auto m = metrics_all(dir / "m.json");
    CHECK(m["pixels"] == 1);
    CHECK(m["max"].get<double>() == Approx(0.5));
    CHECK(m["max_at"]["x"] == 3);

    // truth.exr's layout: R, G, B, A and the mask AOV. The mask channel must be named.
    auto truth_like = [](int x, int y, int c) { return c == 4 ? (x == 3 && y == 2 ? 1.0f : 0.0f) : c == 3 ? 1.0f : 0.1f; };
    const std::string truth = write_channels(dir / "truth.exr", 8, 8, {"R", "G", "B", "A", "shadow_boundary.mask"}, truth_like, 3);
    const auto unnamed = run_rastertruth(ab + " --mask " + truth, dir);
    CHECK(unnamed.exit_code == 4);
    CHECK_THAT(unnamed.err, Contains("--mask-channel") && Contains("shadow_boundary.mask"));
    CHECK(run_rastertruth(ab + " --mask " + truth + " --mask-channel shadow_boundary.mask", dir).exit_code == 2);
    CHECK(metrics_all(dir / "m.json")["pixels"] == 1);

    // A mask that selects nothing compares nothing: an input error, never a pass.
    const std::string none = write_channels(dir / "none.exr", 8, 8, {"shadow_boundary.mask"}, constant({0.0f}));
    const auto empty = run_rastertruth(ab + " --mask " + none, dir);
    CHECK(empty.exit_code == 4);
    CHECK_THAT(empty.err, Contains("selects no pixel"));
}

TEST_CASE("a channel mismatch is said and fails unless --channels or --ignore-alpha says how to read it",
          "[app][false_pass]") {
    const fs::path dir = temp_dir("mismatch");
    const std::string grey = write_channels(dir / "grey.exr", 8, 8, {"Y"}, constant({0.5f}));
    const std::string rgb = write_channels(dir / "rgb.exr", 8, 8, {"R", "G", "B"}, constant({0.5f, 0.5f, 0.5f}));
    const auto r = run_rastertruth("compare " + grey + " " + rgb, dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains("has Y but") && Contains("has R, G, B") && Contains("--channels Y:R,G,B"));
    CHECK(run_rastertruth("compare " + grey + " " + rgb + " --channels Y:R,G,B", dir).exit_code == 0);

    // RGBA whose alpha differs at one pixel: alpha_max 0.5 fails; --ignore-alpha compares colour only.
    const std::string a = write_channels(dir / "a.exr", 8, 8, {"R", "G", "B", "A"}, constant({0.5f, 0.5f, 0.5f, 1.0f}), 3);
    const std::string b = write_channels(dir / "b.exr", 8, 8, {"R", "G", "B", "A"},
                                         one_pixel({0.5f, 0.5f, 0.5f, 1.0f}, 3, 0.5f), 3);
    const auto alpha = run_rastertruth("compare " + a + " " + b + " --json " + (dir / "m.json").string(), dir);
    CHECK(alpha.exit_code == 2);
    CHECK_THAT(alpha.out, Contains("FAIL alpha_max = 0.5"));
    CHECK(metrics_all(dir / "m.json")["alpha_max"].get<double>() == Approx(0.5));
    CHECK(run_rastertruth("compare " + a + " " + b + " --ignore-alpha", dir).exit_code == 0);
    // A file without alpha is opaque: against an RGBA file of alpha 1 it agrees, against b it does not.
    CHECK(run_rastertruth("compare " + rgb + " " + a, dir).exit_code == 0);
    CHECK(run_rastertruth("compare " + rgb + " " + b, dir).exit_code == 2);
}

TEST_CASE("compare: a threshold on a mask or on a metric not computed is exit 4 naming the valid names",
          "[app][false_pass]") {
    const fs::path dir = temp_dir("unknownthreshold");
    const std::string a = idiff_image(dir / "a.exr", false), b = idiff_image(dir / "b.exr", true);
    const auto mask = run_rastertruth("compare " + a + " " + b + " --fail masks.shadw_boundary.rmse=0.1", dir);
    CHECK(mask.exit_code == 4);
    CHECK_THAT(mask.err, Contains("masks.shadw_boundary.rmse") && Contains("no masks"));
    const auto metric = run_rastertruth("compare " + a + " " + b + " --metric basic --fail ssim=0.9", dir);
    CHECK(metric.exit_code == 4);
    CHECK_THAT(metric.err, Contains("'ssim' was not computed") && Contains("computed: mae, rmse, psnr"));
    const auto typo = run_rastertruth("compare " + a + " " + b + " --fail rmsee=0.9", dir);
    CHECK(typo.exit_code == 4);
    CHECK_THAT(typo.err, Contains("rmsee") && Contains("flip_mean"));
}

TEST_CASE("check: unknown and absent masks are exit 4 naming them, masks.NAME?.METRIC may be absent",
          "[app][false_pass]") {
    const fs::path dir = temp_dir("suitemasks");
    auto suite = [&](const std::string& name, const std::string& fail) {
        const fs::path p = dir / (name + ".json");
        std::FILE* f = std::fopen(p.string().c_str(), "w");
        std::fprintf(f, "{\"cases\": [{\"name\": \"c\", \"scene\": \"fig15_1_basic_texturing\", \"set\": "
                        "[\"camera.width=16\", \"camera.height=12\"], \"fail\": {%s}}]}\n", fail.c_str());
        std::fclose(f);
        return p.string();
    };
    const auto typo = run_rastertruth("check " + suite("typo", "\"masks.shadw_boundary.rmse\": 0.3"), dir);
    CHECK(typo.exit_code == 4);
    CHECK_THAT(typo.err, Contains("cases.0.fail.masks.shadw_boundary.rmse") && Contains("unknown mask") &&
                             Contains("mirror, shadow, shadow_boundary, mirror_shadow, mirror_shadow_boundary, silhouette"));
    // fig15_1 has no shadow: a required shadow threshold cannot be checked.
    const auto absent = run_rastertruth("check " + suite("absent", "\"rmse\": 1, \"masks.shadow.rmse\": 0.3"), dir);
    CHECK(absent.exit_code == 4);
    CHECK_THAT(absent.out, Contains("no mask 'shadow'") && Contains("masks.shadow?.rmse"));
    const auto optional = run_rastertruth("check " + suite("optional", "\"rmse\": 1, \"masks.shadow?.rmse\": 0.3"), dir);
    CHECK(optional.exit_code == 0);
}

TEST_CASE("SSIM of images under 11 px is never 1.0 for different images", "[app][false_pass]") {
    const fs::path dir = temp_dir("smallssim");
    const std::string a = write_channels(dir / "a.exr", 8, 8, {"R", "G", "B"}, constant({0.4f, 0.4f, 0.4f}));
    const std::string b = write_channels(dir / "b.exr", 8, 8, {"R", "G", "B"}, constant({0.5f, 0.5f, 0.5f}));
    const auto r = run_rastertruth("compare " + a + " " + b + " --fail ssim=0.999 --json " + (dir / "m.json").string(), dir);
    CHECK(r.exit_code == 2);
    // Flat images: SSIM is the luminance term of the display-encoded (sRGB) values.
    const double x = rt::linear_to_srgb(0.4f), y = rt::linear_to_srgb(0.5f), c1 = 1e-4;
    CHECK(metrics_all(dir / "m.json")["ssim"].get<double>() == Approx((2 * x * y + c1) / (x * x + y * y + c1)).epsilon(1e-5));
}

TEST_CASE("the implicit pixel test stands aside for --fail / --warn unless --failthresh or --failpercent",
          "[app][false_pass]") {
    const fs::path dir = temp_dir("implicit");
    const std::string ab = "compare " + idiff_image(dir / "a.exr", false) + " " + idiff_image(dir / "b.exr", true) + " ";
    CHECK(run_rastertruth(ab, dir).exit_code == 2);                                    // 121 px over 1e-6
    CHECK(run_rastertruth(ab + "--warn rmse=0.01 --fail rmse=0.5", dir).exit_code == 1);  // rmse 0.0496
    CHECK(run_rastertruth(ab + "--warn rmse=0.01 --fail rmse=0.5 --failthresh 0.004", dir).exit_code == 2);
    CHECK(run_rastertruth(ab + "--warn rmse=0.01 --fail rmse=0.5 --failpercent 5", dir).exit_code == 1);  // 2.95 %
    CHECK(run_rastertruth(ab + "--warn rmse=0.01 --fail rmse=0.5 --failpercent 1", dir).exit_code == 2);
}

// idiff's value recorded here: OpenImageIO 2.4.7's idiff on 8x8 float EXRs of 3.0 and 3.1 prints
// "Peak SNR = 29.8272" (the issue's example, verified by running it on this machine).
TEST_CASE("PSNR of HDR images is idiff's", "[app][false_pass][oracle]") {
    const fs::path dir = temp_dir("hdrpsnr");
    const std::string a = write_channels(dir / "a.exr", 8, 8, {"R", "G", "B"}, constant({3.0f, 3.0f, 3.0f}));
    const std::string b = write_channels(dir / "b.exr", 8, 8, {"R", "G", "B"}, constant({3.1f, 3.1f, 3.1f}));
    run_rastertruth("compare " + a + " " + b + " --json " + (dir / "m.json").string(), dir);
    const auto m = metrics_all(dir / "m.json");
    CHECK(m["psnr"].get<double>() == Approx(29.8272).epsilon(1e-5));
    CHECK(m["psnr_peak1"].get<double>() == Approx(20.0).epsilon(1e-5));
    if (!fs::exists("/usr/bin/idiff")) {
        WARN("skipped the live idiff check: /usr/bin/idiff is absent (Debian's openimageio-tools)");
        return;
    }
    const std::string out = (dir / "idiff.txt").string();
    std::system(("/usr/bin/idiff " + a + " " + b + " >" + out + " 2>&1").c_str());
    const std::string text = slurp(out);
    const auto at = text.find("Peak SNR = ");
    REQUIRE(at != std::string::npos);
    CHECK(m["psnr"].get<double>() == Approx(std::stod(text.substr(at + 11))).epsilon(1e-5));
}

// Issue 15's example: SSIM and LDR-FLIP see 3.0 and 3.1 both clamped to 1; the HDR-aware metrics do not.
TEST_CASE("3.0 against 3.1 fails on the HDR-aware metrics where clamped SSIM and FLIP pass", "[app][false_pass][hdr]") {
    const fs::path dir = temp_dir("hdrblind");
    const std::string a = write_channels(dir / "a.exr", 16, 16, {"R", "G", "B"}, constant({3.0f, 3.0f, 3.0f}));
    const std::string b = write_channels(dir / "b.exr", 16, 16, {"R", "G", "B"}, constant({3.1f, 3.1f, 3.1f}));
    const std::string ab = "compare " + a + " " + b + " ";
    CHECK(run_rastertruth(ab + "--fail ssim=0.999999 --fail flip_mean=0", dir).exit_code == 0);
    CHECK(run_rastertruth(ab + "--metric hdr --fail ssim_tonemapped=0.999999", dir).exit_code == 2);  // 1 - 8e-6
    CHECK(run_rastertruth(ab + "--metric hdrflip --fail hdrflip_mean=0.001", dir).exit_code == 2);
    CHECK(run_rastertruth(ab + "--metric hdr --fail relmse=1e-4", dir).exit_code == 2);
    const auto none = run_rastertruth(ab + "--fail relmse=1", dir);  // not computed by default
    CHECK(none.exit_code == 4);
    CHECK_THAT(none.out + none.err, Contains("relmse"));
    const auto r = run_rastertruth(ab + "--metric all --fail rmse=1 --json " + (dir / "m.json").string() + " --csv " +
                                       (dir / "m.csv").string(), dir);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("HDR-FLIP mean") && Contains("Relative MSE"));
    const auto m = metrics_all(dir / "m.json");
    CHECK(m["relmse"].get<double>() == Approx(0.01 / (3.01 * 3.01)).epsilon(1e-5));
    CHECK(m["log_rmse"].get<double>() == Approx(std::log(3.11 / 3.01)).epsilon(1e-5));
    CHECK(m["hdrflip_exposures"] == 2);
    CHECK_THAT(slurp(dir / "m.csv"), Contains(",relmse,log_rmse,ssim_tonemapped,hdrflip_mean,hdrflip_max,"));
}
