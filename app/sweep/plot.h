// A small 2D plot as plain data, drawn as SVG text (axes, ticks, labels, legend) or rasterized into an Image
// for PNG (the same geometry; no text: the SVG carries the labels). Written here rather than pulled in because
// Debian 12 has no C++ plotting library that writes both SVG and PNG without a runtime tool (gnuplot, Python).
#pragma once

#include "core/image.h"

#include <limits>
#include <string>
#include <vector>

namespace rt {

struct PlotPoint {
    double x = 0.0;      // data units (for a categorical axis: the category's index)
    double y = 0.0;
    std::string label;   // shown beside the marker in the SVG; may be empty
    // A horizontal whisker from x_lo to x_hi with end caps (e.g. a time's q1 .. q3), data units; NaN: none.
    double x_lo = std::numeric_limits<double>::quiet_NaN();
    double x_hi = std::numeric_limits<double>::quiet_NaN();
};

struct PlotSeries {
    std::string name;     // legend entry
    std::string color;    // "#rrggbb", sRGB
    std::vector<PlotPoint> points;
    bool line = false;    // join the points in order
    bool markers = true;  // a filled disc per point
    bool ring = false;    // an open ring per point (drawn over other markers, e.g. to mark a front)
};

// A vertical line at x, dashed, e.g. the truth's time.
struct PlotMarkLine {
    double x = 0.0;
    std::string label;
    std::string color;
};

struct Plot {
    std::string title, x_label, y_label;
    bool log_x = false;                   // log10 x axis; needs x > 0
    bool log_y = false;                   // log10 y axis; points with y <= 0 are left out
    std::vector<std::string> categories;  // non-empty: x is categorical, point x = index into this
    std::vector<PlotSeries> series;
    std::vector<PlotMarkLine> mark_lines;
    int width = 860, height = 420;        // pixels (SVG user units)
};

// An SVG document.
std::string plot_svg(const Plot& plot);

// The same plot drawn into a width x height image, linear RGB, white background.
Image plot_image(const Plot& plot);

// True when the finite y values of the plot are all > 0 and span more than `decades` powers of ten: a linear
// axis would flatten the small ones (e.g. perspective-correct against affine error).
bool wants_log_y(const Plot& plot, double decades = 2.0);

// A palette colour for series i ("#rrggbb").
std::string plot_color(std::size_t i);

} // namespace rt
