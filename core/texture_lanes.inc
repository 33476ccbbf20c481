// The index arithmetic of texture.cpp's bilinear lookups in lanes, written once and compiled twice there: in
// namespace quad4 with 4 lanes (one lookup per point of a quad: baseline x86-64, or the AVX2 clone of a
// target_clones caller) and in quad8 with 8 lanes (a quad's points at two mip levels, every function built for
// AVX2, core/lanes8.h). Each lane does bilinear()'s float and int operations in the same order (GCC's vector
// extensions, nothing contracted), so both widths give bilinear()'s indices and weights. Not a header: it reads
// what the including namespace defines first,
//   F, I               float lanes and int lanes;
//   RT_TEXTURE_LANES   the attributes of every function here (always inline; built for AVX2 at 8 lanes);
//   all_lanes(m)       whether every lane of a comparison's mask is true;
// and texture.cpp's TapOffsets.
// (Templates over the lane type cannot do this: see raster/shadow_lanes.inc.)

// bilinear()'s floor and fraction of texel-space coordinates: the integer floor and x - floor(x), as std::floor
// gives them where every |x| < 2^30 (truncation, one step down below a negative non-integer; x is never -0, being
// a difference with 0.5). False, nothing set, for a larger lane.
RT_TEXTURE_LANES bool floor_lanes(F x, I& floor_x, F& fraction) {
    I small = (x < 1073741824.0f) & (x > -1073741824.0f);
    if (!all_lanes(small)) return false;
    I t = __builtin_convertvector(x, I);
    floor_x = t + (__builtin_convertvector(t, F) > x);  // a true comparison is -1
    fraction = x - __builtin_convertvector(floor_x, F);
    return true;
}

// wrap_pair() of the lanes' columns (or rows) i as vectors, lane k in a level of size[k] texels: lane k's pair is
// (first[k], second[k]). Clamp, and a repeat where every size is a power of two (`powers_of_two`: where the low
// bits of two's complement are the remainder, and i + 1 wraps to 0 exactly when i's remainder is size - 1), in any
// lane; the other modes only where every lane is inside, where wrap_pair leaves i and i + 1 as they are. False,
// nothing set, otherwise. |i| <= 2^30 (floor_lanes), so i + 1 never overflows.
RT_TEXTURE_LANES bool wrap_lanes(I i, I size, bool powers_of_two, Wrap wrap, I& first, I& second) {
    const I next = i + 1, zero = I{}, last = size - 1;
    if (wrap == Wrap::clamp) {
        first = i < zero ? zero : (i > last ? last : i);
        second = next < zero ? zero : (next > last ? last : next);
        return true;
    }
    if (wrap == Wrap::repeat && powers_of_two) {
        first = i & last, second = next & last;
        return true;
    }
    I inside = (i >= zero) & (next < size);
    if (!all_lanes(inside)) return false;
    first = i, second = next;
    return true;
}

// Where bilinear() reads in each lane: the level's texel indices row * width + column of its four taps (t01 the
// second column, t10 the second row) and the weights fx, fy of the second column and row.
struct Taps {
    I t00, t01, t10, t11;
    F fx, fy;
};

// bilinear()'s taps at uvs (u[k], v[k]) (sanitized) in a level of width[k] x height[k] texels with fewer than
// 2^31 texels (so that the indices fit an int); `wide_powers` and `high_powers` whether every lane's width and
// height is a power of two. False, nothing read, where floor_lanes or wrap_lanes is.
RT_TEXTURE_LANES bool tap_lanes(F u, F v, I width, I height, bool wide_powers, bool high_powers, const Sampler& s,
                                Taps& t) {
    F x = u * __builtin_convertvector(width, F) - 0.5f, y = v * __builtin_convertvector(height, F) - 0.5f;
    I x0, y0, i0, i1, j0, j1;
    if (!floor_lanes(x, x0, t.fx) || !floor_lanes(y, y0, t.fy) ||
        !wrap_lanes(x0, width, wide_powers, s.wrap_u, i0, i1) || !wrap_lanes(y0, height, high_powers, s.wrap_v, j0, j1))
        return false;
    const I row0 = j0 * width, row1 = j1 * width;
    t.t00 = row0 + i0, t.t01 = row0 + i1, t.t10 = row1 + i0, t.t11 = row1 + i1;
    return true;
}

// Taps t's byte offsets (16 bytes a texel; fewer than 2^27 texels in the level, so no shift overflows) in the
// first lanes of o, then an empty asm that may have changed them, so that the blends read them with loads.
RT_TEXTURE_LANES void store_offsets(const Taps& t, TapOffsets& o) {
    const I o00 = t.t00 << 4, o01 = t.t01 << 4, o10 = t.t10 << 4, o11 = t.t11 << 4;
    __builtin_memcpy(o.t[0], &o00, sizeof o00), __builtin_memcpy(o.t[1], &o01, sizeof o01);
    __builtin_memcpy(o.t[2], &o10, sizeof o10), __builtin_memcpy(o.t[3], &o11, sizeof o11);
    asm("" : "+m"(o));
}
