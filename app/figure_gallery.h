// `rastertruth figures`: chapter 15's figures that show a technique (15.1 to 15.11), each rendered from a
// shipped scene with both renderers, as a gallery: index.html and one page per figure with a caption in our
// own words, raster beside truth, the error map, the run's numbers and the report's explanations
// (app/report_prose.h). Each figure's full run (report.html, report.json, images) is in its own folder.
#pragma once

#include <string>
#include <vector>

namespace rt {

// One figure of the chapter and the scene that reproduces it.
struct FigureSpec {
    std::string figure;   // "15.1"
    std::string page;     // file stem of its page and folder, "fig15_1"
    std::string scene;    // a built-in scene's name (app/scene_library.h)
    std::vector<std::string> sets;  // --set overrides on top of the scene, "key=value"
    std::string caption;  // what the chapter's figure shows and what this page shows, HTML
};

// The figures with a technique, in the chapter's order. 15.5 (a photograph, a model and a projector-mapped
// render of a building) has none of its own: its technique is 15.4's.
const std::vector<FigureSpec>& figure_specs();

struct GalleryOptions {
    std::string out_dir = "out/figures";
    int width = 256, height = 256;  // every figure's image size
};

// Renders every figure and writes the gallery; returns the path of index.html. A figure whose scene cannot be
// loaded (e.g. its environment map is absent) gets a page that says why, with no images. Throws InputError
// when the folder cannot be written.
std::string write_gallery(const GalleryOptions& options);

} // namespace rt
