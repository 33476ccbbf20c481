#include "app/compare_inputs.h"

#include "compare/flip.h"
#include "compare/size_mismatch.h"
#include "core/error.h"
#include "core/image_io.h"

#include <OpenImageIO/imageio.h>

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

Image select_channels(const Image& img, const std::vector<std::string>& names, const std::string& file) {
    if (names.size() != 1 && names.size() != 3)
        throw InputError("", "--channels", "give 3 channels (or 1 for grey)");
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

ComparePair load_compare_pair(const std::string& reference, const std::string& test, const std::string& channels,
                              const std::string& mask) {
    const std::vector<std::string> names = split_list(channels);
    ComparePair p;
    p.reference = select_channels(read_image(reference, Decode::as_stored), names, reference);
    p.test = select_channels(read_image(test, Decode::as_stored), names, test);
    check_same_size(p.reference, p.test);
    p.reference_display = display_version(p.reference, reference);
    p.test_display = display_version(p.test, test);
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

// The file is rewritten whole through write_file_atomic (checked writes, then rename): a full disk leaves the
// earlier rows as they were, never a torn last line.
void append_csv_row(const std::string& path, const std::string& reference, const std::string& test,
                    const std::string& mask, const nlohmann::json& all, const Verdict& verdict) {
    std::error_code ec;
    const bool fresh = !std::filesystem::exists(path) || std::filesystem::file_size(path, ec) == 0;
    std::ostringstream out;
    if (!fresh) out << read_file(path, "CSV file");
    if (fresh) {
        out << "reference,test,mask";
        for (const std::string& c : csv_columns()) out << "," << c;
        out << ",verdict\n";
    }
    out << csv_text(reference) << "," << csv_text(test) << "," << csv_text(mask);
    for (const std::string& c : csv_columns()) out << "," << csv_value(all, c);
    out << "," << verdict_name(verdict.exit_code) << "\n";
    write_file_atomic(path, out.str());
}

} // namespace rt
