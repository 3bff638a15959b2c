#include "report/svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace trajgen::bench {

namespace {

constexpr double kWidth = 720, kHeight = 460;
constexpr double kLeft = 80, kRight = 170, kTop = 40, kBottom = 60;  // plot margins

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// About 5 "nice" ticks (1, 2, 5 times a power of ten) covering [lo, hi].
std::vector<double> linear_ticks(double lo, double hi) {
  const double raw = (hi - lo) / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10) * mag;
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) t.push_back(std::fabs(v) < 1e-12 * step ? 0 : v);
  return t;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v); hi = std::max(hi, v); }
  void finish(bool log_axis) {
    if (!(lo <= hi)) { lo = log_axis ? 0 : 0; hi = 1; }
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) { lo -= 0.5; hi += 0.5; }
    if (log_axis) { lo = std::floor(lo); hi = std::ceil(hi); if (hi == lo) hi += 1; }
    else { const double pad = 0.05 * (hi - lo); lo -= pad; hi += pad; }
  }
};

}  // namespace

std::string chart_svg(const Chart& chart) {
  auto usable = [&](double x, double y) {
    return std::isfinite(x) && std::isfinite(y) && (!chart.log_y || y > 0);
  };
  auto ty = [&](double y) { return chart.log_y ? std::log10(y) : y; };
  Range xr, yr;
  for (const auto& s : chart.series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
      if (usable(s.x[k], s.y[k])) { xr.add(s.x[k]); yr.add(ty(s.y[k])); }
  if (chart.diagonal) {  // same range on both axes
    const double lo = std::min(xr.lo, yr.lo), hi = std::max(xr.hi, yr.hi);
    xr.lo = yr.lo = lo;
    xr.hi = yr.hi = hi;
  }
  xr.finish(false);
  yr.finish(chart.log_y);
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  auto px = [&](double x) { return kLeft + (x - xr.lo) / (xr.hi - xr.lo) * pw; };
  auto py = [&](double v) { return kTop + ph - (v - yr.lo) / (yr.hi - yr.lo) * ph; };

  std::ostringstream o;
  o << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
                   "font-family=\"sans-serif\" font-size=\"12\">\n", kWidth, kHeight);
  o << fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"white\"/>\n", kWidth, kHeight);
  o << fmt::format("<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n",
                   kLeft + pw / 2, escape(chart.title));
  // Grid and ticks.
  for (double t : linear_ticks(xr.lo, xr.hi)) {
    o << fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>\n", px(t), kTop, kTop + ph);
    o << fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:g}</text>\n", px(t), kTop + ph + 16, t);
  }
  std::vector<double> yt;
  if (chart.log_y)
    for (double d = yr.lo; d <= yr.hi + 1e-9; d += 1) yt.push_back(d);
  else
    yt = linear_ticks(yr.lo, yr.hi);
  for (double t : yt) {
    o << fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n", kLeft, py(t), kLeft + pw);
    const std::string label = chart.log_y ? fmt::format("{:g}", std::pow(10.0, t)) : fmt::format("{:g}", t);
    o << fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", kLeft - 6, py(t) + 4, label);
  }
  o << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n",
                   kLeft, kTop, pw, ph);
  o << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", kLeft + pw / 2,
                   kHeight - 18, escape(chart.x_label));
  o << fmt::format("<text transform=\"translate(20,{}) rotate(-90)\" text-anchor=\"middle\">{}{}</text>\n",
                   kTop + ph / 2, escape(chart.y_label), chart.log_y ? " (log scale)" : "");
  if (chart.diagonal)
    o << fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#888\" "
                     "stroke-dasharray=\"5,4\"/>\n", px(xr.lo), py(xr.lo), px(xr.hi), py(xr.hi));
  // Data.
  for (const auto& s : chart.series) {
    std::string poly;
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!usable(s.x[k], s.y[k])) continue;
      const double x = px(s.x[k]), y = py(ty(s.y[k]));
      if (s.connect) poly += fmt::format("{:.1f},{:.1f} ", x, y);
      if (s.hollow)
        o << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"none\" stroke=\"{}\"/>\n", x, y, s.color);
      else
        o << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\" fill-opacity=\"0.75\"/>\n", x, y, s.color);
    }
    if (!poly.empty())
      o << fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\"/>\n", poly, s.color);
  }
  // Legend.
  double ly = kTop + 10;
  for (const auto& s : chart.series) {
    o << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{}\" stroke=\"{}\"/>\n",
                     kLeft + pw + 14, ly, s.hollow ? "none" : s.color, s.color);
    o << fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", kLeft + pw + 32, ly + 11, escape(s.name));
    ly += 20;
  }
  if (chart.diagonal)
    o << fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#666\">dashed: y = x</text>\n", kLeft + pw + 14, ly + 11);
  o << "</svg>\n";
  return o.str();
}

namespace {
void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error(path + ": cannot write");
}
}  // namespace

void write_chart_svg(const std::string& path, const Chart& chart) { write_text(path, chart_svg(chart)); }

void write_histogram_svg(const std::string& path, const std::string& title, const std::string& x_label,
                         const std::vector<ChartSeries>& series, int bins) {
  Range r;
  for (const auto& s : series)
    for (double v : s.x)
      if (std::isfinite(v)) r.add(v);
  if (!(r.lo <= r.hi)) { r.lo = 0; r.hi = 1; }
  if (r.hi <= r.lo) r.hi = r.lo + 1;
  const double width = (r.hi - r.lo) / bins;
  // Drawn as a chart whose series are bar outlines: each bin a closed polyline.
  Chart chart;
  chart.title = title;
  chart.x_label = x_label;
  chart.y_label = "scenarios";
  const double slot = width / (series.size() + 1);
  for (size_t k = 0; k < series.size(); ++k) {
    std::vector<int> count(static_cast<size_t>(bins), 0);
    for (double v : series[k].x)
      if (std::isfinite(v)) ++count[static_cast<size_t>(std::min(bins - 1, static_cast<int>((v - r.lo) / width)))];
    ChartSeries bars{series[k].name, series[k].color, {}, {}, true};
    bars.x.push_back(r.lo);
    bars.y.push_back(0);
    for (int b = 0; b < bins; ++b) {  // a step outline per series, offset so they stay apart
      const double x0 = r.lo + b * width + k * slot, x1 = x0 + slot;
      bars.x.insert(bars.x.end(), {x0, x0, x1, x1});
      bars.y.insert(bars.y.end(), {0.0, double(count[static_cast<size_t>(b)]), double(count[static_cast<size_t>(b)]), 0.0});
    }
    chart.series.push_back(bars);
  }
  // Circles at every outline corner would clutter: render, then drop them.
  std::string svg = chart_svg(chart);
  std::string cleaned;
  std::istringstream in(svg);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("<circle", 0) != 0) cleaned += line + "\n";
  write_text(path, cleaned);
}

}  // namespace trajgen::bench
