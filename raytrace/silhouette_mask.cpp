#include "raytrace/silhouette_mask.h"

#include "core/error.h"

#include <algorithm>

namespace rt {
namespace {

bool on_silhouette(const Image& image, const std::vector<float>& id, int x, int y) {
    const float centre = id[image.index(x, y)];
    for (int yy = std::max(0, y - 1); yy <= std::min(image.height - 1, y + 1); ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(image.width - 1, x + 1); ++xx)
            if (id[image.index(xx, yy)] != centre) return true;
    return false;
}

} // namespace

void add_silhouette_mask(Image& image) {
    RT_CHECK(image.aovs.count("object_id") == 1);
    const std::vector<float> id = image.aovs.at("object_id").data;
    Aov& mask = image.add_aov("silhouette", {"mask"}, 0.0f);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            mask.data[image.index(x, y)] = on_silhouette(image, id, x, y) ? 1.0f : 0.0f;
}

} // namespace rt
