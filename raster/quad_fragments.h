// The four fragments of a 2x2 quad that one triangle covers entirely, computed four lanes at once: what
// make_fragment (fragment.h) derives per pixel from the triangle's interpolation equations (interpolate.h), the
// varying weights, eye depth, world position, uv and the unit shading normal, and the quad's uv derivatives.
// Each lane does make_fragment's double and float operations in the same order, so the results are the same bits;
// the quad pays two vector divisions (the pixel centres, the eye depth) where make_fragment pays two per pixel.
#pragma once

#include "core/scene.h"
#include "raster/assembly.h"
#include "raster/interpolate.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rt::raster {

// Lane k is pixel (qx + (k & 1), qy + (k >> 1)): top-left, top-right, bottom-left, bottom-right.
struct QuadLanes {
    glm::dvec3 w[4];         // varying weights (interpolate.h varying_weights)
    float eye_depth[4];      // scene units along the view axis
    glm::vec3 world[4];      // world-space position
    glm::vec3 normal[4];     // unit interpolated normal, turned towards the eye when `double_sided`
    glm::vec2 uv[4];         // texture space
    UvDerivatives duv;       // the quad's uv differences (interpolate.h quad_uv_derivatives), texture space per pixel
};

// The NDC of a quad's pixel centres: x of its two columns, y of its two rows (core/camera_rays.h pixel_to_ndc).
struct QuadCentres {
    double x[2], y[2];
};

QuadCentres quad_centres(int qx, int qy, const PixelGrid& grid);

// pixel_to_ndc of the centres of a rectangle's columns and rows, computed once per tile (two divisions per column
// and row) rather than once per quad: the same bits.
class PixelCentres {
public:
    // Holds the columns and rows of the quads that cover `rect` (even x0, y0 through odd x1, y1).
    void set(const PixelRect& rect, const PixelGrid& grid);
    QuadCentres quad(int qx, int qy) const {
        std::size_t i = std::size_t(qx - x0_), j = std::size_t(qy - y0_);
        return {{x_[i], x_[i + 1]}, {y_[j], y_[j + 1]}};
    }

private:
    int x0_ = 0, y0_ = 0;
    std::vector<double> x_, y_;
};

// Fills `out` for the quad with pixel centres `centres` of triangle `t` (set up as `s`), seen from `eye`, and
// returns true; returns false (out then undefined) where make_fragment would take another road for some lane: a
// triangle degenerate in double (the snapped fall-back of screen_barycentrics), or an interpolated normal without
// a usable length (the face normal). A normal-mapped mesh is not for this function: its normal is the map's. With
// `weights` false, out.w is left unset (a quad shaded at once, whose weights nothing reads).
bool quad_lanes(const TriangleSetup& s, const TriangleRef& t, const QuadCentres& centres, Interpolation mode,
                glm::vec3 eye, bool double_sided, QuadLanes& out, bool weights = true);

// One whole quad for quad_lanes_many: quad_lanes' own arguments and where its lanes go.
struct QuadInput {
    const TriangleSetup* setup = nullptr;
    const TriangleRef* triangle = nullptr;
    const QuadCentres* centres = nullptr;
    bool double_sided = false;
    QuadLanes* out = nullptr;
};

// quad_lanes(*in[j].setup, *in[j].triangle, *in[j].centres, mode, eye, in[j].double_sided, *in[j].out, false) for
// each j < count (at most 32), bit j of the result its return value: the same bits, in one loop whose quads'
// chains of divisions and square roots overlap. With AVX2 (and max_lanes 8), two successive quads of one triangle
// share 8 lanes for their float arithmetic; max_lanes 4 keeps to one quad at a time (for the tests).
std::uint32_t quad_lanes_many(const QuadInput* in, std::size_t count, Interpolation mode, glm::vec3 eye,
                              int max_lanes = 8);

struct FragmentBatch;  // fragment.h

// What the four fragments of a quad share besides their triangle: the quad's top-left pixel (even qx, qy), the
// mesh's material and object, the triangle's index in the batch's `triangles`.
struct QuadStamp {
    int qx = 0, qy = 0;
    int material = 0, object_id = 0;
    std::uint32_t corners = 0;
};

// quad_lanes' four fragments appended to `batch` at batch.gathered (advanced by 4), each entry what
// FragmentBatch::push of make_fragment's fragment writes, pixels (qx + (k & 1), qy + (k >> 1)); false, appending
// nothing, where quad_lanes returns false.
bool append_quad_lanes(const TriangleSetup& s, const TriangleRef& t, const QuadCentres& centres, Interpolation mode,
                       glm::vec3 eye, bool double_sided, const QuadStamp& stamp, FragmentBatch& batch);

} // namespace rt::raster
