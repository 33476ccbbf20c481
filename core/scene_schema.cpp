// The scene document's schema as tables of fields (one table per section), and the walk that checks a
// document against them and fills in the defaults. A section that fills a struct is a list of bindings
// (member(key, &Struct::member, check)): the same list gives the fields, with the struct's defaults, and the
// reader of the resolved section. docs/scene-format.md documents the same tables.
#include "core/scene_schema.h"

#include "core/effects.h"
#include "core/enum_names.h"
#include "core/height_field.h"
#include "core/input_limits.h"
#include "core/scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <type_traits>
#include <vector>

namespace rt {

namespace {

using json = nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& message) { throw KeyError(path, message); }

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string number_text(double x) {
    json j = x;
    if (x == std::floor(x) && std::abs(x) < 1e15) j = (long long)x;
    return j.dump();
}

// --- ranges ----------------------------------------------------------------------------------------------

constexpr double inf = std::numeric_limits<double>::infinity();

// An interval of allowed numbers; open ends exclude the bound.
struct Range {
    double lo = -inf, hi = inf;
    bool lo_open = false, hi_open = false;

    bool contains(double x) const {
        return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    }
    std::string text() const {
        if (hi == inf) return std::string(lo_open ? "> " : ">= ") + number_text(lo);
        if (lo == -inf) return std::string(hi_open ? "< " : "<= ") + number_text(hi);
        return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
               (hi_open ? ")" : "]");
    }
};

const Range any_number{};
const Range positive{0.0, inf, true, false};
const Range non_negative{0.0, inf, false, false};
Range closed(double lo, double hi) { return Range{lo, hi, false, false}; }

void check_range(double x, const Range& r, const std::string& path) {
    if (!r.contains(x)) fail(path, "must be " + r.text() + ", got " + number_text(x));
}

// --- checks of one value -----------------------------------------------------------------------------------

// Checks (and may normalise) the value at `path`, throwing KeyError; `schema` says the same, as far as JSON
// Schema (draft 2020-12) can, for scene_json_schema(): types, ranges, enums and keys, not the checks across keys.
struct Check {
    std::function<void(json& value, const std::string& path)> run;
    json schema = json::object();  // {} accepts any value

    Check() = default;
    template <class F>
        requires(!std::is_same_v<std::decay_t<F>, Check>)
    Check(F f, json schema_ = json::object()) : run(std::move(f)), schema(std::move(schema_)) {}
    void operator()(json& value, const std::string& path) const { run(value, path); }
};

// The range's bounds as JSON Schema keywords.
json range_schema(json schema, const Range& r) {
    if (r.lo != -inf) schema[r.lo_open ? "exclusiveMinimum" : "minimum"] = r.lo;
    if (r.hi != inf) schema[r.hi_open ? "exclusiveMaximum" : "maximum"] = r.hi;
    return schema;
}

Check real(Range r) {
    return {[r](json& v, const std::string& path) {
                if (!v.is_number()) fail(path, "expected a number, got " + brief(v));
                check_range(v.get<double>(), r, path);
            },
            range_schema({{"type", "number"}}, r)};
}

std::string integer_noun(const Range& r) {
    if (r.lo == 1 && !r.lo_open) return "a positive integer";
    if (r.lo == 0 && !r.lo_open) return "a non-negative integer";
    return "an integer";
}

bool is_integral(const json& v) {
    if (v.is_number_integer()) return true;
    if (!v.is_number_float()) return false;
    double x = v.get<double>();
    return std::isfinite(x) && x == std::floor(x) && std::abs(x) < 9e15;
}

Check integer(Range r) {
    return {[r](json& v, const std::string& path) {
                if (!is_integral(v)) fail(path, "expected " + integer_noun(r) + ", got " + brief(v));
                v = v.get<long long>();  // 256.0 -> 256
                check_range(double(v.get<long long>()), r, path);
            },
            range_schema({{"type", "integer"}}, r)};  // JSON Schema's integer includes 256.0, as ours does
}

// A fixed-size array of numbers, each within `r`; `nonzero` rejects the zero vector (directions).
Check vector_of(std::size_t n, Range r, bool nonzero = false) {
    const json schema = {{"type", "array"}, {"items", range_schema({{"type", "number"}}, r)}, {"minItems", n}, {"maxItems", n}};
    return {[=](json& v, const std::string& path) {
        bool numbers = v.is_array() && v.size() == n;
        for (std::size_t i = 0; numbers && i < n; ++i) numbers = v[i].is_number();
        if (!numbers) fail(path, "expected an array of " + std::to_string(n) + " numbers, got " + brief(v));
        double length2 = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            check_range(v[i].get<double>(), r, join(path, std::to_string(i)));
            length2 += v[i].get<double>() * v[i].get<double>();
        }
        if (nonzero && !(length2 > 0.0)) fail(path, "must not be the zero vector");
    },
            schema};
}

Check vec3() { return vector_of(3, any_number); }
Check direction() { return vector_of(3, any_number, true); }
Check color() { return vector_of(3, non_negative); }
Check positive_vec(std::size_t n) { return vector_of(n, positive); }

// Scale factors: any sign (a negative one mirrors), never 0.
Check scale_factors() {
    json schema = vector_of(3, any_number).schema;
    schema["items"]["not"] = {{"const", 0}};
    return {[](json& v, const std::string& path) {
                vector_of(3, any_number)(v, path);
                for (std::size_t i = 0; i < 3; ++i)
                    if (v[i].get<double>() == 0.0) fail(join(path, std::to_string(i)), "must not be 0");
            },
            schema};
}

Check text() {
    return {[](json& v, const std::string& path) {
                if (!v.is_string()) fail(path, "expected a string, got " + brief(v));
            },
            {{"type", "string"}}};
}

Check file_name() {
    return {[](json& v, const std::string& path) {
                if (!v.is_string() || v.get<std::string>().empty()) fail(path, "expected a file name, got " + brief(v));
            },
            {{"type", "string"}, {"minLength", 1}}};
}

// A name referring to another entry (checked later by check_references), or null for none.
Check optional_name() {
    return {[](json& v, const std::string& path) {
                if (!v.is_null() && !v.is_string()) fail(path, "expected a name (string) or null, got " + brief(v));
            },
            {{"type", {"string", "null"}}}};
}

Check flag() {
    return {[](json& v, const std::string& path) {
                if (!v.is_boolean()) fail(path, "expected true or false, got " + brief(v));
            },
            {{"type", "boolean"}}};
}

std::string list(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
}

Check one_of(std::vector<std::string> allowed) {
    return {[allowed](json& v, const std::string& path) {
                if (!v.is_string()) fail(path, "expected one of " + list(allowed) + ", got " + brief(v));
                for (const std::string& a : allowed)
                    if (v.get<std::string>() == a) return;
                fail(path, "unknown value " + brief(v) + "; allowed: " + list(allowed));
            },
            {{"enum", allowed}}};
}

// --- sections ------------------------------------------------------------------------------------------

struct Field {
    std::string key;
    json fallback;         // the default when absent; null = stays null (optional, nothing to check)
    Check check;
    bool required = false;
};
using Fields = std::vector<Field>;

Field opt(std::string key, json fallback, Check check) { return {std::move(key), std::move(fallback), std::move(check)}; }
Field req(std::string key, Check check) { return {std::move(key), json(), std::move(check), true}; }

std::vector<std::string> keys_of(const Fields& fields) {
    std::vector<std::string> keys;
    for (const Field& f : fields) keys.push_back(f.key);
    return keys;
}

void expect_object(const json& v, const std::string& path, const std::string& what) {
    if (!v.is_object()) fail(path, "expected " + what + " (a JSON object), got " + brief(v));
}

void reject_unknown_keys(const json& obj, const Fields& fields, const std::string& path, const std::string& what) {
    std::vector<std::string> allowed = keys_of(fields);
    for (const auto& [key, value] : obj.items()) {
        bool known = false;
        for (const std::string& a : allowed) known = known || a == key;
        if (!known) fail(join(path, key), "unknown key in " + what + "; allowed keys: " + list(allowed));
    }
}

void resolve_field(json& obj, const Field& f, const std::string& path) {
    std::string p = join(path, f.key);
    if (!obj.contains(f.key)) {
        if (f.required) fail(p, "required key is missing");
        obj[f.key] = f.fallback;
    }
    if (!obj[f.key].is_null() || f.required) f.check(obj[f.key], p);
}

void resolve_fields(json& obj, const Fields& fields, const std::string& path, const std::string& what) {
    expect_object(obj, path, what);
    reject_unknown_keys(obj, fields, path, what);
    for (const Field& f : fields) resolve_field(obj, f, path);
}

// A field's value in JSON Schema, its default included; a field whose default is null may also be null.
json field_schema(const Field& f) {
    json schema = f.check.schema;
    if (!f.required && f.fallback.is_null()) schema = {{"anyOf", {schema, {{"type", "null"}}}}};
    if (!f.required) schema["default"] = f.fallback;
    return schema;
}

// An object with exactly these keys: {"type": "object", "properties", "required", "additionalProperties": false}.
json object_schema(const Fields& fields, const std::string& what) {
    json properties = json::object(), required = json::array();
    for (const Field& f : fields) {
        properties[f.key] = field_schema(f);
        if (f.required) required.push_back(f.key);
    }
    json schema = {{"type", "object"}, {"description", what}, {"properties", properties}, {"additionalProperties", false}};
    if (!required.empty()) schema["required"] = required;
    return schema;
}

// Checks across the keys of one section, run after its fields are resolved.
using CrossCheck = std::function<void(const json& obj, const std::string& path)>;

Check section(Fields fields, std::string what, CrossCheck cross = {}) {
    return {[=](json& v, const std::string& path) {
                resolve_fields(v, fields, path, what);
                if (cross) cross(v, path);
            },
            object_schema(fields, what)};
}

// An array whose elements are objects of several kinds told apart by their "type" key.
struct TypedList {
    std::string what;          // "object", "texture", "light"
    std::string default_type;  // empty: "type" is required
    Fields common;             // keys every type has (besides "type")
    std::vector<std::pair<std::string, Fields>> types;  // type name -> its own keys
    std::map<std::string, CrossCheck> cross;            // type name -> checks across its keys
    bool auto_name = false;    // a missing "name" becomes "<type>_<index>"
};

std::vector<std::string> type_names(const TypedList& t) {
    std::vector<std::string> names;
    for (const auto& [name, fields] : t.types) names.push_back(name);
    return names;
}

Field type_field(const TypedList& t) {
    if (t.default_type.empty()) return req("type", one_of(type_names(t)));
    return opt("type", t.default_type, one_of(type_names(t)));
}

Fields fields_of_type(const TypedList& t, const std::string& type) {
    Fields fields = t.common;
    fields.insert(fields.begin() + std::min<std::ptrdiff_t>(1, std::ptrdiff_t(fields.size())), type_field(t));
    for (const auto& [name, own] : t.types)
        if (name == type) fields.insert(fields.end(), own.begin(), own.end());
    return fields;
}

void resolve_typed(json& v, const TypedList& t, std::size_t index, const std::string& path) {
    expect_object(v, path, "a " + t.what);
    resolve_field(v, type_field(t), path);
    std::string type = v["type"].get<std::string>();
    resolve_fields(v, fields_of_type(t, type), path, "a " + type + " " + t.what);
    if (t.cross.count(type)) t.cross.at(type)(v, path);
    if (t.auto_name && v["name"].is_null()) v["name"] = type + "_" + std::to_string(index);
}

Check array_of(std::function<void(json&, std::size_t, const std::string&)> element, json items) {
    return {[element](json& v, const std::string& path) {
                if (!v.is_array()) fail(path, "expected an array, got " + brief(v));
                for (std::size_t i = 0; i < v.size(); ++i) element(v[i], i, join(path, std::to_string(i)));
            },
            {{"type", "array"}, {"items", std::move(items)}}};
}

// One object schema per type, told apart by "type" (const); the default type's may leave "type" out.
json typed_schema(const TypedList& t) {
    json variants = json::array();
    for (const auto& [name, own] : t.types) {
        json v = object_schema(fields_of_type(t, name), "a " + name + " " + t.what);
        v["properties"]["type"] = {{"const", name}};
        if (name != t.default_type) {
            v["required"] = v.value("required", json::array());
            if (std::find(v["required"].begin(), v["required"].end(), "type") == v["required"].end())
                v["required"].push_back("type");
        }
        variants.push_back(v);
    }
    return {{"anyOf", variants}};
}

Check typed_list(TypedList t) {
    json items = typed_schema(t);
    return array_of([t](json& v, std::size_t i, const std::string& p) { resolve_typed(v, t, i, p); }, items);
}

Check section_list(Fields fields, std::string what) {
    json items = object_schema(fields, what);
    return array_of([=](json& v, std::size_t, const std::string& p) { resolve_fields(v, fields, p, what); }, items);
}

// --- bindings: a field bound to the struct member it fills ------------------------------------------------

// A field of the schema and the reader of its resolved value into a struct S. One list of bindings per
// struct makes both the section's table (validation, defaults, docs) and its reader; `read` is empty for a field
// that scene_json.cpp reads itself (a reference by name, a file to load, a list of several types).
template <class S>
struct Binding {
    Field field;
    std::function<void(const json& obj, S& out)> read;
};
template <class S>
using Bindings = std::vector<Binding<S>>;

template <class S>
Fields fields_of(const Bindings<S>& bindings) {
    Fields fields;
    for (const Binding<S>& b : bindings) fields.push_back(b.field);
    return fields;
}

template <class S>
void read_bindings(const json& obj, const Bindings<S>& bindings, S& out) {
    for (const Binding<S>& b : bindings)
        if (b.read) b.read(obj, out);
}

// A float as the docs write it: its shortest decimal form (0.002f gives 0.002, not 0.0020000000949949026).
double shortest(float x) {
    char text[32];
    char* end = std::to_chars(text, text + sizeof text, x).ptr;
    double d = 0.0;
    std::from_chars(text, end, d);
    return d;
}

// A member's default value as JSON.
json default_json(float x) { return shortest(x); }
json default_json(int x) { return x; }
json default_json(std::uint32_t x) { return x; }
json default_json(bool x) { return x; }
json default_json(const std::string& x) { return x; }
json default_json(const glm::vec2& v) { return {shortest(v.x), shortest(v.y)}; }
json default_json(const glm::vec3& v) { return {shortest(v.x), shortest(v.y), shortest(v.z)}; }

// A resolved value into its member.
template <class T>
void assign(const json& j, T& x) { x = j.get<T>(); }
void assign(const json& j, glm::vec2& v) { v = {j[0].get<float>(), j[1].get<float>()}; }
void assign(const json& j, glm::vec3& v) { v = {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

// The member `m` of an S, as a function of the S (so that nested members bind as well).
template <class S, class T>
auto member_of(T S::*m) {
    return [m](S& s) -> T& { return s.*m; };
}

// `key` bound to the member `get` selects; its default is a default-constructed S's.
template <class S, class Get>
Binding<S> binding(std::string key, Get get, Check check) {
    S defaults{};
    json fallback = default_json(get(defaults));
    return {opt(key, std::move(fallback), std::move(check)),
            [key, get](const json& obj, S& out) { assign(obj.at(key), get(out)); }};
}

// An enum member, by the names of its table (core/enum_names.h).
template <class S, class Get, class E, std::size_t N>
Binding<S> binding(std::string key, Get get, const std::array<EnumName<E>, N>& table) {
    S defaults{};
    return {opt(key, name_of(table, get(defaults)), one_of(names_of(table))),
            [key, get, &table](const json& obj, S& out) { get(out) = enum_of(table, obj.at(key).get<std::string>()); }};
}

template <class S, class T>
Binding<S> member(std::string key, T S::*m, Check check) {
    return binding<S>(std::move(key), member_of(m), std::move(check));
}

template <class S, class E, std::size_t N>
Binding<S> member(std::string key, E S::*m, const std::array<EnumName<E>, N>& table) {
    return binding<S>(std::move(key), member_of(m), table);
}

// A direction, stored normalised.
template <class S>
Binding<S> unit_member(std::string key, glm::vec3 S::*m) {
    Binding<S> b = member(key, m, direction());
    b.read = [key, m](const json& obj, S& out) { assign(obj.at(key), out.*m), out.*m = glm::normalize(out.*m); };
    return b;
}

// A key without a default.
template <class S>
Binding<S> required(Binding<S> b) {
    b.field.required = true;
    b.field.fallback = json();
    return b;
}

// "name" of a list entry: null by default, which the list turns into "<type>_<index>".
template <class S>
Binding<S> auto_named(std::string S::*m) {
    return {opt("name", nullptr, optional_name()),
            [m](const json& obj, S& out) { out.*m = obj.at("name").get<std::string>(); }};
}

// A point that may be left out (null): `given` says whether it was.
template <class S>
Binding<S> optional_point(std::string key, bool S::*given, glm::vec3 S::*point) {
    return {opt(key, nullptr, vec3()), [key, given, point](const json& obj, S& out) {
                if (obj.at(key).is_null()) return;
                out.*given = true;
                assign(obj.at(key), out.*point);
            }};
}

// A field read elsewhere (scene_json.cpp).
template <class S>
Binding<S> unbound(Field f) {
    return {std::move(f), {}};
}

// A section (an object of its own keys) bound to the struct member `m`.
template <class S, class T>
Binding<S> section_member(std::string key, T S::*m, Bindings<T> inner, std::string what, CrossCheck cross = {}) {
    Field f = opt(key, json::object(), section(fields_of(inner), std::move(what), std::move(cross)));
    return {std::move(f), [key, m, inner](const json& obj, S& out) { read_bindings(obj.at(key), inner, out.*m); }};
}

// A section whose keys fill members of the enclosing struct itself.
template <class S>
Binding<S> nested(std::string key, Bindings<S> inner, std::string what) {
    Field f = opt(key, json::object(), section(fields_of(inner), std::move(what)));
    return {std::move(f), [key, inner](const json& obj, S& out) { read_bindings(obj.at(key), inner, out); }};
}

// The bindings of a TypedList's entries: those every type has, and each type's own.
template <class S>
struct TypedBindings {
    Bindings<S> common;
    std::vector<std::pair<std::string, Bindings<S>>> types;
    std::function<void(const std::string& type, S& out)> set_type;  // S's own type member from "type"; may be empty
};

// The entry's type names, in the order of the enum's name table (core/enum_names.h), each with its own bindings;
// and the setter of the member `m` from the type's name.
template <class S, class E, std::size_t N>
void typed_by(TypedBindings<S>& b, E S::*m, const std::array<EnumName<E>, N>& table,
              std::vector<std::pair<E, Bindings<S>>> types) {
    for (auto& [value, own] : types) b.types.emplace_back(std::string(name_of(table, value)), std::move(own));
    b.set_type = [m, &table](const std::string& type, S& out) { out.*m = enum_of(table, type); };
}

template <class S>
void set_fields(TypedList& t, const TypedBindings<S>& bindings) {
    t.common = fields_of(bindings.common);
    for (const auto& [name, own] : bindings.types) t.types.emplace_back(name, fields_of(own));
}

template <class S>
void read_typed(const json& obj, const TypedBindings<S>& bindings, S& out) {
    if (bindings.set_type) bindings.set_type(obj.at("type").get<std::string>(), out);
    read_bindings(obj, bindings.common, out);
    for (const auto& [name, own] : bindings.types)
        if (obj.at("type") == name) read_bindings(obj, own, out);
}

// --- the tables ----------------------------------------------------------------------------------------

double number_at(const json& obj, const char* key) { return obj.at(key).get<double>(); }

bool same_vec3(const json& a, const json& b) {
    for (std::size_t i = 0; i < 3; ++i)
        if (a[i].get<double>() != b[i].get<double>()) return false;
    return true;
}

// --- memory: what a key's value will allocate, checked against the budget before anything is ------------

// Fails at `path` when `bytes` exceed the memory budget (core/input_limits.h).
void check_memory(double bytes, const std::string& what, const std::string& path) {
    if (auto why = over_memory_budget(bytes, what)) fail(path, *why);
}

std::string square_text(double n) { return number_text(n) + " x " + number_text(n); }

// A texture of n x n RGBA float texels: the image, its copy as level 0 and the mip chain (1/3 more).
constexpr double texture_bytes_per_texel = 16.0 * (2.0 + 1.0 / 3.0);
// A camera pixel: raster and truth RGBA with their AOVs, error, SSIM and FLIP images, PNG copies.
constexpr double camera_bytes_per_pixel = 256.0;

void check_camera_memory(const json& c, const std::string& path) {
    double pixels = number_at(c, "width") * number_at(c, "height");
    check_memory(pixels * camera_bytes_per_pixel,
                 "a " + c["width"].dump() + " x " + c["height"].dump() + " image and its AOVs", join(path, "width"));
}

// Limits within which the camera's float matrices (shared by both renderers) still give finite rays:
// a larger far / near ratio makes the projection's depth row lose the far plane (w = 0), a target closer
// to the eye than this (relative to their size) or an up closer to the view direction has no float basis.
constexpr double max_far_over_near = 1e6;
constexpr double max_camera_coordinate = 1e6;
constexpr double min_eye_target_distance = 1e-4;  // times max(1, |eye|, |target|)
constexpr double min_up_view_sine = 1e-3;

double length_of(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// near at least this times max(1, |eye|): closer, the near plane is not distinguishable from the eye in float.
constexpr double min_near_over_eye = 1e-5;
constexpr double max_near = 1e6;

void check_clip_planes(const json& c, const std::string& path) {
    double near = number_at(c, "near"), far = number_at(c, "far"), e[3];
    for (std::size_t i = 0; i < 3; ++i) e[i] = c["eye"][i].get<double>();
    double least = min_near_over_eye * std::max(1.0, length_of(e));
    if (!(near >= least && near <= max_near))
        fail(join(path, "near"), "must be in [" + number_text(least) + ", 1e6] (at least 1e-5 x max(1, |eye|)), got " +
                                     number_text(near));
    if (!(far > near))
        fail(join(path, "far"), "must be greater than near (" + number_text(near) + "), got " + number_text(far));
    if (!(far <= near * max_far_over_near))
        fail(join(path, "far"), "must be at most " + number_text(max_far_over_near) + " times near (" + number_text(near) +
                                    "), got " + number_text(far) + ": float depth cannot resolve a wider range");
}

void check_coordinates(const json& v, const std::string& path) {
    for (std::size_t i = 0; i < 3; ++i)
        if (!(std::abs(v[i].get<double>()) <= max_camera_coordinate))
            fail(join(path, std::to_string(i)), "must be in [-1e6, 1e6], got " + number_text(v[i].get<double>()));
}

void check_eye_target(const json& c, const std::string& path, double d[3]) {
    check_coordinates(c["eye"], join(path, "eye"));
    check_coordinates(c["target"], join(path, "target"));
    double e[3], t[3];
    for (std::size_t i = 0; i < 3; ++i)
        e[i] = c["eye"][i].get<double>(), t[i] = c["target"][i].get<double>(), d[i] = t[i] - e[i];
    double scale = std::max({1.0, length_of(e), length_of(t)});
    if (!(length_of(d) >= min_eye_target_distance * scale))
        fail(join(path, "target"), "must be at least " + number_text(min_eye_target_distance) + " x max(1, |eye|, |target|) = " +
                                       number_text(min_eye_target_distance * scale) + " from eye, got " + number_text(length_of(d)));
}

void check_camera(const json& c, const std::string& path) {
    check_camera_memory(c, path);
    double d[3], u[3], cross2 = 0.0;
    check_eye_target(c, path, d);
    check_clip_planes(c, path);
    for (std::size_t i = 0; i < 3; ++i) u[i] = c["up"][i].get<double>();
    for (int i = 0; i < 3; ++i) {
        double x = d[(i + 1) % 3] * u[(i + 2) % 3] - d[(i + 2) % 3] * u[(i + 1) % 3];
        cross2 += x * x;
    }
    if (!(std::sqrt(cross2) >= min_up_view_sine * length_of(d) * length_of(u)))
        fail(join(path, "up"), "must not be parallel to the view direction (target - eye): the angle between them "
                               "must be at least 0.06 degrees");
}

Bindings<Camera> camera_bindings() {
    return {
        member("eye", &Camera::eye, vec3()),
        member("target", &Camera::target, vec3()),
        unit_member("up", &Camera::up),
        member("fov_y_deg", &Camera::fov_y_deg, real(closed(0.01, 179.0))),
        member("near", &Camera::near, real(positive)),
        member("far", &Camera::far, real(positive)),
        member("width", &Camera::width, integer(closed(1, 16384))),
        member("height", &Camera::height, integer(closed(1, 16384))),
    };
}

Bindings<CheckerboardParams> checkerboard_bindings() {
    using C = CheckerboardParams;
    return {
        member("resolution", &C::resolution, integer(closed(1, 16384))),
        member("checks", &C::checks, integer(closed(1, 16384))),
        member("color_a", &C::color_a, color()),
        member("color_b", &C::color_b, color()),
    };
}

TypedList texture_list() {
    TypedList t;
    t.what = "texture";
    t.common = {req("name", text())};
    t.types = {
        {"checkerboard", fields_of(checkerboard_bindings())},
        {"image", {req("file", file_name()), opt("color_space", "srgb", one_of({"srgb", "data"}))}},
    };
    t.cross["checkerboard"] = [](const json& v, const std::string& path) {
        if (number_at(v, "checks") > number_at(v, "resolution"))
            fail(join(path, "checks"), "must be <= resolution (" + v["resolution"].dump() + "), got " + v["checks"].dump());
        double n = number_at(v, "resolution");
        check_memory(n * n * texture_bytes_per_texel, "a " + square_text(n) + " texture with its mipmaps",
                     join(path, "resolution"));
    };
    return t;
}

// The textures are named here and linked by index in scene_json.cpp; the normal map shares the diffuse sampler.
Bindings<Material> material_bindings() {
    return {
        required(member("name", &Material::name, text())),
        member("diffuse", &Material::diffuse, color()),
        unbound<Material>(opt("diffuse_texture", nullptr, optional_name())),
        binding<Material>("filter", [](Material& m) -> Filter& { return m.sampler.filter; }, filter_names),
        binding<Material>("wrap_u", [](Material& m) -> Wrap& { return m.sampler.wrap_u; }, wrap_names),
        binding<Material>("wrap_v", [](Material& m) -> Wrap& { return m.sampler.wrap_v; }, wrap_names),
        member("specular", &Material::specular, color()),
        member("shininess", &Material::shininess, real(non_negative)),
        member("double_sided", &Material::double_sided, flag()),
        member("mirror", &Material::mirror, flag()),
        member("reflectance", &Material::reflectance, color()),
        unbound<Material>(opt("normal_texture", nullptr, optional_name())),
        member("normal_scale", &Material::normal_scale, real(any_number)),
        member("normal_space", &Material::normal_space, normal_space_names),
    };
}

// A height field's baked normal map (15.2): what the raster side gets instead of the fine mesh. Its filter is
// the baked material's (scene_json.cpp).
Bindings<HeightFieldParams> normal_map_bindings() {
    return {
        member("resolution", &HeightFieldParams::map_resolution, integer(closed(1, 8192))),
        member("bit_depth", &HeightFieldParams::bit_depth, integer(closed(8, 16))),
        unbound<HeightFieldParams>(opt("filter", "bilinear", one_of(names_of(filter_names)))),
    };
}

// A height field object's own keys (15.2); its image file is loaded in scene_json.cpp.
Bindings<HeightFieldParams> height_field_bindings() {
    using H = HeightFieldParams;
    return {
        member("size", &H::size, positive_vec(2)),
        member("subdivisions", &H::subdivisions, integer(closed(1, 1024))),
        member("pattern", &H::pattern, height_pattern_names),
        unbound<H>(opt("image", nullptr, file_name())),
        member("amplitude", &H::amplitude, real(non_negative)),
        member("frequency", &H::frequency, real(positive)),
        member("fine_subdivisions", &H::fine_subdivisions, integer(closed(1, 4096))),
        nested("normal_map", normal_map_bindings(), "a height field's normal map"),
    };
}

void check_height_field(const json& v, const std::string& path) {
    long long b = v["normal_map"]["bit_depth"].get<long long>();
    if (b != 8 && b != 16) fail(join(path, "normal_map.bit_depth"), "must be 8 or 16, got " + std::to_string(b));
    if ((v["pattern"] == "image") != !v["image"].is_null())
        fail(join(path, v["image"].is_null() ? "pattern" : "image"),
             "an image height field needs both \"pattern\": \"image\" and an \"image\" file");
}

// Every object type's placement.
Bindings<Placement> placement_bindings() {
    return {
        member("translate", &Placement::translate, vec3()),
        member("rotate_deg", &Placement::rotate_deg, vec3()),
        member("scale", &Placement::scale, scale_factors()),
    };
}

// The built-in shapes (core/shapes.h); a plane's size is 2-D, a box's 3-D.
TypedBindings<ShapeParams> shape_bindings() {
    using S = ShapeParams;
    Binding<S> uv_scale = member("uv_scale", &S::uv_scale, vector_of(2, any_number));
    Binding<S> subdivisions = member("subdivisions", &S::subdivisions, integer(closed(1, 1024)));
    TypedBindings<S> b;
    typed_by(b, &S::type, shape_type_names,
             {{ShapeType::plane, {member("size", &S::plane_size, positive_vec(2)), uv_scale, subdivisions}},
              {ShapeType::box, {member("size", &S::box_size, positive_vec(3)), uv_scale, subdivisions}},
              {ShapeType::sphere,
               {member("radius", &S::radius, real(positive)), member("segments", &S::segments, integer(closed(3, 4096))),
                member("rings", &S::rings, integer(closed(2, 4096))), uv_scale}}});
    return b;
}

TypedList object_list() {
    TypedList t;
    t.what = "object";
    t.auto_name = true;
    t.common = {opt("name", nullptr, optional_name()), opt("material", nullptr, optional_name())};
    for (const Field& f : fields_of(placement_bindings())) t.common.push_back(f);
    for (const auto& [name, own] : shape_bindings().types) t.types.emplace_back(name, fields_of(own));
    t.types.emplace_back("gltf", Fields{req("file", file_name())});
    t.types.emplace_back("obj", Fields{req("file", file_name())});
    t.types.emplace_back("height_field", fields_of(height_field_bindings()));
    t.cross["height_field"] = check_height_field;
    return t;
}

Bindings<ShadowMapParams> shadow_bindings() {
    using P = ShadowMapParams;
    return {
        member("map_size", &P::map_size, integer(closed(16, 8192))),
        member("bias", &P::bias, real(non_negative)),
        member("slope_bias", &P::slope_bias, real(non_negative)),
        member("normal_offset", &P::normal_offset, real(non_negative)),
        member("pcf_radius", &P::pcf_radius, integer(closed(0, 8))),
        member("filter", &P::filter, shadow_filter_names),
        member("near", &P::near, real(non_negative)),
    };
}

// A point light's cube shadow map: six faces of float depth, and the image written of them.
void check_shadow_memory(const json& v, const std::string& path) {
    double n = number_at(v, "map_size");
    check_memory(6.0 * n * n * 8.0, "six " + square_text(n) + " shadow-map faces", join(path, "map_size"));
}

TypedBindings<Light> light_bindings() {
    Binding<Light> position = member("position", &Light::position, vec3());
    Binding<Light> dir = unit_member("direction", &Light::direction);
    TypedBindings<Light> b;
    b.common = {
        auto_named(&Light::name),
        member("color", &Light::color, color()),
        member("intensity", &Light::intensity, real(non_negative)),
        member("cast_shadows", &Light::cast_shadows, flag()),
        section_member("shadow", &Light::shadow, shadow_bindings(), "a light's shadow map", check_shadow_memory),
    };
    typed_by(b, &Light::type, light_type_names,
             {{LightType::point, {position}},
              {LightType::spot,
               {position, dir, member("inner_cone_deg", &Light::inner_cone_deg, real(Range{0.0, 90.0, false, true})),
                member("outer_cone_deg", &Light::outer_cone_deg, real(Range{0.0, 90.0, true, false}))}},
              {LightType::directional, {dir}}});
    return b;
}

TypedList light_list() {
    TypedList t;
    t.what = "light";
    t.default_type = "point";
    t.auto_name = true;
    set_fields(t, light_bindings());
    t.cross["spot"] = [](const json& v, const std::string& path) {
        if (number_at(v, "inner_cone_deg") > number_at(v, "outer_cone_deg"))
            fail(join(path, "inner_cone_deg"), "must be <= outer_cone_deg (" + number_text(number_at(v, "outer_cone_deg")) +
                                                   "), got " + number_text(number_at(v, "inner_cone_deg")));
    };
    return t;
}

// Projectors (15.4): one kind today ("perspective", a slide projector), told apart by "type" for later kinds.
// "direction" instead of "target": the projector looks along it from its position (read after "position").
Binding<Projector> aim_direction() {
    return {opt("direction", nullptr, direction()), [](const json& p, Projector& out) {
                if (p.at("direction").is_null()) return;
                glm::vec3 d;
                assign(p.at("direction"), d);
                out.target = out.position + glm::normalize(d);
            }};
}

// The image is a texture's name, linked by index in scene_json.cpp.
TypedBindings<Projector> projector_bindings() {
    using P = Projector;
    TypedBindings<P> b;
    b.common = {
        auto_named(&P::name),
        member("position", &P::position, vec3()),
        member("target", &P::target, vec3()),
        aim_direction(),
        unit_member("up", &P::up),
        member("fov_y_deg", &P::fov_y_deg, real(Range{0.0, 180.0, true, true})),
        member("aspect", &P::aspect, real(positive)),
        unbound<P>(req("image", text())),
        member("intensity", &P::intensity, real(non_negative)),
        member("divide", &P::divide, projector_divide_names),
        member("back_projection", &P::back_projection, flag()),
    };
    b.types = {{"perspective", {}}};
    return b;
}

TypedList projector_list() {
    TypedList t;
    t.what = "projector";
    t.default_type = "perspective";
    t.auto_name = true;
    set_fields(t, projector_bindings());
    t.cross["perspective"] = [](const json& v, const std::string& path) {
        double d[3], u[3], cross2 = 0.0;
        for (std::size_t i = 0; i < 3; ++i) {
            d[i] = v["direction"].is_null() ? v["target"][i].get<double>() - v["position"][i].get<double>()
                                            : v["direction"][i].get<double>();
            u[i] = v["up"][i].get<double>();
        }
        if (v["direction"].is_null() && same_vec3(v["position"], v["target"]))
            fail(join(path, "target"), "must differ from position");
        for (int i = 0; i < 3; ++i) {
            double x = d[(i + 1) % 3] * u[(i + 2) % 3] - d[(i + 2) % 3] * u[(i + 1) % 3];
            cross2 += x * x;
        }
        if (!(cross2 > 0.0)) fail(join(path, "up"), "must not be parallel to the projector's direction");
    };
    return t;
}

Check projectors_check() {
    Check list = typed_list(projector_list());
    json schema = list.schema;
    schema["maxItems"] = 8;
    return {[list](json& v, const std::string& path) {
                list(v, path);
                if (v.size() > 8) fail(path, "at most 8 projectors, got " + std::to_string(v.size()));
            },
            schema};
}

// 15.3: an environment at infinity, from one image (OpenEXR cube strip or lat-long) or six face images. The
// files, their layout and the cube's size are read by core/environment_load.cpp, which builds the cube.
Bindings<Environment> environment_bindings() {
    using E = Environment;
    return {
        unbound<E>(opt("image", nullptr, file_name())),
        unbound<E>(opt("faces", nullptr,
            Check([](json& v, const std::string& path) {
                if (!v.is_array() || v.size() != 6) fail(path, "expected an array of 6 file names (+x, -x, +y, -y, +z, -z), got " + brief(v));
                for (std::size_t i = 0; i < 6; ++i) file_name()(v[i], join(path, std::to_string(i)));
            }, {{"type", "array"}, {"items", file_name().schema}, {"minItems", 6}, {"maxItems", 6}}))),
        unbound<E>(opt("layout", "auto", one_of({"auto", "cube", "latlong"}))),
        unbound<E>(opt("size", 0, integer(closed(0, 8192)))),
        member("intensity", &E::intensity, real(non_negative)),
        member("filter", &E::filter, environment_filter_names),
    };
}

void check_environment(const json& e, const std::string& path) {
    if (e["image"].is_null() == e["faces"].is_null())
        fail(join(path, e["image"].is_null() ? "image" : "faces"), "give exactly one of image and faces");
    double n = number_at(e, "size");
    check_memory(6.0 * n * n * texture_bytes_per_texel, "six " + square_text(n) + " cube faces with their mipmaps",
                 join(path, "size"));
}

Bindings<RasterParams> raster_bindings() {
    return {
        member("interpolation", &RasterParams::interpolation, interpolation_names),
        member("tile_size", &RasterParams::tile_size, integer(closed(1, 4096))),
    };
}

// effects.<name>.evaluator: which evaluator the raster uses per effect (DESIGN.md), approx by default; exact
// makes the raster a hybrid (ray-traced shadows in a rasterized frame). The truth always uses exact ones; only
// attribution (run --attribute) mixes them in the truth. Exact is offered where both renderers have both
// evaluators (EffectInfo::mixable).
Fields effects_fields() {
    Fields fields;
    for (const EffectInfo& e : effect_table) {
        std::string name(e.name);
        bool mixable = e.mixable;
        CrossCheck available = [name, mixable](const json& v, const std::string& path) {
            if (!mixable && v["evaluator"] == "exact")
                fail(join(path, "evaluator"), "\"exact\" is not available for " + name +
                                                  " in the raster yet; it is for: " + mixable_effect_names());
        };
        fields.push_back(opt(name, json::object(),
                             section({opt("evaluator", "approx", one_of(names_of(evaluator_names)))},
                                     "effect " + name, available)));
    }
    return fields;
}

void check_reflection(const json& r, const std::string& path) {
    double n = number_at(r, "cube_size");
    check_memory(6.0 * n * n * texture_bytes_per_texel, "a mirror's six " + square_text(n) + " cube faces",
                 join(path, "cube_size"));
    if (r["proxy_min"].is_null() != r["proxy_max"].is_null())
        fail(join(path, r["proxy_min"].is_null() ? "proxy_min" : "proxy_max"),
             "proxy_min and proxy_max must be given together");
    if (r["proxy_min"].is_null()) return;
    for (std::size_t i = 0; i < 3; ++i)
        if (!(r["proxy_max"][i].get<double>() > r["proxy_min"][i].get<double>()))
            fail(join(path, "proxy_max." + std::to_string(i)),
                 "must be greater than proxy_min." + std::to_string(i) + " (" +
                     number_text(r["proxy_min"][i].get<double>()) + "), got " +
                     number_text(r["proxy_max"][i].get<double>()));
}

// Reflection mapping (15.5.1), scene-wide; null probe / proxy = fitted (docs/scene-format.md).
Bindings<ReflectionParams> reflection_bindings() {
    using P = ReflectionParams;
    return {
        member("cube_size", &P::cube_size, integer(closed(1, 4096))),
        member("near", &P::near, real(positive)),
        optional_point("probe", &P::has_probe, &P::probe),
        member("mode", &P::mode, reflection_mode_names),
        optional_point("proxy_min", &P::has_proxy, &P::proxy_min),
        optional_point("proxy_max", &P::has_proxy, &P::proxy_max),
    };
}

Bindings<TruthParams> truth_bindings() {
    return {
        member("max_depth", &TruthParams::max_depth, integer(closed(1, 64))),
        member("texture_filter", &TruthParams::texture_filter, truth_texture_filter_names),
        member("samples_per_pixel", &TruthParams::samples_per_pixel, integer(closed(1, 4096))),
        member("pixel_filter", &TruthParams::pixel_filter, pixel_filter_names),
        member("pixel_filter_radius", &TruthParams::pixel_filter_radius, real(closed(0.0, 8.0))),
        member("seed", &TruthParams::seed, integer(closed(0, 4294967295.0))),
    };
}

Bindings<CompareParams> compare_bindings() {
    return {
        member("threshold", &CompareParams::threshold, real(non_negative)),
        member("heatmap_max", &CompareParams::heatmap_max, real(positive)),
    };
}

// effects.<name>.evaluator into Scene::raster_evaluators.
Binding<Scene> effects_binding() {
    return {opt("effects", json::object(), section(effects_fields(), "effects")), [](const json& doc, Scene& out) {
                for (const EffectInfo& e : effect_table)
                    out.raster_evaluators[e.effect] =
                        enum_of(evaluator_names, doc.at("effects").at(std::string(e.name)).at("evaluator").get<std::string>());
            }};
}

// The document's keys; the lists and the environment are read in scene_json.cpp.
Bindings<Scene> document_bindings(const std::string& default_name) {
    return {
        {opt("name", default_name, text()), [](const json& doc, Scene& out) { assign(doc.at("name"), out.name); }},
        unbound<Scene>(opt("description", "", text())),
        section_member("camera", &Scene::camera, camera_bindings(), "camera", check_camera),
        member("ambient", &Scene::ambient, color()),
        member("background", &Scene::background, color()),
        unbound<Scene>(opt("environment", nullptr, section(fields_of(environment_bindings()), "environment", check_environment))),
        unbound<Scene>(opt("textures", json::array(), typed_list(texture_list()))),
        unbound<Scene>(opt("materials", json::array(), section_list(fields_of(material_bindings()), "a material"))),
        unbound<Scene>(opt("objects", json::array(), typed_list(object_list()))),
        unbound<Scene>(opt("lights", json::array(), typed_list(light_list()))),
        unbound<Scene>(opt("projectors", json::array(), projectors_check())),
        section_member("raster", &Scene::raster, raster_bindings(), "raster"),
        effects_binding(),
        section_member("reflection", &Scene::reflection, reflection_bindings(), "reflection", check_reflection),
        section_member("truth", &Scene::truth, truth_bindings(), "truth"),
        section_member("compare", &Scene::compare, compare_bindings(), "compare"),
    };
}

Fields document_fields(const std::string& default_name) { return fields_of(document_bindings(default_name)); }

// --- references between sections -----------------------------------------------------------------------

// Names of the entries of doc[list], checked to be unique.
std::vector<std::string> unique_names(const json& doc, const std::string& list_key) {
    std::vector<std::string> names;
    std::map<std::string, std::size_t> first;
    for (std::size_t i = 0; i < doc[list_key].size(); ++i) {
        std::string name = doc[list_key][i]["name"].get<std::string>();
        auto [it, inserted] = first.emplace(name, i);
        if (!inserted)
            fail(list_key + "." + std::to_string(i) + ".name",
                 "duplicate name \"" + name + "\" (also " + list_key + "." + std::to_string(it->second) + ")");
        names.push_back(name);
    }
    return names;
}

void check_reference(const json& v, const std::vector<std::string>& names, const std::string& what,
                     const std::string& path) {
    if (v.is_null()) return;
    for (const std::string& n : names)
        if (n == v.get<std::string>()) return;
    fail(path, "unknown " + what + " " + brief(v) + "; defined: " + (names.empty() ? "none" : list(names)));
}

void check_references(const json& doc) {
    std::vector<std::string> textures = unique_names(doc, "textures");
    std::vector<std::string> materials = unique_names(doc, "materials");
    for (std::size_t i = 0; i < doc["materials"].size(); ++i) {
        check_reference(doc["materials"][i]["diffuse_texture"], textures, "texture",
                        "materials." + std::to_string(i) + ".diffuse_texture");
        check_reference(doc["materials"][i]["normal_texture"], textures, "texture",
                        "materials." + std::to_string(i) + ".normal_texture");
    }
    for (std::size_t i = 0; i < doc["objects"].size(); ++i)
        check_reference(doc["objects"][i]["material"], materials, "material",
                        "objects." + std::to_string(i) + ".material");
    for (std::size_t i = 0; i < doc["projectors"].size(); ++i)
        check_reference(doc["projectors"][i]["image"], textures, "texture", "projectors." + std::to_string(i) + ".image");
    unique_names(doc, "projectors");
}

} // namespace

std::string brief(const nlohmann::json& value) {
    std::string s = value.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

nlohmann::json scene_json_schema() {
    json schema = object_schema(document_fields("(the file's name)"), "a rastertruth scene (docs/scene-format.md)");
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
    schema["$id"] = "https://rastertruth.invalid/schema/scene.json";
    schema["title"] = "rastertruth scene";
    schema["$comment"] = "Generated from core/scene_schema.cpp (rastertruth schema scene). It checks keys, types, "
                         "ranges and names of values; the checks across keys (camera clip planes, names that refer "
                         "to other entries, memory) are rastertruth's own.";
    return schema;
}

void resolve_scene_document(nlohmann::json& doc, const std::string& default_name) {
    resolve_fields(doc, document_fields(default_name), "", "the scene document");
    check_references(doc);
}

void read_bound(const nlohmann::json& doc, Scene& out) {
    static const Bindings<Scene> bindings = document_bindings("");  // the name's default is the resolver's
    read_bindings(doc, bindings, out);
}

void read_bound(const nlohmann::json& material, Material& out) {
    static const Bindings<Material> bindings = material_bindings();
    read_bindings(material, bindings, out);
}

void read_bound(const nlohmann::json& light, Light& out) {
    static const TypedBindings<Light> bindings = light_bindings();
    read_typed(light, bindings, out);
}

void read_bound(const nlohmann::json& projector, Projector& out) {
    static const TypedBindings<Projector> bindings = projector_bindings();
    read_typed(projector, bindings, out);
}

void read_bound(const nlohmann::json& environment, Environment& out) {
    static const Bindings<Environment> bindings = environment_bindings();
    read_bindings(environment, bindings, out);
}

void read_bound(const nlohmann::json& texture, CheckerboardParams& out) {
    static const Bindings<CheckerboardParams> bindings = checkerboard_bindings();
    read_bindings(texture, bindings, out);
}

void read_bound(const nlohmann::json& object, ShapeParams& out) {
    static const TypedBindings<ShapeParams> bindings = shape_bindings();
    read_typed(object, bindings, out);
}

void read_bound(const nlohmann::json& object, Placement& out) {
    static const Bindings<Placement> bindings = placement_bindings();
    read_bindings(object, bindings, out);
}

void read_bound(const nlohmann::json& height_field, HeightFieldParams& out) {
    static const Bindings<HeightFieldParams> bindings = height_field_bindings();
    read_bindings(height_field, bindings, out);
}

} // namespace rt
