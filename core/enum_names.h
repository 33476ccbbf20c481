// One name table per enum that a scene file names (docs/scene-format.md). The schema's allowed values, the
// scene reader, the glTF reader and writer and every to-text conversion use the same table, so a value added
// to an enum and its name cannot drift apart, and no reader falls back silently to a default.
#pragma once

#include "core/effect_kind.h"
#include "core/error.h"
#include "core/height_field.h"
#include "core/scene.h"
#include "core/shapes.h"
#include "core/texture.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rt {

template <class E>
struct EnumName {
    E value;
    const char* name;
};

// In the order the schema lists them in its messages and docs/scene-format.md in its tables.
inline constexpr std::array<EnumName<Filter>, 3> filter_names{
    {{Filter::trilinear, "trilinear"}, {Filter::bilinear, "bilinear"}, {Filter::nearest, "nearest"}}};
inline constexpr std::array<EnumName<Filter>, 2> environment_filter_names{  // no mipmaps in a cube map (15.3)
    {{Filter::bilinear, "bilinear"}, {Filter::nearest, "nearest"}}};
inline constexpr std::array<EnumName<Wrap>, 3> wrap_names{
    {{Wrap::repeat, "repeat"}, {Wrap::clamp, "clamp"}, {Wrap::mirror, "mirror"}}};
inline constexpr std::array<EnumName<NormalSpace>, 2> normal_space_names{
    {{NormalSpace::tangent, "tangent"}, {NormalSpace::object, "object"}}};
inline constexpr std::array<EnumName<HeightPattern>, 3> height_pattern_names{
    {{HeightPattern::bumps, "bumps"}, {HeightPattern::sinusoid, "sinusoid"}, {HeightPattern::image, "image"}}};
inline constexpr std::array<EnumName<ShapeType>, 3> shape_type_names{
    {{ShapeType::plane, "plane"}, {ShapeType::box, "box"}, {ShapeType::sphere, "sphere"}}};
inline constexpr std::array<EnumName<LightType>, 3> light_type_names{
    {{LightType::point, "point"}, {LightType::spot, "spot"}, {LightType::directional, "directional"}}};
inline constexpr std::array<EnumName<ShadowFilter>, 3> shadow_filter_names{
    {{ShadowFilter::pcf, "pcf"}, {ShadowFilter::bilinear, "bilinear"}, {ShadowFilter::none, "none"}}};
inline constexpr std::array<EnumName<ProjectorDivide>, 2> projector_divide_names{
    {{ProjectorDivide::per_fragment, "per_fragment"}, {ProjectorDivide::per_vertex, "per_vertex"}}};
inline constexpr std::array<EnumName<Interpolation>, 2> interpolation_names{
    {{Interpolation::perspective, "perspective"}, {Interpolation::affine, "affine"}}};
inline constexpr std::array<EnumName<ReflectionMode>, 2> reflection_mode_names{
    {{ReflectionMode::single_viewpoint, "single_viewpoint"}, {ReflectionMode::box_projected, "box_projected"}}};
inline constexpr std::array<EnumName<TruthTextureFilter>, 2> truth_texture_filter_names{
    {{TruthTextureFilter::match, "match"}, {TruthTextureFilter::reference, "reference"}}};
inline constexpr std::array<EnumName<PixelFilter>, 3> pixel_filter_names{
    {{PixelFilter::box, "box"}, {PixelFilter::gaussian, "gaussian"}, {PixelFilter::blackman_harris, "blackman_harris"}}};
inline constexpr std::array<EnumName<Evaluator>, 2> evaluator_names{
    {{Evaluator::approx, "approx"}, {Evaluator::exact, "exact"}}};

// The names of a table, in its order (the schema's allowed values).
template <class E, std::size_t N>
std::vector<std::string> names_of(const std::array<EnumName<E>, N>& table) {
    std::vector<std::string> out;
    for (const EnumName<E>& e : table) out.emplace_back(e.name);
    return out;
}

// The value named `name`, or nothing when the table has no such name.
template <class E, std::size_t N>
std::optional<E> find_enum(const std::array<EnumName<E>, N>& table, std::string_view name) {
    for (const EnumName<E>& e : table)
        if (name == e.name) return e.value;
    return std::nullopt;
}

// The value named `name`, which the schema has already checked: an unknown name here is a bug (exit 5).
template <class E, std::size_t N>
E enum_of(const std::array<EnumName<E>, N>& table, std::string_view name) {
    std::optional<E> e = find_enum(table, name);
    RT_CHECK(e.has_value());
    return *e;
}

// The name of `value` in `table`.
template <class E, std::size_t N>
const char* name_of(const std::array<EnumName<E>, N>& table, E value) {
    for (const EnumName<E>& e : table)
        if (e.value == value) return e.name;
    RT_CHECK(false);
    return "";
}

} // namespace rt
