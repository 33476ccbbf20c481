// Image files through OpenImageIO: read PNG, JPEG, EXR, HDR (anything it reads); write EXR (float RGBA plus
// every AOV as extra channels) and PNG (8-bit opaque RGB, sRGB-encoded, clamped to [0,1]; alpha is dropped so
// that background pixels show their colour).
// Writes are atomic: the file is written under a temporary name beside the target and renamed when complete,
// so a failure never leaves a half-written file. Errors throw InputError naming the file.
#pragma once

#include "core/image.h"

#include <optional>
#include <string>
#include <vector>

namespace rt {

enum class Decode {
    linear,     // textures: 8- and 16-bit sRGB-tagged (or untagged) data are decoded from sRGB to linear
    as_stored,  // comparison: the file's values as stored (as idiff reads them), scaled to [0,1] for integers
};

// Reads the first subimage. Colour is R, G, B when the file has channels of those names, else its first three
// undotted non-alpha channels, else its only undotted non-alpha channel as grey; missing alpha is 1. A file with
// no such channels (only layered "layer.R" names) or with two throws InputError listing its channels: a colour
// is never made up. Dotted channels become AOVs.
Image read_image(const std::string& path, Decode decode = Decode::linear);

// A file's first subimage with every channel as stored (integers scaled to [0,1], nothing decoded).
struct ChannelImage {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;  // in file order
    std::vector<float> values;       // width * height * names.size(), interleaved, top row first
    int alpha = -1;                  // index of the alpha channel (the file's, or the one named "A"), -1: none
    bool floating = false;           // stored as float or half (EXR, HDR), not integers

    // Index of the channel called `name`, -1 when there is none.
    int find(const std::string& name) const;
};

// Throws InputError naming the file when it cannot be read.
ChannelImage read_channels(const std::string& path);

// The size of an encoded image held in memory (a PNG or JPEG inside a glTF), from its header alone: nothing is
// decoded. `extension` (".png", ".jpg") picks the reader. Nothing when the header cannot be read.
struct ImageHeader {
    int width = 0;
    int height = 0;
    int channels = 0;
};
std::optional<ImageHeader> read_image_header(const unsigned char* bytes, std::size_t size, const std::string& extension);

// Writes by extension: .exr (float32 RGBA with AOVs) or .png (sRGB 8-bit RGB). Other extensions throw InputError.
void write_image(const std::string& path, const Image& image);

// The image without its AOVs: what to write where a file should hold the colour alone.
Image colour_only(const Image& image);

// The whole content of a file. `what` names it for the message ("scene file", "suite file", ...): a missing
// file throws InputError "cannot read <what>: no such file", an unreadable one "cannot read <what>".
std::string read_file(const std::string& path, const std::string& what);

// Writes `bytes` to `path` atomically (temporary name, then rename). Throws InputError on failure.
void write_file_atomic(const std::string& path, const std::string& bytes);

float srgb_to_linear(float c);
float linear_to_srgb(float c);

} // namespace rt
