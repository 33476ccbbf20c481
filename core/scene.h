// Scene: plain data, the output of loading and the input of everything else (STYLE.md habit 1).
// Objects are linked by integer ids into the vectors of Scene.
//
// Space: world space is right-handed, y up; the camera looks down -z of its own frame (the chapter's
// conventions). Lengths are in scene units, angles in degrees where the name says `_deg`.
// All geometry is stored already transformed to world space and triangulated, so the rasterizer and the ray
// tracer see exactly the same triangles.
#pragma once

#include "core/cubemap.h"
#include "core/effect_kind.h"
#include "core/texture.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rt {

struct Camera {
    glm::vec3 eye{0.0f, 1.0f, 5.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_deg = 45.0f;  // vertical field of view, degrees, in (0, 180)
    float near = 0.1f;        // distance to the near plane along the view direction, > 0
    float far = 100.0f;       // distance to the far plane, > near
    int width = 512;          // image size in pixels
    int height = 512;
};

enum class NormalSpace { tangent, object };  // the frame a normal map's vectors are given in (15.2)

// Chapter 14's material: diffuse k_d (times the texture, when there is one), Blinn-Phong specular k_s with
// exponent `shininess`, ambient = ambient_light * k_d. Colours are linear RGB.
struct Material {
    std::string name;
    glm::vec3 diffuse{0.8f, 0.8f, 0.8f};
    int diffuse_texture = -1;  // index into Scene::textures, -1 for none
    Sampler sampler;           // how diffuse_texture is filtered and wrapped
    glm::vec3 specular{0.0f};
    float shininess = 32.0f;   // Blinn-Phong exponent, >= 0
    bool double_sided = true;  // back faces are shaded with the flipped normal
    // A perfect mirror (15.3, 15.5.1): its colour is `reflectance` times the radiance seen along
    // reflect(-v, n) (eq. 14.1); the raster side looks it up in a cube map, the truth traces the ray.
    bool mirror = false;
    glm::vec3 reflectance{1.0f};
    // Normal mapping (15.2, glTF 2.0 material.normalTexture): the texel's rgb, read as stored (no sRGB
    // decoding), decodes to n = 2 rgb - 1; its x and y are multiplied by normal_scale and n is renormalised.
    //   tangent: n is in the tangent frame (T, B, N) of the surface, T = Mesh::tangents.xyz,
    //            B = cross(N, T) * tangents.w, N the interpolated normal (core/normal_map.h);
    //   object:  n is in the object space of the mesh (Mesh::object_normal_matrix takes it to world space).
    int normal_texture = -1;      // index into Scene::textures, -1 for none
    Sampler normal_sampler;       // how normal_texture is filtered and wrapped
    float normal_scale = 1.0f;    // glTF normalTexture.scale
    NormalSpace normal_space = NormalSpace::tangent;
};

// A triangle mesh in world space. normals, uvs and tangents are per vertex (same size as positions) or empty.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   // unit length, world space
    std::vector<glm::vec2> uvs;       // texture space of texture.h (v = 0 at the image's top row)
    // glTF TANGENT: xyz the unit world-space direction of increasing u (dP/du made orthogonal to the normal),
    // w = +1 or -1 the handedness: bitangent = cross(normal, xyz) * w points along -dP/dv (towards v = 0,
    // the image's "up", glTF's green channel). Supplied by glTF or generated (core/tangents.h).
    std::vector<glm::vec4> tangents;
    std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise seen from the front
    int material = 0;                 // index into Scene::materials
    int object_id = 0;                // the scene object this mesh came from (AOV "object_id")
    bool casts_shadows = true;        // false: invisible to shadow maps and shadow rays (glTF alpha-blended
                                      // surfaces, e.g. a light's gizmo around the light itself)
    glm::mat3 object_normal_matrix{1.0f};  // object-space normals to world space (object-space normal maps)
};

// Height fields (section 15.2, Figure 15.2): the ground truth of normal mapping. A height field names a
// displacement h(u, v) of a flat rectangle (core/height_field.h gives h, its gradient and the geometry built from
// it). The scene holds only these parameters; each renderer builds its own geometry from them as its own timed
// pass (core/height_field.h with_height_field_geometry): the raster the coarse rectangle with a normal map baked
// from the exact gradient, the truth the fine displaced mesh.
//   sinusoid: A sin(2 pi f u) sin(2 pi f v)          (f periods per side, h in [-A, A])
//   bumps:    A sin^2(pi f u) sin^2(pi f v)          (f x f smooth round bumps, h in [0, A])
//   image:    A g(u, v), g the grey image (values as stored, usually [0, 1]) interpolated by Catmull-Rom
//             splines through its texel centres (texture.h's uv convention, clamped at the borders): C1, so
//             the fine mesh's normals and the baked map both come from an exact, continuous gradient
//             (bilinear interpolation's gradient jumps at every texel edge)
enum class HeightPattern { sinusoid, bumps, image };

// A grey image as heights: width x height values, top row (v = 0) first.
struct HeightImage {
    int width = 0;
    int height = 0;
    std::vector<float> values;
};

struct HeightFieldParams {
    glm::vec2 size{4.0f, 4.0f};     // object space, scene units
    HeightPattern pattern = HeightPattern::bumps;
    float amplitude = 0.1f;         // scene units, >= 0
    float frequency = 4.0f;         // per side of the rectangle, > 0 (sinusoid, bumps)
    HeightImage image;              // pattern image: the grey heights g
    int subdivisions = 1;           // of the coarse (raster) mesh, per side
    int fine_subdivisions = 256;    // of the fine (truth) mesh, per side: 2 n^2 triangles
    int map_resolution = 256;       // texels per side of the baked normal map
    int bit_depth = 8;              // 8 or 16 bits per channel
};

// One height-field object of the scene.
struct HeightField {
    std::string name;                  // the object's
    HeightFieldParams params;
    glm::mat4 object_to_world{1.0f};   // the object's placement
    int material = 0;                  // index into Scene::materials: the object's own
    int object_id = 0;
    Filter normal_filter = Filter::bilinear;  // how the raster filters the baked map (normal_map.filter)
};

// What a renderer's own geometry for the height fields cost (core/height_field.h), recorded by
// with_height_field_geometry in the scene it returns: the raster reports it as pass "normal_map_bake" and counter
// normal_map.baked_texels, the truth as pass "fine_mesh" and counter triangles.fine_mesh. Zero in a scene as
// loaded, and in one without height fields.
struct GeometryBuild {
    double normal_map_bake_ms = 0.0;
    std::uint64_t baked_texels = 0;
    double fine_mesh_ms = 0.0;
    std::uint64_t fine_mesh_triangles = 0;
    std::vector<int> height_field_objects;  // object ids whose meshes were built from height fields, ascending
    // The raster's coarse meshes, each with the height field it came from (for 15.2's exact evaluator in the
    // raster: the shading normal from h's gradient at the fragment's uv instead of the baked map).
    struct CoarseMesh {
        int mesh = 0;                      // index into Scene::meshes
        HeightFieldParams params;
        glm::mat4 object_to_world{1.0f};   // the height field's placement (its normal matrix takes height_normal)
    };
    std::vector<CoarseMesh> coarse_meshes;  // in Scene::meshes order
};

enum class LightType { point, spot, directional };  // KHR_lights_punctual's three kinds

// How a shadow-map lookup turns depth comparisons into a visibility factor (15.5.2):
//   none:     one comparison at the nearest texel (the chapter's hard test);
//   pcf:      percentage-closer filtering: the mean of the nearest-texel comparisons over a
//             (2 pcf_radius + 1)^2 block of texels;
//   bilinear: as pcf, but each tap is the 2x2 bilinear-weighted comparison GPUs do (sampler2DShadow).
enum class ShadowFilter { none, pcf, bilinear };

// Parameters of one light's shadow map (15.5.2), per light (STYLE.md habit 2). Depths are linear distances along
// the light's view axis, in scene units. A point is lit by the map when
//   stored depth >= depth(p + n_offset) - tolerance,
//   tolerance = bias + slope_bias * texel * min(tan(theta), 20) * reach,
//   reach     = 1 (filter none), 1 + pcf_radius (pcf), 1.5 + pcf_radius (bilinear): how far the compared texels are,
//   n_offset  = normal_offset * texel * n (n turned towards the light),
// with theta the angle between the surface normal and the light direction and `texel` the world-space width of
// one shadow-map texel at the point's depth.
struct ShadowMapParams {
    int map_size = 1024;          // texels per side of the depth map (of each cube face for a point light)
    float bias = 0.002f;          // constant depth tolerance, scene units
    float slope_bias = 1.0f;      // slope-scaled tolerance, in texels of depth per unit of tan(theta)
    float normal_offset = 0.5f;   // lookup point moved along the normal, in texels
    int pcf_radius = 1;           // pcf / bilinear: taps at -r..r texels in x and y
    ShadowFilter filter = ShadowFilter::pcf;
    float near = 0.0f;            // spot/point: near plane distance, scene units; 0 = fitted to the scene's bounds
};

// A punctual light (KHR_lights_punctual semantics). Irradiance at a point at distance d:
//   point, spot:  intensity * color / d^2  (spot: times the glTF cone falloff between inner and outer angle)
//   directional:  intensity * color, arriving along `direction`
struct Light {
    std::string name;
    LightType type = LightType::point;
    glm::vec3 position{0.0f, 5.0f, 0.0f};    // world space; unused for directional
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit, world space, the way the light travels; spot and directional
    glm::vec3 color{1.0f};                   // linear RGB
    float intensity = 25.0f;                 // point/spot: candela-like (irradiance at distance 1); directional: lux-like
    float inner_cone_deg = 0.0f;             // spot: full intensity inside this angle from `direction`
    float outer_cone_deg = 45.0f;            // spot: zero outside this angle
    bool cast_shadows = false;               // shadow mapping (15.5.2) vs shadow rays for this light
    ShadowMapParams shadow;                  // its shadow map, when cast_shadows
};

// Projector texture mapping (section 15.4): a slide projector that throws `image` into the scene.
// Its frame is a camera's (looks down -z from `position` towards `target`, `up` in the image's up direction),
// with vertical field of view fov_y_deg and width / height = aspect. The chapter's mapping of a world point x:
//   (x_t w_t, y_t w_t, z_t w_t, w_t) = B P_s M_s x,  B = translate(0.5) scale(0.5) (from [-1,1] to [0,1]),
// (x_t, y_t) in [0,1]^2 inside the frustum (y_t = 1 at the image's top row; texture v = 1 - y_t); w_t > 0 in
// front of the projector. Lighting (core/shading.h): the projector is a point light at `position` whose
// radiant colour is intensity * texel(x_t, y_t) (linear RGB, bilinear at level 0, black outside [0,1]^2),
// falling off as 1 / d^2 and diffusely reflected (k_d max(0, n.l)): Figure 15.4's "modulated by diffuse
// lighting".
enum class ProjectorDivide {
    per_fragment,  // the chapter's texture2DProj: the vec4 varying is interpolated, then divided by w_t
    per_vertex,    // the wrong method the chapter warns about: divided at the vertices, the quotient interpolated
};

struct Projector {
    std::string name;
    glm::vec3 position{0.0f, 4.0f, 4.0f};  // world space
    glm::vec3 target{0.0f, 0.0f, 0.0f};    // world space, a point it looks at (never equal to position)
    glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, world space, not parallel to target - position
    float fov_y_deg = 30.0f;               // vertical field of view, degrees, in (0, 180)
    float aspect = 1.0f;                   // width / height of the projected image, > 0
    int image = -1;                        // index into Scene::textures
    float intensity = 10.0f;               // radiant intensity per unit texel value (irradiance at distance 1)
    ProjectorDivide divide = ProjectorDivide::per_fragment;  // raster side only
    // Raster side only: true shows the unguarded shader's back-projection where w_t < 0 (the image seen
    // through the projector's centre, mirrored); false (default) gives those points nothing, as the truth does.
    bool back_projection = false;
};

// At most this many projectors per scene (the raster side keeps one projected colour per projector on the stack).
constexpr std::size_t max_projectors = 8;

enum class Interpolation { perspective, affine };  // section 15.1 / 13.3: varyings in screen space

struct RasterParams {
    Interpolation interpolation = Interpolation::perspective;
    // Pixels per side of a tile rendered by one task. 64, llvmpipe's tile: on ../shared/perf/glscene.json at 1024²
    // (2 threads, 2026-12-18) the 2048² shadow pass took 0.88x its time at 32 and the main pass 0.97x; a tile's
    // size changes no pixel (each is shaded alone, its triangles in scene order).
    int tile_size = 64;
};

// How a mirror's reflection map is made and looked up (section 15.5.1), scene-wide: every mirror object gets
// its own cube map with these parameters. Positions are world space, lengths scene units.
//   single_viewpoint: the chapter's lookup, the cube map read along B(v) = reflect(-v, n) as if every
//                     mirror point sat at the probe (Figure 15.9's error);
//   box_projected:    parallax-corrected (Lagarde and Zanuttini 2012): the reflected ray from the fragment's
//                     position is intersected with the box proxy, and the map read along probe -> that point.
enum class ReflectionMode { single_viewpoint, box_projected };

struct ReflectionParams {
    int cube_size = 256;           // texels per cube face side
    float near = 0.01f;            // near plane of the six face views, scene units (> 0)
    bool has_probe = false;        // false: the probe is the centre of the mirror object's world bounds
    glm::vec3 probe{0.0f};         // the cube map's viewpoint when has_probe (every mirror uses it)
    ReflectionMode mode = ReflectionMode::single_viewpoint;
    bool has_proxy = false;        // false: the proxy box is the bounds of the scene's non-mirror geometry
    glm::vec3 proxy_min{0.0f}, proxy_max{0.0f};  // box_projected: the box the reflected rays are clipped to
};

// How the truth filters a texture (15.1): `match` as the material's sampler does at the footprint's LOD (so that
// 15.1's comparison isolates the raster's own LOD and interpolation), `reference` the texture's mean over the
// pixel's exact footprint (core/texture_reference.h), the ideal that every filter can be ranked against.
enum class TruthTextureFilter { match, reference };

// The supersampled truth's pixel reconstruction filter (core/pixel_filter.h).
enum class PixelFilter { box, gaussian, blackman_harris };

struct TruthParams {
    // Ray segments per path, the primary ray included: 1 = primary rays only, 4 = up to three mirror bounces
    // (15.3 truth). A path still on a mirror after max_depth segments returns black.
    int max_depth = 4;
    TruthTextureFilter texture_filter = TruthTextureFilter::match;
    // The anti-aliased reference (core/pixel_filter.h, raytrace/supersampled.h): radiance samples per pixel
    // (1 = none: the truth is the pixel-centre one alone), their filter, its radius in pixels (0 = the filter's
    // default) and the seed of the samples' per-pixel rotation.
    int samples_per_pixel = 1;
    PixelFilter pixel_filter = PixelFilter::box;
    float pixel_filter_radius = 0.0f;
    std::uint32_t seed = 0;
};

// How an error maps onto the heat map's colour scale: linear over [0, heatmap_max], or log10 over [1e-4, 1].
enum class HeatmapScale { linear, log };

struct CompareParams {
    float threshold = 1e-3f;    // a pixel is "over" when any RGB channel's |error| exceeds this (idiff's failthresh)
    float heatmap_max = 0.1f;   // error mapped to the top of the heat map's colour scale, fixed per run
    HeatmapScale heatmap_scale = HeatmapScale::linear;  // `run --heatmap-scale`; log ignores heatmap_max
};

struct Scene {
    std::string name;            // e.g. "fig15_1_basic_texturing"
    std::string source_path;     // the file it was loaded from
    Camera camera;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Mesh> meshes;
    std::vector<HeightField> height_fields;  // 15.2: built into meshes by each renderer, not by the loader
    std::vector<std::string> object_names;  // by object_id
    std::vector<Light> lights;
    std::vector<Projector> projectors;  // 15.4
    glm::vec3 ambient{0.05f};     // ambient light, linear RGB
    glm::vec3 background{0.0f};  // colour of pixels that hit nothing, when there is no environment
    Environment environment;     // 15.3: an environment at infinity, or none (environment.present())
    GeometryBuild built;         // 15.2: what building one renderer's height-field geometry cost (none as loaded)
    RasterParams raster;
    EvaluatorChoice raster_evaluators;  // effects.<name>.evaluator: the raster's evaluator per effect (approx
                                        // by default; exact only for EffectInfo::mixable effects)
    ReflectionParams reflection;  // 15.5.1, raster only
    TruthParams truth;
    CompareParams compare;
    nlohmann::json resolved;      // the fully resolved scene document (defaults and overrides), for reports
};

// View and projection matrices of the camera: GL conventions, clip space z in [-w, w].
glm::mat4 view_matrix(const Camera& c);
glm::mat4 projection_matrix(const Camera& c);
inline glm::mat4 view_projection(const Camera& c) { return projection_matrix(c) * view_matrix(c); }

// Triangles of the scene's meshes, and of each height field's coarse rectangle (what the raster draws; the truth's
// fine meshes are its counter triangles.fine_mesh).
std::size_t triangle_count(const Scene& s);

// What a light's shadow map or shadow rays see: the scene's meshes that cast shadows (Mesh::casts_shadows),
// the others emptied of triangles, with the materials; no textures, lights or resolved document. Call it on a
// renderer's geometry (core/height_field.h): shadow maps then see the raster's coarse meshes and shadow rays the
// truth's fine ones.
bool all_meshes_cast_shadows(const Scene& s);
Scene shadow_casters(const Scene& s);

} // namespace rt
