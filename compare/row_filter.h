// Separable filtering one image row at a time, for LDR-FLIP's and SSIM's convolutions: a row padded at both
// ends by a border rule, and the weighted sum of several rows (a horizontal pass reads shifted windows of one
// padded row, a vertical pass the rows above and below).
#pragma once

#include <algorithm>
#include <vector>

namespace rt {

// out[x] = sum over t = 0 .. taps - 1 of k[t] * src[t][x], for x in [0, n): each sum starts from 0 and adds the
// taps in order t = 0, 1, ..., so every output is rounded exactly as a scalar loop over t rounds it, whatever
// the vector width. `src` holds `taps` pointers to at least n values each.
void weighted_rows(const float* const* src, const float* k, int taps, float* out, int n);
void weighted_rows(const double* const* src, const double* k, int taps, double* out, int n);

// `row` (n values) with r values before and after it taken from row[border(j, n)] for j in [-r, 0) and
// [n, n + r): padded[j + r] is the value at x = j. `border` maps any integer to [0, n).
template <typename T, typename Border>
void pad_row(const T* row, int n, int r, Border border, std::vector<T>& padded) {
    padded.resize(std::size_t(n + 2 * r));
    for (int j = -r; j < n + r; ++j) padded[std::size_t(j + r)] = row[border(j, n)];
}

// The horizontal pass of a (2r + 1)-tap kernel centred at r on a row padded by `pad` >= r values:
// out[x] = sum_t k[t] * row[x + t - r].
template <typename T>
void filter_padded_row(const std::vector<T>& padded, int pad, const std::vector<T>& k, T* out, int n) {
    const int r = int(k.size() / 2);
    std::vector<const T*> src(k.size());
    for (std::size_t t = 0; t < k.size(); ++t) src[t] = padded.data() + (pad - r) + int(t);
    weighted_rows(src.data(), k.data(), int(k.size()), out, n);
}

inline int clamp_to_edge(int i, int n) { return std::clamp(i, 0, n - 1); }

} // namespace rt
