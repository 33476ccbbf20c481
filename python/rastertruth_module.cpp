// The `rastertruth` Python module (pybind11): the command's own C++ code for notebooks and scripts, not a
// wrapper around the executable. docs/python.md documents it; tests/python/ checks its numbers against the
// command's report.json. Images are numpy float32 arrays of shape (height, width, channels), row 0 the top row,
// linear RGB(A) as the renderers write them. JSON results (metrics, reports) come back as Python dicts with the
// keys of report.json. The GIL is released while anything renders or compares.
#include "app/comparison.h"
#include "app/report_json.h"
#include "app/scene_library.h"
#include "app/sweep/sweep_run.h"
#include "app/sweep/sweep_table.h"
#include "compare/flip.h"
#include "compare/pair_metrics.h"
#include "core/effect_plan.h"
#include "core/error.h"
#include "core/scene_load.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

using json = nlohmann::json;

// A loaded scene and how it was asked for (a sweep reloads it per point).
struct PyScene {
    rt::Scene scene;
    std::string source;              // the path, resolved from a built-in name
    std::vector<std::string> sets;   // KEY=VALUE, in order
};

// One renderer's output.
struct PyRender {
    py::array_t<float> image;  // (H, W, 4) RGBA
    py::dict aovs;             // name -> (H, W, C)
    py::dict masks;            // the per-effect masks (compare's masks=): name -> (H, W) in {0, 1}
    double total_ms = 0.0;
    py::dict passes;           // name -> ms
    py::dict counters;
};

py::object to_python(const json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// A --set value as text: strings as given, anything else as JSON ([0, 1, 5], 256, true).
std::string set_text(const py::handle& value) {
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    return py::module_::import("json").attr("dumps")(value).cast<std::string>();
}

std::vector<std::string> sets_of(const py::dict& set) {
    std::vector<std::string> out;
    for (const auto& [key, value] : set) out.push_back(key.cast<std::string>() + "=" + set_text(value));
    return out;
}

PyScene load(const std::string& path, const py::dict& set) {
    PyScene s{{}, rt::resolve_scene(path), sets_of(set)};
    std::vector<rt::Override> overrides;
    for (const std::string& text : s.sets) overrides.push_back(rt::parse_override(text));
    s.scene = rt::load_scene(s.source, overrides);
    return s;
}

py::array_t<float> array_of(const std::vector<float>& data, int height, int width, int channels) {
    py::array_t<float> a({height, width, channels});
    std::copy(data.begin(), data.end(), a.mutable_data());
    return a;
}

py::array_t<float> rgba_array(const rt::Image& image) {
    py::array_t<float> a({image.height, image.width, 4});
    float* out = a.mutable_data();
    for (const glm::vec4& p : image.rgba) *out++ = p.r, *out++ = p.g, *out++ = p.b, *out++ = p.a;
    return a;
}

PyRender to_py(const rt::RenderResult& r) {
    PyRender out;
    out.image = rgba_array(r.image);
    for (const auto& [name, aov] : r.image.aovs) {
        py::array_t<float> a = array_of(aov.data, r.image.height, r.image.width, aov.channels);
        out.aovs[py::str(name)] = a;
        for (const std::string& mask : rt::mask_names())
            if (mask == name && aov.channels == 1) out.masks[py::str(name)] = a.reshape({r.image.height, r.image.width});
    }
    out.total_ms = r.total_ms;
    for (const rt::PassTime& p : r.passes) out.passes[py::str(p.name)] = p.ms;
    for (const auto& [name, value] : r.counters) out.counters[py::str(name)] = value;
    return out;
}

PyRender render(const PyScene& s, const std::string& renderer) {
    if (renderer != "raster" && renderer != "truth")
        throw rt::InputError("", "renderer", "unknown renderer '" + renderer + "' (raster, truth)");
    rt::RenderResult r;
    {
        py::gil_scoped_release free;
        const rt::EffectPlan plan = rt::plan_effects(s.scene);
        r = renderer == "raster" ? rt::render_raster(s.scene, plan) : rt::render_truth(s.scene, plan);
    }
    return to_py(r);
}

// A (H, W, 3|4) float array (or a render's image) as an Image; alpha 1 when absent.
rt::Image image_of(const py::object& value, const char* which) {
    py::object source = py::isinstance<PyRender>(value) ? py::object(value.cast<const PyRender&>().image) : value;
    auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(source);
    if (!a || a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
        throw rt::InputError("", which, "expected an array of shape (height, width, 3 or 4) or a render");
    rt::Image image(int(a.shape(1)), int(a.shape(0)));
    const float* in = a.data();
    const auto channels = std::size_t(a.shape(2));
    for (std::size_t i = 0; i < image.rgba.size(); ++i, in += channels)
        image.rgba[i] = glm::vec4(in[0], in[1], in[2], channels == 4 ? in[3] : 1.0f);
    return image;
}

std::vector<float> mask_of(const py::handle& value, const rt::Image& like, const std::string& name) {
    auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a || a.ndim() != 2 || a.shape(0) != like.height || a.shape(1) != like.width)
        throw rt::InputError("", "masks." + name, "expected an array of shape (height, width) matching the images");
    return std::vector<float>(a.data(), a.data() + a.size());
}

// The same object as report.json's "metrics": {"all": {...}, "masks": {name: {...}}}, reference first.
py::object compare(const py::object& reference, const py::object& test, const std::string& metrics,
                   const py::dict& masks, float threshold) {
    const rt::Image ref = image_of(reference, "reference"), tst = image_of(test, "test");
    std::map<std::string, std::vector<float>> mask_data;
    for (const auto& [name, value] : masks) mask_data[name.cast<std::string>()] = mask_of(value, ref, name.cast<std::string>());
    json out;
    {
        py::gil_scoped_release free;
        rt::MetricOptions o;
        if (!metrics.empty()) o.which = rt::parse_metric_set(metrics);  // "": the command's default set
        o.threshold = threshold;
        const rt::PairMaps maps = rt::compute_maps(ref, tst, rt::display_encoded(ref), rt::display_encoded(tst), o);
        out["all"] = rt::pair_metrics_json(rt::compute_metrics(ref, tst, threshold), maps, o);
        out["masks"] = json::object();
        for (const auto& [name, m] : mask_data)
            out["masks"][name] = rt::pair_metrics_json(rt::compute_metrics(ref, tst, threshold, m.data()), maps, o, m.data());
    }
    return to_python(out);
}

// The report.json `rastertruth run` writes for the scene (no files are written).
py::object run(const PyScene& s, int repeat) {
    json report;
    {
        py::gil_scoped_release free;
        const rt::Comparison c = rt::run_comparison(s.scene, {}, {}, repeat);
        report = rt::report_json(s.scene, c, rt::RunInfo{s.sets, 0});
    }
    return to_python(report);
}

// sweep.csv's rows as dicts (a pandas DataFrame when pandas is importable).
py::object sweep(const PyScene& s, const py::dict& vary, int repeat) {
    rt::SweepSpec spec;
    spec.scene = s.source;
    spec.sets = s.sets;
    spec.repeat = repeat;
    for (const auto& [key, values] : vary) {
        rt::VaryKey k{key.cast<std::string>(), {}};
        for (const py::handle& v : values.cast<py::list>()) k.values.push_back(set_text(v));
        spec.vary.push_back(k);
    }
    rt::SweepTable table;
    {
        py::gil_scoped_release free;
        table = rt::run_sweep(spec);
    }
    json rows = json::array();
    for (const rt::SweepRow& row : table.rows) {
        json r = json::object();
        for (const auto& [column, value] : rt::row_cells(table.spec, row)) r[column] = value;
        rows.push_back(r);
    }
    py::object list = to_python(rows);
    try {
        return py::module_::import("pandas").attr("DataFrame")(list);
    } catch (const py::error_already_set&) {
        return list;
    }
}

} // namespace

PYBIND11_MODULE(rastertruth, m) {
    m.doc() = "rastertruth: chapter 15's real-time texture techniques against their ray-traced truth (docs/python.md)";
    // rastertruth.InputError(ValueError): the command's message, with .file, .key_path and .line
    static py::object input_error =
        py::reinterpret_steal<py::object>(PyErr_NewException("rastertruth.InputError", PyExc_ValueError, nullptr));
    m.attr("InputError") = input_error;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const rt::InputError& e) {
            py::object instance = input_error(py::str(e.what()));
            instance.attr("file") = e.file;
            instance.attr("key_path") = e.key_path;
            instance.attr("line") = e.line;
            PyErr_SetObject(input_error.ptr(), instance.ptr());
        }
    });
    py::class_<PyScene>(m, "Scene")
        .def_property_readonly("name", [](const PyScene& s) { return s.scene.name; })
        .def_property_readonly("width", [](const PyScene& s) { return s.scene.camera.width; })
        .def_property_readonly("height", [](const PyScene& s) { return s.scene.camera.height; })
        .def_property_readonly("source", [](const PyScene& s) { return s.source; })
        .def_property_readonly("resolved", [](const PyScene& s) { return to_python(s.scene.resolved); });
    py::class_<PyRender>(m, "Render")
        .def_readonly("image", &PyRender::image)
        .def_readonly("aovs", &PyRender::aovs)
        .def_readonly("masks", &PyRender::masks)
        .def_readonly("total_ms", &PyRender::total_ms)
        .def_readonly("passes", &PyRender::passes)
        .def_readonly("counters", &PyRender::counters);
    m.def("load_scene", &load, py::arg("path"), py::arg("set") = py::dict(),
          "A scene file (JSON, glTF, OBJ) or built-in scene name, with --set overrides given as a dict");
    m.def("render", &render, py::arg("scene"), py::arg("renderer") = "raster",
          "Renders with 'raster' or 'truth'; returns a Render (image (H, W, 4), aovs, masks, times, counters)");
    m.def("compare", &compare, py::arg("reference"), py::arg("test"), py::arg("metrics") = "",
          py::arg("masks") = py::dict(), py::arg("threshold") = 1e-3f,
          "report.json's metrics object for two images (arrays or renders), the reference first; metrics as "
          "--metric (\"\": the command's default set)");
    m.def("run", &run, py::arg("scene"), py::arg("repeat") = 3, "The report.json of `rastertruth run` as a dict");
    m.def("sweep", &sweep, py::arg("scene"), py::arg("vary"), py::arg("repeat") = 1,
          "sweep.csv's rows for vary={key: [values]}: a list of dicts, or a pandas DataFrame");
}
