// Small, readable SVG charts for the benchmark report: axes with ticks and
// labels, a legend, points/lines or histogram bars, optional log-10 y axis
// and an optional y = x reference line.
#pragma once
#include <string>
#include <vector>

namespace trajgen::bench {

struct ChartSeries {
  std::string name;
  std::string color;          // CSS colour
  std::vector<double> x, y;   // non-finite values (and y <= 0 on a log axis) are skipped
  bool connect = false;       // draw a polyline through the points
  bool hollow = false;        // open markers (e.g. answers that did not verify)
};

struct Chart {
  std::string title, x_label, y_label;
  bool log_y = false;
  bool diagonal = false;      // draw y = x (for cost-vs-cost scatter)
  std::vector<ChartSeries> series;
};

// Scatter / line chart.
void write_chart_svg(const std::string& path, const Chart& chart);

// Histogram of each series' x values on common bins (bars side by side).
void write_histogram_svg(const std::string& path, const std::string& title,
                         const std::string& x_label, const std::vector<ChartSeries>& series,
                         int bins = 20);

// Renders to a string (what the two writers put in their files).
std::string chart_svg(const Chart& chart);

}  // namespace trajgen::bench
