#include "app/compare_inputs.h"

#include "compare/flip.h"
#include "compare/metric_table.h"
#include "compare/size_mismatch.h"
#include "core/error.h"
#include "core/image_io.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>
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

std::string joined(const std::vector<std::string>& names, const char* sep = ", ") {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : sep) + n;
    return out;
}

// The channels of a file that are not its alpha, in file order.
std::vector<std::string> non_alpha(const ChannelImage& c) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < c.names.size(); ++i)
        if (int(i) != c.alpha) out.push_back(c.names[i]);
    return out;
}

bool has_rgb(const ChannelImage& c) { return c.find("R") >= 0 && c.find("G") >= 0 && c.find("B") >= 0; }

// Without --channels: R,G,B, or a grey file's one channel. Anything else must be named: never a made-up colour.
std::vector<std::string> default_channels(const ChannelImage& c, const std::string& file) {
    if (has_rgb(c)) return {"R", "G", "B"};
    const std::vector<std::string> own = non_alpha(c);
    if (own.size() == 1) return own;
    const std::string example = own.size() >= 3 ? own[0] + "," + own[1] + "," + own[2] : own.empty() ? "Y" : own[0];
    throw InputError(file, "--channels", "has no R, G, B channels (channels: " + joined(c.names) +
                                             "); compare reads 3 channels, or 1 as grey: name them, e.g. --channels " +
                                             example);
}

std::vector<std::string> channel_list(const std::string& text) {
    std::vector<std::string> names = split_list(text);
    if (names.size() != 1 && names.size() != 3)
        throw InputError("", "--channels", "'" + text + "': give 3 channels (or 1, compared as grey)");
    return names;
}

struct Chosen {
    std::vector<std::string> reference, test;
};

Chosen choose_channels(const CompareInputs& in, const ChannelImage& a, const ChannelImage& b) {
    const auto colon = in.channels.find(':');
    if (!in.channels.empty() && colon == std::string::npos) return {channel_list(in.channels), channel_list(in.channels)};
    if (!in.channels.empty()) return {channel_list(in.channels.substr(0, colon)), channel_list(in.channels.substr(colon + 1))};
    Chosen c{default_channels(a, in.reference), default_channels(b, in.test)};
    if (c.reference.size() != c.test.size())
        throw InputError("", "--channels", in.reference + " has " + joined(c.reference) + " but " + in.test + " has " +
                                               joined(c.test) + "; say how to compare them, e.g. --channels " +
                                               joined(c.reference, ",") + ":" + joined(c.test, ","));
    return c;
}

std::vector<int> channel_indices(const ChannelImage& c, const std::vector<std::string>& names, const std::string& file) {
    std::vector<int> idx;
    for (const std::string& n : names) {
        idx.push_back(c.find(n));
        if (idx.back() < 0)
            throw InputError(file, "--channels", "no channel '" + n + "' (channels: " + joined(c.names) + ")");
    }
    return idx;
}

// The selected channels as RGB (one channel: grey), alpha from the file's alpha channel or 1.
Image to_image(const ChannelImage& c, const std::vector<std::string>& names, const std::string& file) {
    const std::vector<int> idx = channel_indices(c, names, file);
    Image out(c.width, c.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < out.pixel_count(); ++i) {
        const float* px = &c.values[i * c.names.size()];
        for (int k = 0; k < 3; ++k) out.rgba[i][k] = px[idx[idx.size() == 1 ? 0 : std::size_t(k)]];
        if (c.alpha >= 0) out.rgba[i].a = px[c.alpha];
    }
    return out;
}

// Channels (other than the compared ones and alpha) that only one of the files has.
std::vector<std::string> unmatched_channels(const ChannelImage& a, const ChannelImage& b) {
    std::vector<std::string> out;
    for (const std::string& n : non_alpha(a))
        if (b.find(n) < 0) out.push_back(n + " (reference only)");
    for (const std::string& n : non_alpha(b))
        if (a.find(n) < 0) out.push_back(n + " (test only)");
    return out;
}

Image display_version(const Image& img, const ChannelImage& file) {
    return file.floating ? display_encoded(img) : display_encoded_as_stored(img);
}

// The mask's channel: the one named, its only non-alpha channel, or R of an R,G,B picture.
int mask_channel(const ChannelImage& m, const CompareInputs& in) {
    if (!in.mask_channel.empty()) {
        const int c = m.find(in.mask_channel);
        if (c < 0)
            throw InputError(in.mask, "--mask-channel", "no channel '" + in.mask_channel + "' (channels: " +
                                                            joined(m.names) + ")");
        return c;
    }
    const std::vector<std::string> own = non_alpha(m);
    if (own.size() == 1) return m.find(own[0]);
    if (has_rgb(m) && own.size() == 3) return m.find("R");
    throw InputError(in.mask, "--mask", "has channels " + joined(m.names) + ": name the mask's with --mask-channel");
}

std::vector<float> mask_values(const CompareInputs& in, const Image& reference) {
    const ChannelImage m = read_channels(in.mask);
    if (m.width != reference.width || m.height != reference.height)
        throw SizeMismatch(reference.width, reference.height, m.width, m.height);
    const int c = mask_channel(m, in);
    std::vector<float> v(reference.pixel_count());
    std::size_t inside = 0;
    for (std::size_t i = 0; i < v.size(); ++i) inside += (v[i] = m.values[i * m.names.size() + std::size_t(c)]) > 0.5f;
    if (inside == 0)
        throw InputError(in.mask, "--mask", "selects no pixel: no value of channel '" + m.names[std::size_t(c)] +
                                                "' is > 0.5");
    return v;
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

// Both files read at the same time; an input error is kept, not thrown, so that the reference's error is still
// the one reported first.
std::pair<ChannelImage, ChannelImage> read_pair(const std::string& reference, const std::string& test) {
    ChannelImage a, b;
    std::exception_ptr error_a, error_b;
    auto read = [](const std::string& path, ChannelImage& out, std::exception_ptr& error) {
        try {
            out = read_channels(path);
        } catch (...) {
            error = std::current_exception();
        }
    };
    tbb::parallel_invoke([&] { read(reference, a, error_a); }, [&] { read(test, b, error_b); });
    if (error_a) std::rethrow_exception(error_a);
    if (error_b) std::rethrow_exception(error_b);
    return {std::move(a), std::move(b)};
}

} // namespace

ComparePair load_compare_pair(const CompareInputs& in) {
    const auto [a, b] = read_pair(in.reference, in.test);
    const Chosen chosen = choose_channels(in, a, b);
    ComparePair p;
    p.reference = to_image(a, chosen.reference, in.reference);
    p.test = to_image(b, chosen.test, in.test);
    check_same_size(p.reference, p.test);
    p.reference_display = display_version(p.reference, a);
    p.test_display = display_version(p.test, b);
    if (!in.mask.empty()) p.mask = mask_values(in, p.reference);
    p.reference_channels = chosen.reference;
    p.test_channels = chosen.test;
    p.unmatched = unmatched_channels(a, b);
    return p;
}

double alpha_max(const ComparePair& p) {
    double worst = 0.0;
    for (std::size_t i = 0; i < p.reference.pixel_count(); ++i) {
        if (!p.mask.empty() && !(p.mask[i] > 0.5f)) continue;
        const double d = std::abs(double(p.reference.rgba[i].a) - double(p.test.rgba[i].a));
        if (std::isfinite(d)) worst = std::max(worst, d);
    }
    return worst;
}

const std::vector<std::string>& csv_columns() {
    static const std::vector<std::string> c = metric_keys(&MetricInfo::csv);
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
