#include "app/report_prose.h"

#include "core/effects.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <functional>

namespace rt {

namespace {

using Json = nlohmann::json;

// report.metrics.masks.<mask>.<key>, or nullptr.
const Json* mask_metric(const Json& r, const std::string& mask, const char* key) {
    if (!r["metrics"].contains("masks")) return nullptr;
    const Json& masks = r["metrics"]["masks"];
    if (!masks.contains(mask) || !masks[mask].contains(key) || !masks[mask][key].is_number()) return nullptr;
    return &masks[mask][key];
}

// "RMSE 0.0231 over the <code>mask</code> mask (1234 pixels)", or "" when the run has no such mask.
std::string mask_rmse(const Json& r, const std::string& mask) {
    const Json* rmse = mask_metric(r, mask, "rmse");
    const Json* pixels = mask_metric(r, mask, "pixels");
    if (!rmse || !pixels) return "";
    return fmt::format("RMSE {:.4g} over the <code>{}</code> mask ({} pixels)", rmse->get<double>(), mask,
                       pixels->get<std::uint64_t>());
}

double rmse_of(const Json& r, const std::string& mask) {
    const Json* rmse = mask_metric(r, mask, "rmse");
    return rmse ? rmse->get<double>() : 0.0;
}

std::string all_rmse(const Json& r) {
    return fmt::format("RMSE {:.4g} over all pixels", r["metrics"]["all"].value("rmse", 0.0));
}

// Counter `name` of `renderer`; "raster" stands for the approximation a report compares (`check --renderer gl`
// reports gl's counters in place of the raster's); 0 when absent.
std::int64_t counter(const Json& r, const char* renderer, const char* name) {
    std::string who = renderer;
    if (who == "raster" && r.contains("approximation")) who = r["approximation"].get<std::string>();
    if (!r.contains("renderers") || !r["renderers"].contains(who)) return 0;
    const Json& c = r["renderers"][who].value("counters", Json::object());
    return c.contains(name) ? c[name].get<std::int64_t>() : 0;
}

// parameters at a JSON pointer such as "/raster/interpolation", as text; "" when absent.
std::string parameter(const Json& r, const char* pointer) {
    Json::json_pointer p(pointer);
    if (!r.contains("parameters") || !r["parameters"].contains(p)) return "";
    const Json& v = r["parameters"][p];
    return v.is_string() ? v.get<std::string>() : v.dump();
}

bool planned(const Json& report, std::string_view name) {
    const Json& effects = report["effects"];
    return std::find(effects.begin(), effects.end(), std::string(name)) != effects.end();
}

std::string paragraph(std::string_view effect, const std::string& body) {
    return fmt::format("<p class=\"effect\" data-effect=\"{}\">{}</p>\n", effect, body);
}

// 15.1: the chapter's varyings, and whether this run interpolated them as the chapter's pipeline does.
std::string texture_text(const Json& r) {
    std::string out =
        "<b>Texture mapping (section 15.1, Figure 15.1).</b> Each vertex carries texture coordinates "
        "(x<sub>t</sub>, y<sub>t</sub>); the vertex shader passes them on as varyings, they are interpolated "
        "across the triangle and the fragment shader fetches <code>texture2D(uTexUnit0, vTexCoord)</code>. In the "
        "chapter x<sub>t</sub> and y<sub>t</sub> are affine functions of the triangle's object coordinates: the "
        "texture is glued on. The rasterizer does this, filtering with a level of detail from 2x2 pixel quads "
        "(mipmapping is not part of chapter 15); the ray tracer evaluates the same texture at the exact hit "
        "point, with a footprint from ray differentials. ";
    if (parameter(r, "/raster/interpolation") == "affine")
        out += "This run interpolates the varyings affinely in screen space "
               "(<code>raster.interpolation=affine</code>), which is not how a varying is interpolated: the book "
               "shows in its chapter on varying variables and Appendix B.5 (which 15.4 cites) that only "
               "quantities affine in object coordinates divided by w interpolate correctly, so the checks of a "
               "receding surface bend. ";
    else
        out += "This run interpolates perspective-correctly, as the book's varyings are (chapter 13 and "
               "Appendix B.5, cited in 15.4), so both renderers sample the same surface point per pixel and "
               "what differs is mainly the mip level, chosen from one-pixel differences on one side and exact derivatives on the other; <code>raster.interpolation=affine</code> shows what "
               "interpolating in screen space does to the checks of a receding plane. ";
    if (r["effects"].size() > 1)
        return out + "The whole image's error here also holds the other effects' (their paragraphs split it by "
                     "mask).";
    std::string sil = mask_rmse(r, "silhouette");
    return out + "Here, with texturing the only effect: " + all_rmse(r) + (sil.empty() ? "" : ", " + sil) + ".";
}

// 15.2: the chapter's encoding, what a map cannot give, and where this run's error lies.
std::string normal_map_text(const Json& r) {
    std::string out =
        "<b>Normal mapping (section 15.2, Figure 15.2).</b> A texture's r, g, b are read as the normal: the "
        "chapter stores <code>r = normal_x/2. + .5</code> and the fragment shader recovers "
        "<code>normal_x = 2r - 1</code>. The rasterizer shades the coarse surface with that normal (the map read "
        "without sRGB decoding, in the tangent frame: x along the tangent, y along the bitangent, z along the "
        "normal, glTF's convention). ";
    if (counter(r, "truth", "triangles.fine_mesh") > 0)
        out += fmt::format(
            "For a height field the map is baked from the surface's exact gradient at "
            "<code>normal_map.resolution</code> texels and <code>normal_map.bit_depth</code> bits, and the ray "
            "tracer renders the fine displaced surface the map stands in for ({} triangles), as Figure 15.2 sets "
            "the coarse teapot beside the one shaded with normals from a high-resolution map. What a normal map "
            "cannot give is not spelled out in the chapter: the outline, parallax and self-shadowing stay those "
            "of the coarse surface. ",
            counter(r, "truth", "triangles.fine_mesh"));
    else
        out += "This scene's normal maps come with their models and have no finer geometry behind them: both "
               "renderers apply the same map, and they differ only in coverage and filtering. ";
    std::string nm = mask_rmse(r, "normal_mapped"), sil = mask_rmse(r, "silhouette");
    out += "Here: " + nm + ", " + sil + ", " + all_rmse(r) + ": ";
    out += rmse_of(r, "normal_mapped") >= rmse_of(r, "silhouette")
               ? "the error lies on the normal-mapped surface itself (parallax and shading) more than at its outline."
               : "the error lies at the outline more than on the normal-mapped surface.";
    return out;
}

// mirror_reaches (app/mirror_reach.h) as "62% ground (RMSE 0.25), 30% cube (RMSE 0.23), ...".
std::string reach_list(const Json& reaches) {
    std::string out;
    for (const Json& e : reaches)
        out += fmt::format("{}{:.1f}% at pixels that show {} (RMSE {:.4g}, {} pixels)", out.empty() ? "" : ", ",
                           100.0 * e["share"].get<double>(), e["object"].get<std::string>(), e["rmse"].get<double>(),
                           e["pixels"].get<std::uint64_t>());
    return out;
}

// 15.3: the chapter's reflect(w, n) against the form the code uses, and the environment's part of this run.
std::string environment_text(const Json& r) {
    std::string out =
        "<b>Environment cube maps (section 15.3, Figure 15.3).</b> The environment is a cube map at infinity (six "
        "square textures, a <code>samplerCube</code>), looked up by direction only; both renderers show it as the "
        "background along each uncovered pixel's primary ray. ";
    if (!planned(r, "reflection"))
        return out + "No surface of this scene is a mirror, so the environment appears only as the background, "
                     "where the two renderers read the same texels: " + all_rmse(r) + ".";
    out += "A mirror is the chapter's shader: it computes the reflected view vector B(v) = 2(v&middot;n)n - v of "
           "equation 14.1 and reads <code>textureCube(env, B(v))</code>. The chapter's listing defines its own "
           "<code>reflect(w, n) = -w + 2(w&middot;n)n</code> and calls it with the view vector v = "
           "<code>normalize(-vPosition)</code>; this tool (<code>mirror_reflect</code> in core/shading.h, and the "
           "gl renderer's GLSL) uses GLSL's built-in form <code>reflect(I, N) = I - 2(N&middot;I)N</code> with "
           "I = -v, the direction towards the surface: <code>reflect(-v, n)</code> = -v + 2(v&middot;n)n, the same "
           "vector. The chapter works in eye coordinates with an eye-space cube map; here the vectors and the cube "
           "map are in world coordinates, which the chapter allows when the point's coordinates are passed in that "
           "frame. The ray tracer traces the reflected ray, recursively through mirrors up to "
           "<code>truth.max_depth</code> segments, and where it escapes reads the environment as the scene gives it "
           "(a lat-long panorama at its own resolution, not the cube map resampled from it).";
    if (r.contains("mirror_reaches")) {
        for (const Json& e : r["mirror_reaches"])
            if (e["object"] == "environment")
                out += fmt::format(" Here {} mirror pixels see the environment, with RMSE {:.4g}: there the two "
                                   "differ by the cube map's resampling and filtering and by float rounding.",
                                   e["pixels"].get<std::uint64_t>(), e["rmse"].get<double>());
    }
    return out;
}

// 15.4: the chapter's matrices and divide, and what the tool adds (a light, the guard, visibility rays).
std::string projector_text(const Json& r) {
    std::string out =
        "<b>Projector texture mapping (section 15.4, Figures 15.4 and 15.6).</b> A slide projector is modelled by "
        "its modelview M<sub>s</sub> and projection P<sub>s</sub> (equation 15.1): "
        "(x<sub>t</sub>w<sub>t</sub>, y<sub>t</sub>w<sub>t</sub>, z<sub>t</sub>w<sub>t</sub>, w<sub>t</sub>) = "
        "B P<sub>s</sub> M<sub>s</sub> x<sub>o</sub>, with the chapter's B = <code>makeTranslation(0.5, 0.5, "
        "0.5) * makeScale(0.5, 0.5, 1)</code> taking the canonical square [-1, 1]<sup>2</sup> to the texture's "
        "unit square (z<sub>t</sub> is not used). Because of the division by w<sub>t</sub>, x<sub>t</sub> and "
        "y<sub>t</sub> are not affine in the object coordinates and would be interpolated wrongly as varyings, "
        "but x<sub>t</sub>w<sub>t</sub>, y<sub>t</sub>w<sub>t</sub> and w<sub>t</sub> are (Appendix B.5): the "
        "rasterizer interpolates the vec4 and divides per fragment (<code>texture2DProj</code>). The chapter adds "
        "a diffuse term for Figure 15.4; here the projector is a light at its position whose colour is its "
        "intensity times the projected texel (bilinear, black outside the slide), falling off as "
        "1/d<sup>2</sup> and reflected as k<sub>d</sub> max(0, n&middot;l). Beyond the chapter: points behind "
        "the projector (w<sub>t</sub> &le; 0) get nothing, and the ray tracer casts a visibility ray to the "
        "projector, which the chapter's shader does not have: it projects through occluders (mask "
        "<code>projector_occluded</code>). ";
    if (parameter(r, "/projectors/0/divide") == "per_vertex")
        out += "This run divides per vertex (<code>projectors.0.divide=per_vertex</code>), what the chapter warns "
               "against: the projected image bends along the triangles' diagonals. ";
    std::string lit = mask_rmse(r, "projector_lit"), occluded = mask_rmse(r, "projector_occluded");
    return out + "Here: " + lit + ", " + occluded + ", " + all_rmse(r) + ".";
}

// The mirror's error by what it reflects, and which surface dominates.
std::string reach_sentence(const Json& r) {
    if (!r.contains("mirror_reaches") || r["mirror_reaches"].empty()) return "";
    const Json& top = r["mirror_reaches"][0];
    return fmt::format(" Of the mirror mask's squared error, {}: the reflection of {} dominates.",
                       reach_list(r["mirror_reaches"]), top["object"].get<std::string>());
}

// 15.5.1 when no cube map was rendered: the mirrors saw only the environment.
std::string mirror_without_passes(const Json& r) {
    return "<b>Mirrors that see only the environment (section 15.5.1 not needed; the lookup of section 15.3).</b> No mirror of this scene has "
           "other geometry to reflect, so no cube map was rendered (<code>passes.reflection</code> = 0): the "
           "mirrors look the environment (or the background colour) up directly with the 15.3 shader, and "
           "reflection mapping's single-viewpoint error (Figure 15.9) cannot arise. Here: " +
           mask_rmse(r, "mirror") + ".";
}

// 15.5.1: the chapter's six passes from the mirror's centre, its caveat, and this run's split of the error.
std::string reflection_text(const Json& r) {
    std::int64_t faces = counter(r, "raster", "passes.reflection");
    if (faces == 0) return mirror_without_passes(r);
    std::string out = fmt::format(
        "<b>Reflection mapping (section 15.5.1, Figures 15.7 to 15.9).</b> A multipass technique: for each mirror "
        "the rasterizer first renders the rest of the scene from the mirror's centre (the probe: the centre of "
        "its bounds, or <code>reflection.probe</code>) into six square images with 90-degree fields of view, "
        "looking right, left, up, down, front and back (written as "
        "<code>reflection_map_&lt;index&gt;_&lt;object&gt;.exr</code>, faces +x, -x, +y, -y, +z, -z; here {} "
        "faces of {} texels square), turns them into a cube map and shades the mirror with 15.3's cube-map "
        "shader along <code>reflect(-v, n)</code>. The ray tracer traces the reflected ray from each exact "
        "surface point. As the chapter says, this is not quite right: the cube map is the scene seen from one "
        "point, while a true reflection needs the reflected ray of every point (Figure 15.9), so a surface is "
        "drawn in the wrong place on the mirror the nearer it is; the mirror is not in its own map. ",
        faces, parameter(r, "/reflection/cube_size"));
    if (parameter(r, "/reflection/mode") == "box_projected")
        out += "This run uses <code>reflection.mode=box_projected</code> (not in the chapter): the reflected ray "
               "is intersected with a box proxy and the direction from the probe to that point looked up, exact "
               "for surfaces on the box and still wrong for objects inside it. ";
    return out + "Here: " + mask_rmse(r, "mirror") + "." + reach_sentence(r);
}

// "6 depth passes (map sizes 1024)": the raster's counter and the shadow-casting lights' map sizes.
std::string shadow_passes(const Json& r) {
    std::string sizes;
    for (const Json& light : r["parameters"].value("lights", Json::array()))
        if (light.value("cast_shadows", false) && light.contains("shadow"))
            sizes += (sizes.empty() ? "" : ", ") + light["shadow"].value("map_size", Json()).dump();
    return fmt::format("{} depth passes (map size {} texels square)", counter(r, "raster", "passes.shadow"), sizes);
}

// 15.5.2: the chapter's two passes, z_t against the tool's linear depth, and this run's boundary error.
std::string shadow_text(const Json& r) {
    std::string out =
        "<b>Shadow mapping (section 15.5.2, Figures 15.10 and 15.11).</b> The first pass renders the scene from "
        "the light with its P<sub>s</sub> M<sub>s</sub> into a depth texture (the chapter's FBO): a perspective "
        "frustum for a spot light, a cube of six 90-degree frusta for a point light (the chapter places one "
        "camera at the point light), an orthographic box fitted to the scene for a directional light; written "
        "as <code>shadow_map_&lt;index&gt;_&lt;light&gt;.exr</code>. The second pass projects each point into "
        "the light's image as 15.4's projector does and compares its light depth with the stored one: lit when "
        "they agree within a small tolerance. The chapter stores z<sub>t</sub>, the depth after the division by "
        "w<sub>t</sub>; this tool stores linear depth (distance along the light's view axis, scene units) and "
        "compares linear depths, so its tolerance (constant, slope-scaled and normal-offset bias) is in scene "
        "units and the same at every distance. Filtering over the texels around the point "
        "(percentage-closer filtering) is not in the chapter. The ray tracer casts a shadow ray from the exact "
        "hit point to each light. Too small a tolerance gives false self-shadowing (acne), too large a one "
        "light leaking at contacts (peter-panning); the map's finite resolution makes edges blocky. ";
    out += "Here: " + shadow_passes(r) + "; " + mask_rmse(r, "shadow_boundary") + ", " + mask_rmse(r, "shadow") +
           ", " + all_rmse(r) + ": ";
    out += rmse_of(r, "shadow_boundary") > rmse_of(r, "shadow")
               ? "the error is concentrated in the band along the shadow edges."
               : "the error is larger over the shadowed pixels than in the band along the shadow edges.";
    return out;
}

using Explainer = std::function<std::string(const Json&)>;

// Indexed by Effect (core/effect_kind.h): one explainer per row of the effect table.
const std::array<Explainer, effect_count>& explainers() {
    static const std::array<Explainer, effect_count> table = {texture_text,   normal_map_text, environment_text,
                                                              projector_text, reflection_text, shadow_text};
    return table;
}

} // namespace

std::vector<EffectParagraph> effect_paragraphs(const nlohmann::json& report) {
    std::vector<EffectParagraph> out;
    for (const EffectInfo& e : effect_table)
        if (planned(report, e.name))
            out.push_back({std::string(e.name), paragraph(e.name, explainers()[std::size_t(e.effect)](report))});
    return out;
}

} // namespace rt
