#include "core/environment_load.h"

#include "core/enum_names.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "core/image_io.h"
#include "core/scene_schema.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

namespace rt {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// What OpenImageIO reports about an environment image beyond its pixels.
struct EnvImageInfo {
    std::string texture_format;  // "textureformat": "CubeFace Environment", "LatLong Environment", ...
    std::string up_direction;    // "oiio:updirection", "y" or "z" when present
    bool sample_border = false;  // "oiio:sampleborder" = 1: border pixels' centres lie on the border
};

EnvImageInfo image_info(const std::string& path) {
    EnvImageInfo info;
    if (not_a_regular_file(path)) return info;  // read_image() reports the problem
    auto in = OIIO::ImageInput::open(path);
    if (!in) return info;  // read_image() reports the problem
    const OIIO::ImageSpec& spec = in->spec();
    info.texture_format = spec.get_string_attribute("textureformat");
    info.up_direction = spec.get_string_attribute("oiio:updirection");
    info.sample_border = spec.get_int_attribute("oiio:sampleborder", 0) != 0;
    return info;
}

std::string path_of(const fs::path& folder, const json& file) {
    return (folder / fs::path(file.get<std::string>())).lexically_normal().string();
}

Image read_at(const std::string& path, const std::string& key) {
    try {
        return read_image(path, Decode::linear);
    } catch (const InputError& e) {
        throw KeyError(key, e.what());
    }
}

std::string size_text(const Image& img) { return std::to_string(img.width) + "x" + std::to_string(img.height); }

// The environment of an image: a cube strip (its faces kept at their own size in source_cube when
// environment.size resamples them) or a lat-long panorama (kept in latlong, resampled to the cube).
void image_environment(const json& e, const fs::path& folder, Environment& env) {
    std::string path = path_of(folder, e["image"]);
    Image img = read_at(path, "environment.image");
    EnvImageInfo info = image_info(path);
    if (!info.up_direction.empty() && info.up_direction != "y")
        throw KeyError("environment.image", path + ": up direction \"" + info.up_direction + "\" is not supported (only y)");
    std::string layout = e["layout"].get<std::string>();
    if (layout == "auto") layout = environment_layout(img.width, img.height, info.texture_format);
    if (layout.empty())
        throw KeyError("environment.layout", "cannot tell the layout of " + path + " (" + size_text(img) +
                                                 "); set environment.layout to cube or latlong");
    int size = e["size"].get<int>();
    if (layout == "cube") {
        if (img.height != 6 * img.width)
            throw KeyError("environment.layout", "a cube strip is W x 6W pixels, " + path + " is " + size_text(img));
        env.cube = cube_from_strip(path, img, size > 0 ? size : img.width);
        if (size > 0 && size != img.width) env.source_cube = cube_from_strip(path, img);
        return;
    }
    if (img.width < 2 || img.height < 2)
        throw KeyError("environment.image", "a lat-long image needs at least 2x2 pixels, " + path + " is " + size_text(img));
    env.cube = cube_from_latlong(path, img, size > 0 ? size : std::max(1, img.width / 4), info.sample_border);
    env.latlong = {std::move(img), info.sample_border};
}

CubeMap cube_of_faces(const json& e, const fs::path& folder) {
    std::array<Image, 6> faces;
    for (std::size_t i = 0; i < 6; ++i) {
        std::string key = "environment.faces." + std::to_string(i);
        faces[i] = read_at(path_of(folder, e["faces"][i]), key);
        if (faces[i].width != faces[i].height || faces[i].width != faces[0].width)
            throw KeyError(key, "cube faces must be square and of one size (" + size_text(faces[0]) + "), got " +
                                    size_text(faces[i]));
    }
    int size = e["size"].get<int>();
    if (size != 0 && size != faces[0].width)
        throw KeyError("environment.size", "must be 0 or the faces' size " + std::to_string(faces[0].width) +
                                               " (six faces are not resampled), got " + std::to_string(size));
    return cube_from_faces(path_of(folder, e["faces"][0]), faces);
}


} // namespace

std::string environment_layout(int width, int height, const std::string& texture_format) {
    if (texture_format == "CubeFace Environment") return "cube";
    if (texture_format == "LatLong Environment") return "latlong";
    if (height == 6 * width) return "cube";
    if (width == 2 * height) return "latlong";
    return "";
}

Environment load_environment(const nlohmann::json& section, const std::filesystem::path& folder) {
    Environment env;
    if (section["image"].is_null()) env.cube = cube_of_faces(section, folder);
    else image_environment(section, folder, env);
    read_bound(section, env);
    return env;
}

} // namespace rt
