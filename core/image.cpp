#include "core/image.h"

namespace rt {

Image::Image(int w, int h, glm::vec4 fill)
    : width(w), height(h), rgba(std::size_t(w) * std::size_t(h), fill) {}

Image reuse_image(int w, int h, Image recycled) {
    bool fits = recycled.width == w && recycled.height == h && recycled.aovs.empty() &&
                recycled.rgba.size() == std::size_t(w) * std::size_t(h);
    return fits ? std::move(recycled) : Image(w, h, glm::vec4(0.0f));
}

Aov& Image::add_aov(const std::string& name, std::vector<std::string> channel_names, float fill) {
    Aov aov;
    aov.channels = int(channel_names.size());
    aov.channel_names = std::move(channel_names);
    aov.data.assign(pixel_count() * std::size_t(aov.channels), fill);
    return aovs[name] = std::move(aov);
}

} // namespace rt
