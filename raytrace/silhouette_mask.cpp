#include "raytrace/silhouette_mask.h"

#include "core/error.h"

#include <tbb/parallel_for.h>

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

// Interior pixels (all 8 neighbours inside): on_silhouette() without its bounds.
float interior_silhouette(const float* id, std::size_t k, std::size_t width) {
    const float c = id[k];
    bool differs = id[k - width - 1] != c || id[k - width] != c || id[k - width + 1] != c || id[k - 1] != c ||
                   id[k + 1] != c || id[k + width - 1] != c || id[k + width] != c || id[k + width + 1] != c;
    return differs ? 1.0f : 0.0f;
}

} // namespace

void add_silhouette_mask(Image& image) {
    RT_CHECK(image.aovs.count("object_id") == 1);
    Aov& mask = image.add_aov("silhouette", {"mask"}, 0.0f);
    const std::vector<float>& id = image.aovs.at("object_id").data;  // a std::map: adding an AOV moved no other
    std::size_t width = std::size_t(image.width);
    tbb::parallel_for(0, image.height, [&](int y) {  // rows in parallel: each writes its own pixels
        bool inner_row = y > 0 && y + 1 < image.height;
        for (int x = 0; x < image.width; ++x) {
            std::size_t k = image.index(x, y);
            bool inner = inner_row && x > 0 && x + 1 < image.width;
            mask.data[k] = inner ? interior_silhouette(id.data(), k, width) : on_silhouette(image, id, x, y) ? 1.0f : 0.0f;
        }
    });
}

} // namespace rt
