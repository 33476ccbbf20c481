// The gl renderer: chapter 15's techniques as GLSL (gl/shaders/, one file per technique) through OpenGL 3.3
// core on EGL without a window; Mesa's llvmpipe where there is no GPU (DESIGN.md, "Three renderers").
// It renders the same Scene with the same EffectPlan, matrices and pixel centres as render_raster
// (raster/raster.h); only the GPU's rasterization rules, derivatives, mip selection and filtering differ.
#pragma once

#include "gl/context.h"

#include "core/effect_plan.h"
#include "core/scene.h"

#include <string>

namespace rt {

// Renders `scene` on the GL context of `device` (gl/context.h: "auto" or an EGL device index).
// Output as render_raster: linear RGB in image.rgba (alpha 1 where covered, 0 for background) and, with `aovs`,
// the AOVs "depth", "normal", "object_id", "uv"; rows top to bottom (flipped on readback, gl/resources.h
// read_back). Without `aovs` the main pass has one colour target instead of three: the comparisons read the
// colour alone, so run, check and sweep ask for none (the AOVs cost llvmpipe about a sixth of the main pass).
// Passes, each the wall-clock time around glFinish: {"shadow"} (the depth passes of 15.5.2, all lights), then
// {"reflection"} (six cube faces per mirror that sees geometry, 15.5.1), then {"main"}; only those the plan
// calls for. Counters: "passes.main", "passes.shadow", "passes.reflection" as render_raster's,
// "triangles.submitted" (main pass), "gl.gpu_us.<pass>" (GL_TIME_ELAPSED of the pass, microseconds; absent when the
// driver reports more than the wall clock, as llvmpipe does for depth-only passes), "gl.cpu_us.<pass>" (the
// process's CPU time during the pass, the driver's threads included: on llvmpipe the pass's work), and
// "gl.upload_us", "gl.compile_us", "gl.readback_us" (not part of any pass; compile is the time the render's
// programs took to compile and link when this process first built them: a later render reuses them).
// total_ms covers everything, uploads, compilation and readback included.
// Throws InputError when no context can be made (key "--gl-device") or a size exceeds the GL's limits
// (naming the scene key), std::logic_error with the info log when a shader does not compile.
RenderResult render_gl(const Scene& scene, const EffectPlan& plan, const std::string& device = "auto",
                       bool aovs = true);

// The context `device` runs on (made on first use), for reports.
const gl::GlInfo& gl_info(const std::string& device = "auto");

} // namespace rt
