// The SVG picture: well-formed XML, one silhouette per obstacle and panel,
// written atomically.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_verify_helpers.hpp"
#include "verify/svg_plot.hpp"

using namespace trajgen;

namespace {

// Minimal well-formedness: every tag closes in order, attributes are quoted,
// no stray '<' or '&' in text.
bool well_formed(const std::string& xml, std::string& why) {
  std::vector<std::string> open;
  size_t i = 0;
  while (i < xml.size()) {
    if (xml[i] == '&') {
      const size_t semi = xml.find(';', i);
      if (semi == std::string::npos || semi - i > 8) { why = "bare & at " + std::to_string(i); return false; }
      i = semi + 1;
      continue;
    }
    if (xml[i] != '<') { ++i; continue; }
    const size_t end = xml.find('>', i);
    if (end == std::string::npos) { why = "unterminated tag"; return false; }
    std::string tag = xml.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) { why = "'<' inside a tag: " + tag; return false; }
    size_t quotes = 0;
    for (char c : tag) quotes += c == '"' ? 1 : 0;
    if (quotes % 2 != 0) { why = "unbalanced quotes: " + tag; return false; }
    if (tag[0] == '?' || tag[0] == '!') {
    } else if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) { why = "closing " + name + " does not match"; return false; }
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
    i = end + 1;
  }
  if (!open.empty()) { why = "unclosed " + open.back(); return false; }
  return true;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

Scenario three_obstacles() {
  Scenario sc;
  Obstacle a;
  a.center = {40, 15, 12};
  a.semi_axes = {8, 6, 5};
  a.exponents = {2, 4, 2};
  Obstacle b = a;
  b.center = {70, -20, 5};
  b.exponents = {6, 6, 10};
  Obstacle c = a;
  c.center = {60, 30, 10};
  c.moving = true;
  c.speed = 3;
  c.heading = -1.2;
  c.path_angle = 0.1;
  sc.obstacles = {a, b, c};
  return sc;
}

}  // namespace

TEST_CASE("the SVG is well-formed and draws every obstacle in both panels", "[verify][svg]") {
  const Spec spec;
  const Scenario sc = three_obstacles();
  const Trajectory tr = verify_test::straight_line(spec, sc, 9.0);
  const std::string svg = render_svg_plot(spec, sc, tr);
  std::string why;
  CHECK(well_formed(svg, why));
  INFO(why);
  CHECK(count(svg, "class=\"obstacle\"") == 2 * sc.obstacles.size());
  CHECK(count(svg, "class=\"clearance\"") == 2 * sc.obstacles.size());
  CHECK(count(svg, "class=\"obstacle-t0\"") == 2);  // the moving one, faint, per panel
  CHECK(count(svg, "class=\"track\"") == 2);
  CHECK(count(svg, "class=\"trajectory\"") == 2);
  CHECK(count(svg, "<circle") >= 2 * tr.points.size());
  CHECK(svg.find("Top view") != std::string::npos);
  CHECK(svg.find("Side view") != std::string::npos);
  CHECK(svg.find("nan") == std::string::npos);
}

TEST_CASE("write_svg_plot writes the file atomically", "[verify][svg]") {
  const Spec spec;
  const Scenario sc = three_obstacles();
  const Trajectory tr = verify_test::straight_line(spec, sc, 9.0);
  const auto dir = std::filesystem::temp_directory_path() / "trajgen_verify_svg_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "plot.svg";
  write_svg_plot(path.string(), spec, sc, tr);
  std::ifstream f(path);
  std::stringstream text;
  text << f.rdbuf();
  CHECK(text.str() == render_svg_plot(spec, sc, tr));
  CHECK_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  CHECK_THROWS(write_svg_plot((dir / "no_such_dir" / "plot.svg").string(), spec, sc, tr));
  std::filesystem::remove_all(dir);
}
