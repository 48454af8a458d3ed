#include "analysis/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/image_io.hpp"

namespace tessera::analysis {
namespace {

constexpr int kWidth = 1060, kHeight = 600;
constexpr int kLeft = 90, kRight = 350, kTop = 50, kBottom = 70;

struct Rgb {
    float r, g, b;
};
const Rgb kPalette[] = {{0.12f, 0.47f, 0.71f}, {1.0f, 0.5f, 0.05f},  {0.17f, 0.63f, 0.17f}, {0.84f, 0.15f, 0.16f},
                        {0.58f, 0.4f, 0.74f},  {0.55f, 0.34f, 0.29f}, {0.89f, 0.47f, 0.76f}, {0.5f, 0.5f, 0.5f},
                        {0.74f, 0.74f, 0.13f}, {0.09f, 0.75f, 0.81f}, {0.0f, 0.2f, 0.5f},    {0.45f, 0.45f, 0.0f},
                        {0.0f, 0.45f, 0.4f},   {0.55f, 0.0f, 0.3f}};
const Rgb kBlack{0.0f, 0.0f, 0.0f}, kGrid{0.85f, 0.85f, 0.85f};

struct Line {
    double x0, y0, x1, y1;
    Rgb colour;
    int width;
    bool dashed;
};
struct Marker {
    double x, y;
    Rgb colour;
};
struct Text {
    double x, y;
    std::string text;
    int size;
    int align;  // -1 left, 0 centre, 1 right
    bool vertical;
};
struct Canvas {
    std::vector<Line> lines;
    std::vector<Marker> markers;
    std::vector<Text> texts;
};

struct Axis {
    double lo, hi;
    bool log;
    double map(double v, double a, double b) const {
        const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
        return a + t * (b - a);
    }
};

Axis make_axis(const Chart& c, bool x) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const bool log = x ? c.log_x : c.log_y;
    for (const auto& s : c.series)
        for (const auto& p : s.points) {
            const double v = x ? p.x : p.y;
            if (!std::isfinite(v) || (log && !(v > 0.0))) continue;
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
    if (!std::isfinite(lo)) lo = 1.0, hi = 10.0;
    if (log) {
        lo = std::pow(10.0, std::floor(std::log10(lo) * 4.0) / 4.0);
        hi = std::pow(10.0, std::ceil(std::log10(hi) * 4.0 + 1e-9) / 4.0);
        if (hi <= lo) hi = lo * 10.0;
    } else {
        const double pad = hi > lo ? 0.05 * (hi - lo) : 1.0;
        lo -= pad, hi += pad;
    }
    return {lo, hi, log};
}

std::string number(double v) {
    char buf[32];
    if (v != 0.0 && (std::fabs(v) < 1e-3 || std::fabs(v) >= 1e5)) std::snprintf(buf, sizeof buf, "%.0e", v);
    else std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::vector<double> ticks(const Axis& a) {
    std::vector<double> t;
    if (a.log) {
        const double decades = std::log10(a.hi / a.lo);
        for (double d = std::floor(std::log10(a.lo)); d <= std::ceil(std::log10(a.hi)); d += 1.0)
            for (double m : decades > 2.5 ? std::vector<double>{1.0} : std::vector<double>{1.0, 2.0, 5.0}) {
                const double v = m * std::pow(10.0, d);
                if (v >= a.lo * 0.999 && v <= a.hi * 1.001) t.push_back(v);
            }
    } else {
        const double raw = (a.hi - a.lo) / 6.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
        const double step = raw / mag < 2.0 ? 2.0 * mag : (raw / mag < 5.0 ? 5.0 * mag : 10.0 * mag);
        for (double v = std::ceil(a.lo / step) * step; v <= a.hi; v += step) t.push_back(v);
    }
    return t;
}

Canvas layout(const Chart& c) {
    Canvas cv;
    const Axis ax = make_axis(c, true), ay = make_axis(c, false);
    const double x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
    for (double t : ticks(ax)) {
        const double px = ax.map(t, x0, x1);
        cv.lines.push_back({px, y0, px, y1, kGrid, 1, false});
        cv.texts.push_back({px, y0 + 18, number(t), 12, 0, false});
    }
    for (double t : ticks(ay)) {
        const double py = ay.map(t, y0, y1);
        cv.lines.push_back({x0, py, x1, py, kGrid, 1, false});
        cv.texts.push_back({x0 - 6, py + 4, number(t), 12, 1, false});
    }
    cv.lines.push_back({x0, y0, x1, y0, kBlack, 1, false});
    cv.lines.push_back({x0, y0, x0, y1, kBlack, 1, false});
    cv.texts.push_back({(x0 + x1) / 2, 28, c.title, 16, 0, false});
    cv.texts.push_back({(x0 + x1) / 2, kHeight - 22.0, c.x_label, 13, 0, false});
    cv.texts.push_back({24, (y0 + y1) / 2, c.y_label, 13, 0, true});
    int legend_y = kTop + 10;
    for (std::size_t si = 0; si < c.series.size(); ++si) {
        const ChartSeries& s = c.series[si];
        const Rgb col = s.emphasis ? kBlack : kPalette[si % (sizeof kPalette / sizeof kPalette[0])];
        double px_prev = 0, py_prev = 0;
        bool have_prev = false;
        for (const ChartPoint& p : s.points) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || (ax.log && !(p.x > 0)) || (ay.log && !(p.y > 0))) continue;
            const double px = ax.map(p.x, x0, x1), py = ay.map(p.y, y0, y1);
            if ((s.connect || s.emphasis) && have_prev) cv.lines.push_back({px_prev, py_prev, px, py, col, s.emphasis ? 2 : 1, s.emphasis});
            if (!s.emphasis) cv.markers.push_back({px, py, col});
            if (!p.label.empty()) cv.texts.push_back({px + 6, py - 5, p.label, 10, -1, false});
            px_prev = px, py_prev = py, have_prev = true;
        }
        const double lx = kWidth - kRight + 16;
        if (s.emphasis) cv.lines.push_back({lx - 4, legend_y - 4.0, lx + 10, legend_y - 4.0, col, 2, true});
        else cv.markers.push_back({lx + 3, legend_y - 4.0, col});
        cv.texts.push_back({lx + 16, legend_y + 0.0, s.name, 12, -1, false});
        legend_y += 20;
    }
    return cv;
}

std::string escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        if (ch == '<') out += "&lt;";
        else if (ch == '>') out += "&gt;";
        else if (ch == '&') out += "&amp;";
        else out += ch;
    }
    return out;
}

std::string css(Rgb c) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(c.r * 255 + 0.5f), static_cast<int>(c.g * 255 + 0.5f),
                  static_cast<int>(c.b * 255 + 0.5f));
    return buf;
}

const char* font_file() {
    static const char* const candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                             "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
    for (const char* f : candidates)
        if (std::filesystem::exists(f)) return f;
    return nullptr;
}

}  // namespace

std::vector<std::size_t> pareto_front(const std::vector<ChartPoint>& pts) {
    std::vector<std::size_t> order(pts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return pts[a].x != pts[b].x ? pts[a].x < pts[b].x : pts[a].y < pts[b].y;
    });
    std::vector<std::size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i : order)
        if (pts[i].y < best) front.push_back(i), best = pts[i].y;
    return front;
}

std::string chart_svg(const Chart& c) {
    const Canvas cv = layout(c);
    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(kWidth) + "\" height=\"" +
                    std::to_string(kHeight) + "\" font-family=\"DejaVu Sans, sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    char buf[512];
    for (const Line& l : cv.lines) {
        std::snprintf(buf, sizeof buf, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%d\"%s/>\n",
                      l.x0, l.y0, l.x1, l.y1, css(l.colour).c_str(), l.width, l.dashed ? " stroke-dasharray=\"6,4\"" : "");
        s += buf;
    }
    for (const Marker& m : cv.markers) {
        std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>\n", m.x, m.y, css(m.colour).c_str());
        s += buf;
    }
    for (const Text& t : cv.texts) {
        const char* anchor = t.align < 0 ? "start" : (t.align > 0 ? "end" : "middle");
        std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"%d\" text-anchor=\"%s\"%s>", t.x, t.y, t.size,
                      anchor, t.vertical ? (" transform=\"rotate(-90 " + std::to_string(t.x) + " " + std::to_string(t.y) + ")\"").c_str() : "");
        s += buf + escape(t.text) + "</text>\n";
    }
    return s + "</svg>\n";
}

void write_chart(const Chart& c, const std::filesystem::path& svg, const std::filesystem::path& png) {
    io::write_text_atomically(svg, chart_svg(c));
    const Canvas cv = layout(c);
    OIIO::ImageBuf buf(OIIO::ImageSpec(kWidth, kHeight, 3, OIIO::TypeDesc::FLOAT));
    const float white[3] = {1.0f, 1.0f, 1.0f};
    OIIO::ImageBufAlgo::fill(buf, white);
    for (const Line& l : cv.lines) {
        const float col[3] = {l.colour.r, l.colour.g, l.colour.b};
        for (int w = 0; w < l.width; ++w) {
            const bool horizontal = std::fabs(l.y1 - l.y0) < std::fabs(l.x1 - l.x0);
            const int dx = horizontal ? 0 : w, dy = horizontal ? w : 0;
            OIIO::ImageBufAlgo::render_line(buf, static_cast<int>(l.x0) + dx, static_cast<int>(l.y0) + dy,
                                            static_cast<int>(l.x1) + dx, static_cast<int>(l.y1) + dy, col);
        }
    }
    for (const Marker& m : cv.markers) {
        const float col[3] = {m.colour.r, m.colour.g, m.colour.b};
        OIIO::ImageBufAlgo::render_box(buf, static_cast<int>(m.x) - 3, static_cast<int>(m.y) - 3, static_cast<int>(m.x) + 3,
                                       static_cast<int>(m.y) + 3, col, true);
    }
    const char* font = font_file();
    if (font == nullptr) warn(png.string() + ": no TrueType font found (install fonts-dejavu-core); the chart has no text");
    else {
        const float black[3] = {0.0f, 0.0f, 0.0f};
        for (const Text& t : cv.texts) {
            if (t.vertical) continue;  // OIIO draws horizontal text only; the SVG has the y label
            const auto align = t.align < 0 ? OIIO::ImageBufAlgo::TextAlignX::Left
                               : t.align > 0 ? OIIO::ImageBufAlgo::TextAlignX::Right
                                             : OIIO::ImageBufAlgo::TextAlignX::Center;
            OIIO::ImageBufAlgo::render_text(buf, static_cast<int>(t.x), static_cast<int>(t.y), t.text, t.size, font, black, align);
        }
        // The y label, horizontal, above the axis.
        for (const Text& t : cv.texts)
            if (t.vertical) OIIO::ImageBufAlgo::render_text(buf, kLeft - 60, kTop - 12, t.text, t.size, font, black);
    }
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(kWidth) * kHeight * 3);
    buf.get_pixels(OIIO::ROI(0, kWidth, 0, kHeight, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, rgb.data());
    io::write_png(png, kWidth, kHeight, 3, rgb.data());
}

}  // namespace tessera::analysis
