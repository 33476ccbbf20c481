// The shadow lookup of shadow_map.cpp for lights with one face (spot, directional) at one lane width, written once
// and compiled twice there: in namespace lookup4 with 4 lanes (one quad: baseline x86-64, or the AVX2 clone of a
// target_clones caller) and in lookup8 with 8 lanes (two quads, every function built for AVX2, core/lanes8.h).
// Each lane does shadow_map_visibility's float operations in the same order (GCC's vector extensions, nothing
// contracted), so both widths give the scalar code's bits. Not a header: it reads what the including namespace
// defines first,
//   F, I, V, width     float lanes, int lanes, Vec3 lanes, and their lane count (4 or 8);
//   RT_SHADOW_LANES    the attributes of every function here (always inline; built for AVX2 at 8 lanes);
//   splat, splat_int, sqrt_lanes, dot, floor_lanes      the width's primitives;
//   quarter(x, h)      lanes 4h .. 4h + 3 of x, as 4 lanes;
//   positions(q), normals(q)                            the points of quads q[0 .. width / 4) as lanes;
// and shadow_map.cpp's 4-lane code that works lane by lane (QuadLookups, compare_quad).
// (Templates over the lane type cannot do this: a template's 8-lane instance is not built for AVX2, so it may
// neither call lanes8.h nor take or return 8-lane vectors, which clang rejects and GCC warns about.)

RT_SHADOW_LANES V select(const I& m, const V& a, const V& b) {
    return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}

// towards_light per lane for a light at `position` (spot); a directional light's is -direction in every lane.
RT_SHADOW_LANES V towards_point(glm::vec3 position, const V& p) {
    V d{position.x - p.x, position.y - p.y, position.z - p.z};
    F len = sqrt_lanes(dot(d, d));
    I some = len > 0.0f;
    V up{splat(0.0f), splat(1.0f), splat(0.0f)};
    return select(some, V{d.x / len, d.y / len, d.z / len}, up);
}

// Where the lanes' lookups fall: `lit` where shadow_map_visibility returns 1 before comparing, else the texel
// coordinates and the depth less the tolerance that filtered_compare takes.
struct LookupLanes {
    I lit;
    F u, v, depth;
};

// A matrix row j (m[c][j], c = 0..3) in every lane.
struct RowLanes {
    F c0, c1, c2, c3;
};

RT_SHADOW_LANES RowLanes row_lanes(const glm::mat4& m, int j) {
    return {splat(m[0][j]), splat(m[1][j]), splat(m[2][j]), splat(m[3][j])};
}

// Row j of glm's m * vec4(p, 1), the row given as row_lanes(m, j): (m0 x + m1 y) + (m2 z + m3 * 1).
RT_SHADOW_LANES F transform_row(const RowLanes& r, const V& p) {
    return (r.c0 * p.x + r.c1 * p.y) + (r.c2 * p.z + r.c3);
}

// What lookup_lanes reads of the face and the light, copied once per call into lanes: held apart from the
// results, which are floats too, so that the compiler keeps them in registers rather than reloading them after
// every store.
struct LookupConstants {
    RowLanes view_z, clip_x, clip_y, clip_w;  // rows 2 of view, 0, 1, 3 of view_projection
    bool orthographic = false;
    // Row 3 of view_projection is (0, 0, 0, 1) (orthographic: glm::ortho's row 3 times lookAt's): then w =
    // (0 x + 0 y) + (0 z + 1) is exactly 1 where the point is finite, and x / w is x; where the point is not
    // finite, 0 * inf makes w NaN, so w > 0 fails and the lane is `lit`, whose x and y are then read by nothing
    // (its u, v are replaced, its bounds tests or'ed into a mask already true). So the divisions are skipped.
    bool unit_w = false;
    float texel_slope = 0.0f, near = 0.0f, size = 0.0f;
    float normal_offset = 0.0f, bias = 0.0f, slope_bias = 0.0f, reach = 0.0f;
};

RT_SHADOW_LANES LookupConstants lookup_constants(const ShadowView& face, const ShadowMapParams& params) {
    LookupConstants c;
    const glm::mat4& m = face.view_projection;
    c.view_z = row_lanes(face.view, 2);
    c.clip_x = row_lanes(m, 0), c.clip_y = row_lanes(m, 1), c.clip_w = row_lanes(m, 3);
    c.orthographic = face.orthographic;
    c.unit_w = m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f;
    c.texel_slope = face.texel_slope, c.near = face.near, c.size = float(face.size);
    c.normal_offset = params.normal_offset, c.bias = params.bias, c.slope_bias = params.slope_bias;
    c.reach = tap_reach(params);
    return c;
}

RT_SHADOW_LANES LookupLanes lookup_lanes(const LookupConstants& c, const V& l, const V& p, const V& normal) {
    V n = select(dot(normal, l) < 0.0f, V{-normal.x, -normal.y, -normal.z}, normal);
    F texel = splat(c.texel_slope);
    if (!c.orthographic) {
        F depth = -transform_row(c.view_z, p);
        texel = c.texel_slope * (depth < 0.0f ? splat(0.0f) : depth);  // texel_width(std::max(depth, 0))
    }
    F offset = c.normal_offset * texel;
    V q{p.x + offset * n.x, p.y + offset * n.y, p.z + offset * n.z};
    F w = transform_row(c.clip_w, q);
    F x = transform_row(c.clip_x, q), y = transform_row(c.clip_y, q);
    if (!c.unit_w) x = x / w, y = y / w;
    LookupLanes out;
    out.u = 0.5f * (x + 1.0f) * c.size;
    out.v = 0.5f * (1.0f - y) * c.size;
    F depth = -transform_row(c.view_z, q);  // light_depth
    F ax = x < 0.0f ? -x : x, ay = y < 0.0f ? -y : y;
    out.lit = ~((w > 0.0f) & (ax <= 1.0f) & (ay <= 1.0f)) | (depth < c.near);
    F cosine = dot(n, l);
    cosine = cosine < 1e-4f ? splat(1e-4f) : (1.0f < cosine ? splat(1.0f) : cosine);  // std::clamp
    F tan_theta = sqrt_lanes(1.0f - cosine * cosine) / cosine;
    tan_theta = max_tan_theta < tan_theta ? splat(max_tan_theta) : tan_theta;  // std::min
    out.depth = depth - (c.bias + c.slope_bias * texel * tan_theta * c.reach);
    return out;
}

// The lookups' windows (CompareWindow's [i0, i0 + n) x [j0, j0 + n)) and whether each is the lane's whole tap
// span, inside the image by a row of whole four-texel groups: `direct` lanes compare their window row by row.
struct WindowLanes {
    I i0, j0;
    int n = 0, groups = 0;  // window side; four-texel groups per window row
    I direct;
};

RT_SHADOW_LANES WindowLanes window_lanes(const ShadowView& face, ShadowFilter filter, int r, const LookupLanes& q, F u,
                                         F v) {
    bool bilinear = filter == ShadowFilter::bilinear;
    WindowLanes w;
    w.n = 2 * r + 1 + (bilinear ? 1 : 0);
    w.groups = (w.n + 3) / 4;
    w.i0 = floor_lanes(bilinear ? u - 0.5f : u) - r;
    w.j0 = floor_lanes(bilinear ? v - 0.5f : v) - r;
    I whole = splat_int(-1);
    if (bilinear) {  // tap_span's
        I i_lo = floor_lanes((u + float(-r)) - 0.5f), i_hi = floor_lanes((u + float(r)) - 0.5f) + 1;
        I j_lo = floor_lanes((v + float(-r)) - 0.5f), j_hi = floor_lanes((v + float(r)) - 0.5f) + 1;
        whole = (i_lo == w.i0) & (i_hi == w.i0 + (w.n - 1)) & (j_lo == w.j0) & (j_hi == w.j0 + (w.n - 1));
    }
    I inside = (w.i0 >= 0) & (w.j0 >= 0) & (w.i0 + 4 * w.groups <= face.size) & (w.j0 + w.n <= face.size);
    w.direct = ~q.lit & whole & inside;
    if (w.n > CompareWindow::max_side) w.direct = splat_int(0);
    return w;
}

// Quad h's four lookups (lanes 4h .. 4h + 3) as compare_quad takes them.
RT_SHADOW_LANES QuadLookups quad_lookups(const LookupLanes& q, const F& u, const F& v, const WindowLanes& w, int h) {
    return {quarter(q.lit, h), quarter(u, h), quarter(v, h), quarter(q.depth, h),
            quarter(w.i0, h), quarter(w.j0, h), quarter(w.direct, h), w.n, w.groups};
}

// filtered_compare of every lane, lane k into result[k]: the windows found for all the lanes at once, then each
// quad's tests and taps (compare_quad).
RT_SHADOW_LANES void filtered_compare_lanes(const ShadowView& face, const ShadowMapParams& params, const LookupLanes& q,
                                            float* result) {
    int r = params.filter == ShadowFilter::none ? 0 : params.pcf_radius;
    F u = q.lit ? splat(0.0f) : q.u, v = q.lit ? splat(0.0f) : q.v;  // within [0, size] where not lit
    WindowLanes w{};  // one tap (r = 0) needs no window: compare_quad takes it in every lane
    if (r != 0) w = window_lanes(face, params.filter, r, q, u, v);
    compare_quad(face, params, r, quad_lookups(q, u, v, w, 0), result);
    if constexpr (width == 8) compare_quad(face, params, r, quad_lookups(q, u, v, w, 1), result + 4);
}

// Visibility of light `light` (one face, looked up with constants c) at the points of the width / 4 quads
// quads[0 ..], point k of quad h into out[(4 h + k) * lights].
RT_SHADOW_LANES void visibility_lanes(const ShadowView& face, const Light& light, const LookupConstants& c,
                                      const QuadPoints* quads, float* out, std::size_t lights) {
    V p = positions(quads), n = normals(quads);
    V l = light.type == LightType::directional
              ? V{splat(-light.direction.x), splat(-light.direction.y), splat(-light.direction.z)}
              : towards_point(light.position, p);
    // Into a local array first: stores through `out` might alias c's floats, which would then be reloaded.
    float result[width];
    filtered_compare_lanes(face, light.shadow, lookup_lanes(c, l, p, n), result);
    for (std::size_t k = 0; k < std::size_t(width); ++k) out[k * lights] = result[k];
}
