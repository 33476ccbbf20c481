#include "app/compare_inputs.h"

#include "compare/flip.h"
#include "compare/size_mismatch.h"
#include "core/error.h"
#include "core/image_io.h"

#include <OpenImageIO/imageio.h>
#include <tbb/parallel_invoke.h>

#include <exception>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace rt {
namespace {

std::vector<std::string> split_list(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');) out.push_back(item);
    return out;
}

// The values of channel `name` of `img`: "R", "G", "B", "A" or "<aov>.<channel>".
std::vector<float> channel_values(const Image& img, const std::string& name, const std::string& file) {
    std::vector<float> v(img.pixel_count());
    const std::string rgba = "RGBA";
    if (name.size() == 1 && rgba.find(name) != std::string::npos) {
        const int c = int(rgba.find(name));
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = img.rgba[i][c];
        return v;
    }
    const auto dot = name.rfind('.');
    auto it = dot == std::string::npos ? img.aovs.end() : img.aovs.find(name.substr(0, dot));
    if (it != img.aovs.end()) {
        const auto& names = it->second.channel_names;
        for (std::size_t c = 0; c < names.size(); ++c)
            if (names[c] == name.substr(dot + 1)) {
                for (std::size_t i = 0; i < v.size(); ++i) v[i] = it->second.data[i * names.size() + c];
                return v;
            }
    }
    throw InputError(file, "--channels", "no channel '" + name + "' in the image");
}

// The image's own R, G, B with alpha 1 and no AOVs: what the general path below makes of "R,G,B", in place.
Image opaque_rgb(Image img) {
    img.aovs.clear();
    for (glm::vec4& v : img.rgba) v.a = 1.0f;
    return img;
}

Image select_channels(Image img, const std::vector<std::string>& names, const std::string& file) {
    if (names.size() != 1 && names.size() != 3)
        throw InputError("", "--channels", "give 3 channels (or 1 for grey)");
    if (names == std::vector<std::string>{"R", "G", "B"}) return opaque_rgb(std::move(img));
    Image out(img.width, img.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int c = 0; c < 3; ++c) {
        const std::vector<float> v = channel_values(img, names[names.size() == 1 ? 0 : std::size_t(c)], file);
        for (std::size_t i = 0; i < v.size(); ++i) out.rgba[i][c] = v[i];
    }
    return out;
}

bool is_float_file(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    return in && in->spec().format.is_floating_point();
}

Image display_version(const Image& img, const std::string& path) {
    return is_float_file(path) ? display_encoded(img) : display_encoded_as_stored(img);
}

std::string csv_value(const nlohmann::json& all, const std::string& key) {
    if (!all.contains(key) || all[key].is_null()) return "";
    return all[key].is_number_integer() ? std::to_string(all[key].get<long long>()) : all[key].dump();
}

std::string csv_text(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
}

} // namespace

// One side of the pair: the selected channels and their display version. An input error is kept, not thrown,
// so that the two sides load at the same time and the reference's error is still the one reported first.
struct LoadedSide {
    Image stored;
    Image display;
    std::exception_ptr error;
};

void load_side(const std::string& path, const std::vector<std::string>& names, LoadedSide& side) {
    try {
        side.stored = select_channels(read_image(path, Decode::as_stored), names, path);
        side.display = display_version(side.stored, path);
    } catch (...) {
        side.error = std::current_exception();
    }
}

ComparePair load_compare_pair(const std::string& reference, const std::string& test, const std::string& channels,
                              const std::string& mask) {
    const std::vector<std::string> names = split_list(channels);
    LoadedSide r, t;
    tbb::parallel_invoke([&] { load_side(reference, names, r); }, [&] { load_side(test, names, t); });
    if (r.error) std::rethrow_exception(r.error);
    if (t.error) std::rethrow_exception(t.error);
    ComparePair p{std::move(r.stored), std::move(t.stored), std::move(r.display), std::move(t.display), {}};
    check_same_size(p.reference, p.test);
    if (!mask.empty()) {
        const Image m = read_image(mask, Decode::as_stored);
        check_same_size(p.reference, m);
        for (const glm::vec4& v : m.rgba) p.mask.push_back(v.r);
    }
    return p;
}

const std::vector<std::string>& csv_columns() {
    static const std::vector<std::string> c = {
        "mae", "rmse", "psnr", "max", "percent_over", "pixels_over", "pixels", "nonfinite", "threshold", "ssim",
        "flip_mean", "flip_weighted_median", "flip_q1", "flip_q3", "flip_min", "flip_max", "shift_radius",
        "shift_mean", "shift_max", "shift_percent_over"};
    return c;
}

void append_csv_row(const std::string& path, const std::string& reference, const std::string& test,
                    const std::string& mask, const nlohmann::json& all, const Verdict& verdict) {
    std::error_code ec;
    const bool fresh = !std::filesystem::exists(path) || std::filesystem::file_size(path, ec) == 0;
    std::ofstream out(path, std::ios::app);
    if (!out) throw InputError(path, "", "cannot append to the CSV file");
    if (fresh) {
        out << "reference,test,mask";
        for (const std::string& c : csv_columns()) out << "," << c;
        out << ",verdict\n";
    }
    out << csv_text(reference) << "," << csv_text(test) << "," << csv_text(mask);
    for (const std::string& c : csv_columns()) out << "," << csv_value(all, c);
    out << "," << verdict_name(verdict.exit_code) << "\n";
    if (!out) throw InputError(path, "", "cannot append to the CSV file");
}

} // namespace rt
