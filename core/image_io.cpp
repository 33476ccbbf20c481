// Image files through OpenImageIO (see image_io.h). Rows are top row first in files and in Image alike, so
// nothing is flipped here.
#include "core/image_io.h"

#include "core/error.h"
#include "core/exr_header.h"
#include "core/input_limits.h"
#include "core/png_chunks.h"
#include "core/temp_files.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <system_error>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace rt {

namespace {

namespace fs = std::filesystem;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// EXR header attribute that keeps each AOV's channel order ("depth:Z;normal:X,Y,Z"); OpenEXR itself stores
// channels sorted by name.
constexpr const char* aov_order_attribute = "rastertruth:aov_channels";

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::string extension(const std::string& path) { return lower(fs::path(path).extension().string()); }

// The temporary file a write goes to before it is renamed to `path`.
std::string temp_path(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

void remove_quietly(const std::string& path) {
    std::error_code ec;
    fs::remove(path, ec);
}

// "No space left on device (ENOSPC)": the reason and the errno's name, which scripts grep for.
std::string errno_text(int err) {
    const char* name = strerrorname_np(err);
    return std::string(std::strerror(err)) + (name ? std::string(" (") + name + ")" : std::string());
}

[[noreturn]] void write_failed(const std::string& tmp, const std::string& path, int err) {
    remove_quietly(tmp);
    throw InputError(path, "", "cannot write: " + errno_text(err));
}

// Creates `tmp` and writes all of `bytes`, checking every write(2) and the close(2).
void write_all(const std::string& tmp, const std::string& path, const std::string& bytes) {
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw InputError(path, "", "cannot write: " + errno_text(errno));
    for (std::size_t done = 0; done < bytes.size();) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            int err = n < 0 ? errno : ENOSPC;
            ::close(fd);
            write_failed(tmp, path, err);
        }
        done += std::size_t(n);
    }
    if (::close(fd) != 0) write_failed(tmp, path, errno);
}

// Renames the finished temporary file over `path`; removes it and throws when that fails.
void commit_temp(const std::string& tmp, const std::string& path) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (!ec) return;
    remove_quietly(tmp);
    throw InputError(path, "", "cannot write: " + ec.message());
}

// --- reading ---------------------------------------------------------------------------------------------

bool names_linear_space(const std::string& colorspace) {
    std::string cs = lower(colorspace);
    return cs.find("linear") != std::string::npos || cs.rfind("lin_", 0) == 0 || cs == "acescg";
}

// True when integer data of this file are to be decoded from sRGB.
bool decodes_srgb(const ImageSpec& spec, Decode decode) {
    if (decode != Decode::linear || spec.format.is_floating_point()) return false;
    return !names_linear_space(spec.get_string_attribute("oiio:ColorSpace"));
}

int channel_index(const ImageSpec& spec, const std::string& name) {
    for (int c = 0; c < spec.nchannels; ++c)
        if (spec.channelnames[std::size_t(c)] == name) return c;
    return -1;
}

bool is_aov_channel(const std::string& name) { return name.find('.') != std::string::npos; }

// Which file channels feed R, G, B and A (-1: missing). Grey images map one channel to all three.
struct ColourChannels {
    int r = -1, g = -1, b = -1, a = -1;
};

std::string channel_list(const ImageSpec& spec) {
    std::string out;
    for (const std::string& n : spec.channelnames) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// R, G, B by name; else the undotted non-alpha channels by position (3 or more: the first three, 1: grey).
// Throws for 0 or 2 of them: an image's colour is never filled in with zeros.
ColourChannels colour_channels(const ImageSpec& spec, const std::string& path) {
    ColourChannels m;
    m.a = spec.alpha_channel >= 0 ? spec.alpha_channel : channel_index(spec, "A");
    m.r = channel_index(spec, "R"), m.g = channel_index(spec, "G"), m.b = channel_index(spec, "B");
    if (m.r >= 0 && m.g >= 0 && m.b >= 0) return m;
    std::vector<int> plain;
    for (int c = 0; c < spec.nchannels; ++c)
        if (c != m.a && !is_aov_channel(spec.channelnames[std::size_t(c)])) plain.push_back(c);
    if (plain.size() >= 3) m.r = plain[0], m.g = plain[1], m.b = plain[2];
    else if (plain.size() == 1) m.r = m.g = m.b = plain[0];
    else
        throw InputError(path, "", "no colour channels to read (channels: " + channel_list(spec) +
                                       "); an image needs R, G, B, three unnamed channels or one grey channel");
    return m;
}

float channel_value(const std::vector<float>& px, std::size_t base, int c, float missing) {
    return c >= 0 ? px[base + std::size_t(c)] : missing;
}

void fill_rgba(Image& img, const std::vector<float>& px, int nch, const ColourChannels& m, bool srgb) {
    auto colour = [&](std::size_t base, int c) {
        float v = channel_value(px, base, c, 0.0f);
        return srgb ? srgb_to_linear(v) : v;
    };
    for (std::size_t i = 0; i < img.pixel_count(); ++i) {
        std::size_t base = i * std::size_t(nch);
        img.rgba[i] = glm::vec4(colour(base, m.r), colour(base, m.g), colour(base, m.b),
                                channel_value(px, base, m.a, 1.0f));
    }
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
        std::size_t end = s.find(sep, start);
        parts.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
        if (end == std::string::npos) return parts;
        start = end + 1;
    }
}

// AOV name -> its channel names in order: from our EXR attribute when present, else in file order.
std::map<std::string, std::vector<std::string>> aov_layout(const ImageSpec& spec) {
    std::map<std::string, std::vector<std::string>> layout;
    std::string saved = spec.get_string_attribute(aov_order_attribute);
    for (const std::string& entry : saved.empty() ? std::vector<std::string>{} : split(saved, ';')) {
        std::size_t colon = entry.find(':');
        if (colon != std::string::npos) layout[entry.substr(0, colon)] = split(entry.substr(colon + 1), ',');
    }
    if (!layout.empty()) return layout;
    for (const std::string& name : spec.channelnames) {
        std::size_t dot = name.rfind('.');
        if (dot != std::string::npos) layout[name.substr(0, dot)].push_back(name.substr(dot + 1));
    }
    return layout;
}

void fill_aovs(Image& img, const ImageSpec& spec, const std::vector<float>& px) {
    for (const auto& [aov_name, names] : aov_layout(spec)) {
        std::vector<int> src;
        for (const std::string& n : names) src.push_back(channel_index(spec, aov_name + "." + n));
        if (std::find(src.begin(), src.end(), -1) != src.end()) continue;  // stale attribute: skip the AOV
        Aov& aov = img.add_aov(aov_name, names);
        for (std::size_t i = 0; i < img.pixel_count(); ++i)
            for (std::size_t c = 0; c < src.size(); ++c)
                aov.data[i * src.size() + c] = px[i * std::size_t(spec.nchannels) + std::size_t(src[c])];
    }
}

// The pixels read_image will hold for this header: the file's channels as float, then RGBA and AOVs again,
// plus OpenImageIO's band buffer: it reads scanline files 256 rows at a time as float, even when the image has
// fewer (fuzz_compare's 983056 x 1 EXR of 745 bytes made it allocate 3 GB).
void check_image_budget(const std::string& path, const ImageSpec& spec) {
    double pixels = double(spec.width) * double(spec.height) * double(std::max(spec.depth, 1));
    double band = double(spec.width) * 256.0 * 4.0 * double(std::max(spec.nchannels, 0));
    double bytes = pixels * (8.0 * double(std::max(spec.nchannels, 0)) + 16.0) + band;
    std::string what = "a " + std::to_string(spec.width) + " x " + std::to_string(spec.height) + " image of " +
                       std::to_string(spec.nchannels) + " channels";
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(path, "", "cannot read image: the header gives no pixels (" + what + ")");
    if (auto why = over_memory_budget(bytes, what)) throw InputError(path, "", "cannot read image: " + *why);
}

std::unique_ptr<ImageInput> open_input(const std::string& path) {
    if (auto why = not_a_regular_file(path)) throw InputError(path, "", "cannot read image: " + *why);
    if (auto why = exr_header_problem(path)) throw InputError(path, "", "cannot read image: " + *why);
    if (auto why = png_chunk_problem(path)) throw InputError(path, "", "cannot read image: " + *why);
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // PNG: colour as stored, not multiplied by alpha
    auto in = ImageInput::open(path, &config);
    if (!in) throw InputError(path, "", "cannot read image: " + OIIO::geterror());
    check_image_budget(path, in->spec());
    return in;
}

} // namespace

std::optional<ImageHeader> read_image_header(const unsigned char* bytes, std::size_t size, const std::string& extension) {
    OIIO::Filesystem::IOMemReader proxy(bytes, size);
    auto in = ImageInput::open("header" + extension, nullptr, &proxy);
    if (!in) {
        OIIO::geterror();  // consumed: the caller words the message
        return std::nullopt;
    }
    const ImageSpec& spec = in->spec();
    return ImageHeader{spec.width, spec.height, spec.nchannels};
}

namespace {

// Every channel of the first subimage as float, interleaved.
std::vector<float> read_pixels(ImageInput& in, const std::string& path) {
    const ImageSpec& spec = in.spec();
    std::vector<float> px(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    if (!in.read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, px.data()))
        throw InputError(path, "", "cannot read image: " + in.geterror());
    return px;
}

// --- writing ---------------------------------------------------------------------------------------------

std::vector<std::string> exr_channel_names(const Image& image) {
    std::vector<std::string> names{"R", "G", "B", "A"};
    for (const auto& [name, aov] : image.aovs)
        for (const std::string& ch : aov.channel_names) names.push_back(name + "." + ch);
    return names;
}

std::string aov_order(const Image& image) {
    std::string out;
    for (const auto& [name, aov] : image.aovs) {
        if (!out.empty()) out += ";";
        out += name + ":";
        for (std::size_t c = 0; c < aov.channel_names.size(); ++c) out += (c ? "," : "") + aov.channel_names[c];
    }
    return out;
}

// Interleaves RGBA and every AOV, pixel by pixel, in the order of exr_channel_names.
std::vector<float> exr_pixels(const Image& image, int nch) {
    std::vector<float> px(image.pixel_count() * std::size_t(nch));
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
        float* dst = &px[i * std::size_t(nch)];
        for (int c = 0; c < 4; ++c) *dst++ = image.rgba[i][c];
        for (const auto& [name, aov] : image.aovs)
            for (int c = 0; c < aov.channels; ++c) *dst++ = aov.data[i * std::size_t(aov.channels) + std::size_t(c)];
    }
    return px;
}

unsigned char to_srgb8(float linear) {
    float c = linear >= 0.0f ? std::min(linear, 1.0f) : 0.0f;  // also maps NaN to 0
    return (unsigned char)std::lround(linear_to_srgb(c) * 255.0f);
}

// PNG is for looking at: opaque RGB, so background pixels (alpha 0 in the Image) show their colour.
std::vector<unsigned char> png_pixels(const Image& image) {
    std::vector<unsigned char> px(image.pixel_count() * 3);
    for (std::size_t i = 0; i < image.pixel_count(); ++i)
        for (int c = 0; c < 3; ++c) px[3 * i + std::size_t(c)] = to_srgb8(image.rgba[i][c]);
    return px;
}

void check_aovs(const Image& image) {
    for (const auto& [name, aov] : image.aovs) {
        RT_CHECK(aov.channels == int(aov.channel_names.size()));
        RT_CHECK(aov.data.size() == image.pixel_count() * std::size_t(aov.channels));
    }
}

// Encodes the image in memory with the format plugin chosen by the path's extension; the bytes are then
// written by write_file_atomic, which checks every write and the close (libpng ignores a full disk).
std::string encode_pixels(const std::string& path, const ImageSpec& spec, const void* data) {
    auto out = ImageOutput::create(path);
    if (!out) throw InputError(path, "", "cannot write: " + OIIO::geterror());
    RT_CHECK(out->supports("ioproxy"));
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    bool ok = out->set_ioproxy(&proxy) && out->open(path, spec) && out->write_image(spec.format, data) && out->close();
    if (!ok) {
        std::string why = out->geterror();
        throw InputError(path, "", "cannot write: " + (why.empty() ? std::string("unknown error") : why));
    }
    out.reset();
    return std::string(bytes.begin(), bytes.end());
}

void write_pixels(const std::string& path, const ImageSpec& spec, const void* data) {
    write_file_atomic(path, encode_pixels(path, spec, data));
}

void write_exr(const std::string& path, const Image& image) {
    std::vector<std::string> names = exr_channel_names(image);
    ImageSpec spec(image.width, image.height, int(names.size()), TypeDesc::FLOAT);
    spec.channelnames = names;
    spec.alpha_channel = 3;
    spec.attribute("compression", "zip");
    spec.attribute(aov_order_attribute, aov_order(image));
    std::vector<float> px = exr_pixels(image, spec.nchannels);
    write_pixels(path, spec, px.data());
}

void write_png(const std::string& path, const Image& image) {
    ImageSpec spec(image.width, image.height, 3, TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    std::vector<unsigned char> px = png_pixels(image);
    write_pixels(path, spec, px.data());
}

} // namespace

float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

Image read_image(const std::string& path, Decode decode) {
    auto in = open_input(path);
    const ImageSpec& spec = in->spec();
    const std::vector<float> px = read_pixels(*in, path);
    Image img(spec.width, spec.height);
    fill_rgba(img, px, spec.nchannels, colour_channels(spec, path), decodes_srgb(spec, decode));
    fill_aovs(img, spec, px);
    return img;
}

int ChannelImage::find(const std::string& name) const {
    for (std::size_t c = 0; c < names.size(); ++c)
        if (names[c] == name) return int(c);
    return -1;
}

ChannelImage read_channels(const std::string& path) {
    auto in = open_input(path);
    const ImageSpec& spec = in->spec();
    ChannelImage c{spec.width, spec.height, spec.channelnames, read_pixels(*in, path), -1,
                   spec.format.is_floating_point()};
    c.alpha = spec.alpha_channel >= 0 ? spec.alpha_channel : c.find("A");
    return c;
}

Image colour_only(const Image& image) {
    Image out = image;
    out.aovs.clear();
    return out;
}

void write_image(const std::string& path, const Image& image) {
    std::string ext = extension(path);
    if (ext != ".exr" && ext != ".png")
        throw InputError(path, "", "cannot write '" + ext + "' images; use .exr or .png");
    RT_CHECK(image.width > 0 && image.height > 0 && image.pixel_count() == std::size_t(image.width) * std::size_t(image.height));
    check_aovs(image);
    if (ext == ".exr") write_exr(path, image);
    else write_png(path, image);
}

std::string read_file(const std::string& path, const std::string& what) {
    if (auto why = not_a_regular_file(path)) throw InputError(path, "", "cannot read " + what + ": " + *why);
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (!in) throw InputError(path, "", "cannot read " + what);
    return s.str();
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
    std::string tmp = temp_path(path);
    int slot = remember_temp_file(tmp);
    try {
        write_all(tmp, path, bytes);
        commit_temp(tmp, path);
    } catch (...) {
        forget_temp_file(slot);
        throw;
    }
    forget_temp_file(slot);
}

} // namespace rt
