#include "app/sweep/plot.h"

#include "core/image_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {

namespace {

// Data range and the plotting area, pixels from the top-left corner.
struct Frame {
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // data range (log10 of x when log_x)
    double left = 72, right = 0, top = 34, bottom = 0;
    bool log_x = false;
    bool log_y = false;
};

struct Tick {
    double value;  // data units
    std::string label;
};

double x_data(const Frame& f, double x) { return f.log_x ? std::log10(x) : x; }
double px(const Frame& f, double x) { return f.left + (x_data(f, x) - f.x0) / (f.x1 - f.x0) * (f.right - f.left); }
double y_data(const Frame& f, double y) { return f.log_y ? std::log10(y) : y; }
double py(const Frame& f, double y) { return f.bottom - (y_data(f, y) - f.y0) / (f.y1 - f.y0) * (f.bottom - f.top); }

void widen(double& lo, double& hi, double pad) {
    if (!(hi > lo)) {
        lo -= 0.5;
        hi += 0.5;
        return;
    }
    double d = (hi - lo) * pad;
    lo -= d;
    hi += d;
}

Frame frame_of(const Plot& p) {
    Frame f;
    f.right = p.width - 300.0;  // the legend lives right of the plot (room for "lights.0.shadow.map_size = 2048")
    f.bottom = p.height - 56.0;
    f.log_x = p.log_x && p.categories.empty();
    f.log_y = p.log_y;
    double inf = std::numeric_limits<double>::infinity();
    double xl = inf, xh = -inf, yh = 0.0, yl = 0.0, ylog_lo = inf, ylog_hi = -inf;
    auto take_x = [&](double x) {
        if (f.log_x && !(x > 0)) return;
        xl = std::min(xl, x_data(f, x));
        xh = std::max(xh, x_data(f, x));
    };
    for (const PlotSeries& s : p.series)
        for (const PlotPoint& q : s.points) {
            if (!std::isfinite(q.x) || !std::isfinite(q.y) || (f.log_y && !(q.y > 0))) continue;
            take_x(q.x);
            if (std::isfinite(q.x_lo) && std::isfinite(q.x_hi)) {
                take_x(q.x_lo);
                take_x(q.x_hi);
            }
            yh = std::max(yh, q.y);
            yl = std::min(yl, q.y);
            ylog_lo = std::min(ylog_lo, q.y > 0 ? std::log10(q.y) : inf);
            ylog_hi = std::max(ylog_hi, q.y > 0 ? std::log10(q.y) : -inf);
        }
    for (const PlotMarkLine& m : p.mark_lines) take_x(m.x);
    if (!p.categories.empty()) xl = -0.5, xh = double(p.categories.size()) - 0.5;
    if (!(xh >= xl)) xl = 0, xh = 1;
    if (p.categories.empty()) widen(xl, xh, 0.05);
    f.x0 = xl, f.x1 = xh, f.y0 = yl, f.y1 = yh > yl ? yh * 1.08 : yl + 1.0;
    if (f.log_y && ylog_hi >= ylog_lo) {
        f.y0 = ylog_lo, f.y1 = ylog_hi;
        widen(f.y0, f.y1, 0.08);
    }
    return f;
}

std::string number_label(double v) { return fmt::format("{:.3g}", v); }

// About five steps of 1, 2 or 5 times a power of ten over [lo, hi].
std::vector<Tick> linear_ticks(double lo, double hi) {
    double raw = (hi - lo) / 5.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
    std::vector<Tick> ticks;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
        ticks.push_back({std::abs(v) < 1e-12 * step ? 0.0 : v, number_label(std::abs(v) < 1e-12 * step ? 0.0 : v)});
    return ticks;
}

// 1, 2, 5 times each power of ten within the (log10) range.
std::vector<Tick> log_ticks(double lo, double hi) {
    std::vector<Tick> ticks;
    for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e)
        for (double m : {1.0, 2.0, 5.0}) {
            double v = m * std::pow(10.0, e);
            if (std::log10(v) >= lo && std::log10(v) <= hi) ticks.push_back({v, number_label(v)});
        }
    return ticks;
}

std::vector<Tick> x_ticks(const Plot& p, const Frame& f) {
    if (!p.categories.empty()) {
        std::vector<Tick> t;
        for (std::size_t i = 0; i < p.categories.size(); ++i) t.push_back({double(i), p.categories[i]});
        return t;
    }
    return f.log_x ? log_ticks(f.x0, f.x1) : linear_ticks(f.x0, f.x1);
}

bool plottable(const Frame& f, const PlotPoint& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && (!f.log_x || q.x > 0) && (!f.log_y || q.y > 0);
}

std::vector<Tick> y_ticks(const Frame& f) { return f.log_y ? log_ticks(f.y0, f.y1) : linear_ticks(f.y0, f.y1); }

// --- SVG ---------------------------------------------------------------------------------------------------

std::string esc(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
    return out;
}

std::string svg_text(double x, double y, const std::string& s, const char* anchor, int size = 12, const char* extra = "") {
    return fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{}\" text-anchor=\"{}\"{}>{}</text>\n", x, y, size,
                       anchor, extra, esc(s));
}

std::string svg_axes(const Plot& p, const Frame& f) {
    std::string s = fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
                                "stroke=\"#000\"/>\n", f.left, f.top, f.right - f.left, f.bottom - f.top);
    for (const Tick& t : x_ticks(p, f)) {
        double x = p.categories.empty() ? px(f, t.value) : f.left + (t.value - f.x0) / (f.x1 - f.x0) * (f.right - f.left);
        s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>\n", x, f.top, f.bottom);
        s += svg_text(x, f.bottom + 16, t.label, "middle");
    }
    for (const Tick& t : y_ticks(f)) {
        double y = py(f, t.value);
        s += fmt::format("<line x1=\"{1:.1f}\" y1=\"{0:.1f}\" x2=\"{2:.1f}\" y2=\"{0:.1f}\" stroke=\"#ddd\"/>\n", y, f.left, f.right);
        s += svg_text(f.left - 6, y + 4, t.label, "end");
    }
    s += svg_text((f.left + f.right) / 2, f.bottom + 38, p.x_label, "middle", 13);
    s += fmt::format("<text transform=\"translate(16,{:.1f}) rotate(-90)\" font-size=\"13\" text-anchor=\"middle\">{}</text>\n",
                     (f.top + f.bottom) / 2, esc(p.y_label));
    return s + svg_text((f.left + f.right) / 2, 20, p.title, "middle", 14, " font-weight=\"bold\"");
}

double point_x(const Plot& p, const Frame& f, double x) {
    return p.categories.empty() ? px(f, x) : f.left + (x - f.x0) / (f.x1 - f.x0) * (f.right - f.left);
}

// The whisker's ends in pixels, when the point has one that the x axis can show.
bool whisker_ends(const Plot& p, const Frame& f, const PlotPoint& q, double& a, double& b) {
    if (!std::isfinite(q.x_lo) || !std::isfinite(q.x_hi) || (f.log_x && !(q.x_lo > 0))) return false;
    a = point_x(p, f, q.x_lo);
    b = point_x(p, f, q.x_hi);
    return true;
}

std::string svg_whisker(const Plot& p, const Frame& f, const PlotPoint& q, const std::string& color) {
    double a = 0, b = 0, y = py(f, q.y);
    if (!whisker_ends(p, f, q, a, b)) return "";
    return fmt::format("<path d=\"M{0:.1f},{2:.1f}H{1:.1f}M{0:.1f},{3:.1f}V{4:.1f}M{1:.1f},{3:.1f}V{4:.1f}\" "
                       "fill=\"none\" stroke=\"{5}\" stroke-width=\"1.5\"/>\n", a, b, y, y - 4, y + 4, color);
}

std::string svg_series(const Plot& p, const Frame& f, const PlotSeries& s) {
    std::string out, path;
    for (const PlotPoint& q : s.points)
        if (plottable(f, q)) path += fmt::format("{}{:.1f},{:.1f}", path.empty() ? "" : " ", point_x(p, f, q.x), py(f, q.y));
    if (s.line && !path.empty())
        out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", path, s.color);
    for (const PlotPoint& q : s.points) {
        if (!plottable(f, q)) continue;
        double x = point_x(p, f, q.x), y = py(f, q.y);
        out += svg_whisker(p, f, q, s.color);
        if (s.markers) out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/>\n", x, y, s.color);
        if (s.ring)
            out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"8\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", x, y, s.color);
        if (!q.label.empty()) out += svg_text(x + 7, y - 7, q.label, "start", 10, " fill=\"#444\"");
    }
    return out;
}

std::string svg_mark_lines(const Plot& p, const Frame& f) {
    std::string out;
    for (const PlotMarkLine& m : p.mark_lines) {
        if (f.log_x && !(m.x > 0)) continue;
        double x = px(f, m.x);
        out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\" stroke-width=\"2\" "
                           "stroke-dasharray=\"6,4\"/>\n", x, f.top, f.bottom, m.color);
        out += svg_text(x - 4, f.top + 14, m.label, "end", 11, (" fill=\"" + m.color + "\"").c_str());
    }
    return out;
}

std::string svg_legend(const Plot& p, const Frame& f) {
    std::string out;
    double y = f.top + 10;
    for (const PlotSeries& s : p.series) {
        double x = f.right + 16;
        if (s.line) out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"2\"/>\n", x - 6, y, x + 6, y, s.color);
        if (s.markers) out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/>\n", x, y, s.color);
        if (s.ring) out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"7\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", x, y, s.color);
        out += svg_text(x + 14, y + 4, s.name, "start", 11);
        y += 20;
    }
    for (const PlotMarkLine& m : p.mark_lines) {
        out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\" stroke-width=\"2\" stroke-dasharray=\"4,3\"/>\n",
                           f.right + 16, y - 7, y + 7, m.color);
        out += svg_text(f.right + 30, y + 4, m.label, "start", 11);
        y += 20;
    }
    return out;
}

// --- raster ------------------------------------------------------------------------------------------------

glm::vec4 linear_color(const std::string& hex) {
    auto channel = [&](int i) { return srgb_to_linear(float(std::stoi(hex.substr(std::size_t(1 + 2 * i), 2), nullptr, 16)) / 255.0f); };
    return glm::vec4(channel(0), channel(1), channel(2), 1.0f);
}

void blend(Image& img, int x, int y, glm::vec4 c, float coverage) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height || coverage <= 0.0f) return;
    glm::vec4& d = img.at(x, y);
    d = d + (c - d) * std::min(coverage, 1.0f);
    d.a = 1.0f;
}

double segment_distance(double x, double y, double ax, double ay, double bx, double by) {
    double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(x - (ax + t * dx), y - (ay + t * dy));
}

// An antialiased segment `width` pixels wide (coverage from the distance to the pixel centre).
void draw_line(Image& img, double ax, double ay, double bx, double by, double width, glm::vec4 c) {
    int x0 = int(std::floor(std::min(ax, bx) - width)), x1 = int(std::ceil(std::max(ax, bx) + width));
    int y0 = int(std::floor(std::min(ay, by) - width)), y1 = int(std::ceil(std::max(ay, by) + width));
    for (int y = std::max(y0, 0); y <= std::min(y1, img.height - 1); ++y)
        for (int x = std::max(x0, 0); x <= std::min(x1, img.width - 1); ++x)
            blend(img, x, y, c, float(width / 2 + 0.5 - segment_distance(x + 0.5, y + 0.5, ax, ay, bx, by)));
}

void draw_dashed(Image& img, double x, double y0, double y1, glm::vec4 c) {
    for (double y = y0; y < y1; y += 10) draw_line(img, x, y, x, std::min(y + 6, y1), 2, c);
}

// A disc of radius r; with `ring`, only its outline 2 pixels wide.
void draw_disc(Image& img, double cx, double cy, double r, glm::vec4 c, bool ring) {
    for (int y = int(cy - r - 2); y <= int(cy + r + 2); ++y)
        for (int x = int(cx - r - 2); x <= int(cx + r + 2); ++x) {
            double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
            blend(img, x, y, c, float(ring ? 1.5 - std::abs(d - r) : r + 0.5 - d));
        }
}

void raster_axes(Image& img, const Plot& p, const Frame& f) {
    glm::vec4 grid = linear_color("#dddddd"), black(0, 0, 0, 1);
    for (const Tick& t : x_ticks(p, f)) {
        double x = point_x(p, f, t.value);
        draw_line(img, x, f.top, x, f.bottom, 1, grid);
        draw_line(img, x, f.bottom, x, f.bottom + 5, 1, black);
    }
    for (const Tick& t : y_ticks(f)) {
        draw_line(img, f.left, py(f, t.value), f.right, py(f, t.value), 1, grid);
        draw_line(img, f.left - 5, py(f, t.value), f.left, py(f, t.value), 1, black);
    }
    draw_line(img, f.left, f.top, f.right, f.top, 1, black);
    draw_line(img, f.left, f.bottom, f.right, f.bottom, 1, black);
    draw_line(img, f.left, f.top, f.left, f.bottom, 1, black);
    draw_line(img, f.right, f.top, f.right, f.bottom, 1, black);
}

void raster_whisker(Image& img, const Plot& p, const Frame& f, const PlotPoint& q, glm::vec4 c) {
    double a = 0, b = 0, y = py(f, q.y);
    if (!whisker_ends(p, f, q, a, b)) return;
    draw_line(img, a, y, b, y, 1.5, c);
    draw_line(img, a, y - 4, a, y + 4, 1.5, c);
    draw_line(img, b, y - 4, b, y + 4, 1.5, c);
}

void raster_series(Image& img, const Plot& p, const Frame& f, const PlotSeries& s) {
    glm::vec4 c = linear_color(s.color);
    const PlotPoint* prev = nullptr;
    for (const PlotPoint& q : s.points) {
        if (!plottable(f, q)) continue;
        if (s.line && prev) draw_line(img, point_x(p, f, prev->x), py(f, prev->y), point_x(p, f, q.x), py(f, q.y), 2, c);
        prev = &q;
    }
    for (const PlotPoint& q : s.points) {
        if (!plottable(f, q)) continue;
        raster_whisker(img, p, f, q, c);
        if (s.markers) draw_disc(img, point_x(p, f, q.x), py(f, q.y), 4, c, false);
        if (s.ring) draw_disc(img, point_x(p, f, q.x), py(f, q.y), 8, c, true);
    }
}

void raster_legend(Image& img, const Plot& p, const Frame& f) {
    double y = f.top + 10, x = f.right + 16;
    for (const PlotSeries& s : p.series) {
        glm::vec4 c = linear_color(s.color);
        if (s.line) draw_line(img, x - 6, y, x + 6, y, 2, c);
        if (s.markers) draw_disc(img, x, y, 4, c, false);
        if (s.ring) draw_disc(img, x, y, 7, c, true);
        y += 20;
    }
    for (const PlotMarkLine& m : p.mark_lines) {
        draw_dashed(img, x, y - 7, y + 7, linear_color(m.color));
        y += 20;
    }
}

} // namespace

bool wants_log_y(const Plot& plot, double decades) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (const PlotSeries& s : plot.series)
        for (const PlotPoint& q : s.points) {
            if (!std::isfinite(q.y)) continue;
            if (q.y <= 0) return false;
            lo = std::min(lo, q.y);
            hi = std::max(hi, q.y);
        }
    return hi > 0 && std::log10(hi / lo) > decades;
}

std::string plot_color(std::size_t i) {
    static const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
    return colors[i % (sizeof(colors) / sizeof(colors[0]))];
}

std::string plot_svg(const Plot& p) {
    Frame f = frame_of(p);
    std::string s = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
                                "font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n",
                                p.width, p.height);
    s += svg_axes(p, f) + svg_mark_lines(p, f);
    for (const PlotSeries& series : p.series) s += svg_series(p, f, series);
    return s + svg_legend(p, f) + "</svg>\n";
}

Image plot_image(const Plot& p) {
    Frame f = frame_of(p);
    Image img(p.width, p.height, glm::vec4(1.0f));
    raster_axes(img, p, f);
    for (const PlotMarkLine& m : p.mark_lines)
        if (!f.log_x || m.x > 0) draw_dashed(img, px(f, m.x), f.top, f.bottom, linear_color(m.color));
    for (const PlotSeries& s : p.series) raster_series(img, p, f, s);
    raster_legend(img, p, f);
    return img;
}

} // namespace rt
