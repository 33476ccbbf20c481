#include "compare/relative_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {
namespace {

bool finite_rgb(const glm::vec4& p) { return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b); }

// Per pixel, the sum over R, G, B of term(a, b) in double precision; NaN where either pixel is not finite.
template <typename Term>
std::vector<double> per_pixel_sum(const Image& reference, const Image& test, Term term) {
    check_same_size(reference, test);
    std::vector<double> out(reference.pixel_count());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const glm::vec4& a = reference.rgba[i];
        const glm::vec4& b = test.rgba[i];
        if (!finite_rgb(a) || !finite_rgb(b)) {
            out[i] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        out[i] = term(double(a.r), double(b.r)) + term(double(a.g), double(b.g)) + term(double(a.b), double(b.b));
    }
    return out;
}

double relative_term(double a, double b) {
    const double d = b - a, r = a + relative_epsilon;
    return (d * d) / (r * r);
}

double log_term(double a, double b) {
    const double d = std::log(std::max(b, 0.0) + relative_epsilon) - std::log(std::max(a, 0.0) + relative_epsilon);
    return d * d;
}

} // namespace

std::vector<double> relative_squared_error(const Image& reference, const Image& test) {
    return per_pixel_sum(reference, test, relative_term);
}

std::vector<double> log_squared_error(const Image& reference, const Image& test) {
    return per_pixel_sum(reference, test, log_term);
}

double mean_per_channel(const std::vector<double>& map, const float* mask) {
    double sum = 0.0;
    std::size_t finite = 0;
    for (std::size_t i = 0; i < map.size(); ++i) {
        if ((mask && !(mask[i] > 0.5f)) || std::isnan(map[i])) continue;
        sum += map[i];
        ++finite;
    }
    return finite > 0 ? sum / (3.0 * double(finite)) : 0.0;
}

} // namespace rt
