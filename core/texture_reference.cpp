#include "core/texture_reference.h"

#include "core/error.h"

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// Points along an edge `texels` long (in the level's texels).
int edge_points(double texels) {
    double n = std::ceil(double(footprint_points_per_texel) * texels);
    return int(std::clamp(n, double(footprint_min_points), double(footprint_max_points)));
}

// Length of an edge in level-0 texels.
double texel_length(const Texture& tex, glm::vec2 duv) {
    const MipLevel& m = tex.levels.front();
    return std::hypot(double(duv.x) * m.width, double(duv.y) * m.height);
}

// Texel index of coordinate `t` (in texels of a level), kept where float -> int conversion is defined; a
// wrapped texture repeats long before 2^30 texels, so the clamp never changes a sane lookup.
int texel_index(double t) {
    constexpr double limit = 1073741824.0;  // 2^30
    return int(std::floor(std::clamp(t, -limit, limit)));
}

double finite_or_zero(float x) { return std::isfinite(x) ? double(x) : 0.0; }

// Whether the footprint centred at uv with edges da, db lies inside one texel of level m: then every point of
// the grid reads that texel, and their mean is its value exactly (N copies of a float sum and divide exactly
// in double for N <= 4,096), which is most magnified pixels' case.
bool inside_one_texel(glm::dvec2 uv, glm::dvec2 da, glm::dvec2 db, const MipLevel& m) {
    glm::dvec2 half = 0.5 * (glm::abs(da) + glm::abs(db)), size(m.width, m.height);
    glm::dvec2 lo = (uv - half) * size, hi = (uv + half) * size;
    return texel_index(lo.x) == texel_index(hi.x) && texel_index(lo.y) == texel_index(hi.y);
}

} // namespace

FootprintGrid footprint_grid(const Texture& tex, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    RT_CHECK(!tex.levels.empty());
    double la = texel_length(tex, duv_dx), lb = texel_length(tex, duv_dy);
    int coarsest = int(tex.levels.size()) - 1;
    if (std::isnan(la) || std::isnan(lb) || (la == 0.0 && lb == 0.0)) return {0, 1, 1};
    if (!std::isfinite(la) || !std::isfinite(lb)) return {coarsest, 1, 1};
    FootprintGrid g;
    for (g.level = 0; g.level <= coarsest; ++g.level) {
        double scale = std::ldexp(1.0, -g.level);  // level-0 texels to this level's
        g.points_a = edge_points(la * scale);
        g.points_b = edge_points(lb * scale);
        if (g.points_a * g.points_b <= footprint_max_points) return g;
    }
    return {coarsest, footprint_min_points, footprint_min_points};
}

glm::vec4 sample_footprint(const Texture& tex, const Sampler& s, glm::vec2 uv, glm::vec2 duv_dx,
                           glm::vec2 duv_dy) {
    FootprintGrid g = footprint_grid(tex, duv_dx, duv_dy);
    const MipLevel& m = tex.levels[std::size_t(g.level)];
    double u = finite_or_zero(uv.x), v = finite_or_zero(uv.y);
    bool point = g.points_a == 1 && g.points_b == 1;
    glm::dvec2 da = point ? glm::dvec2(0.0) : glm::dvec2(duv_dx), db = point ? glm::dvec2(0.0) : glm::dvec2(duv_dy);
    if (inside_one_texel(glm::dvec2(u, v), da, db, m)) return fetch(tex, g.level, texel_index(u * m.width),
                                                                   texel_index(v * m.height), s);
    glm::dvec4 sum(0.0);
    for (int jb = 0; jb < g.points_b; ++jb) {
        double b = (jb + 0.5) / g.points_b - 0.5;
        for (int ia = 0; ia < g.points_a; ++ia) {
            double a = (ia + 0.5) / g.points_a - 0.5;
            double x = (u + a * da.x + b * db.x) * m.width, y = (v + a * da.y + b * db.y) * m.height;
            sum += glm::dvec4(fetch(tex, g.level, texel_index(x), texel_index(y), s));
        }
    }
    return glm::vec4(sum / double(g.points_a * g.points_b));
}

} // namespace rt
