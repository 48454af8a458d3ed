#pragma once
// Scatter/line charts of error against run time, written as SVG (for the docs, scalable,
// readable text) and as PNG (drawn with OpenImageIO's render_line/render_text, for anything
// that wants pixels). Both come from one list of drawing primitives, so they always agree.
#include <filesystem>
#include <string>
#include <vector>

namespace tessera::analysis {

struct ChartPoint {
    double x = 0.0, y = 0.0;
    std::string label;  // drawn beside the point when non-empty
};

struct ChartSeries {
    std::string name;
    std::vector<ChartPoint> points;
    bool connect = false;  // draw a line through the points in order
    bool emphasis = false; // a thicker dashed line (the Pareto front)
};

struct Chart {
    std::string title, x_label, y_label;
    bool log_x = true, log_y = true;
    std::vector<ChartSeries> series;
};

std::string chart_svg(const Chart& chart);
// Writes both files atomically. Text needs a TrueType font (Debian's fonts-dejavu-core); without
// one the PNG is drawn without text and a warning says so.
void write_chart(const Chart& chart, const std::filesystem::path& svg, const std::filesystem::path& png);

// Indices of the points no other point beats in both x and y (smaller is better in both),
// sorted by x: the Pareto front of error against time.
std::vector<std::size_t> pareto_front(const std::vector<ChartPoint>& points);

}  // namespace tessera::analysis
