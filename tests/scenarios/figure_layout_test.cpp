// What a reader sees in the figures: the binding point on every section,
// sections through it, styles that tell the cube from the paper's, labels
// that do not overlap (by the estimated text boxes of figures/layout.hpp),
// the sweep's axis in the paper's symbol.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"
#include "figures/figures.hpp"
#include "figures/layout.hpp"
#include "figures/log_plot.hpp"
#include "svg_reader.hpp"

namespace fig = dexcube::scenarios::figures;
using dexcube::Box;
using dexcube::Interval;
using dexcube::PaveResult;
using fig::PixelBox;
using namespace svg_reader;

namespace {

// The box of a <text> element as layout.hpp estimates it, with the
// rotation the y-axis labels use (rotate(-90 x y)).
PixelBox box_of(const Element& e) {
  const double size = std::stod(style(e, "font-size", "12"));
  const std::string a = style(e, "text-anchor", "start");
  const fig::Anchor anchor = a == "middle" ? fig::Anchor::Middle : a == "end" ? fig::Anchor::End : fig::Anchor::Start;
  const double x = attr(e, "x"), y = attr(e, "y");
  const std::string text = unescaped(e.text);
  if (style(e, "transform").rfind("rotate(-90", 0) == 0) {
    // Turned a quarter counter-clockwise about (x, y): the text runs upwards
    // and its ascent points left.
    const PixelBox b = fig::text_box(x, y, text, size, anchor);
    return {x - (y - b.y0), y - (b.x1 - x), x + (b.y1 - y), y + (x - b.x0)};
  }
  return fig::text_box(x, y, text, size, anchor);
}

// Every pair of non-empty texts whose boxes overlap, as "a / b".
std::vector<std::string> overlapping_texts(const std::vector<Element>& xs) {
  std::vector<const Element*> texts;
  for (const Element& e : xs) {
    if (e.name == "text" && !unescaped(e.text).empty()) texts.push_back(&e);
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    for (std::size_t j = i + 1; j < texts.size(); ++j) {
      if (fig::overlaps(box_of(*texts[i]), box_of(*texts[j]))) {
        out.push_back(unescaped(texts[i]->text) + " / " + unescaped(texts[j]->text));
      }
    }
  }
  return out;
}

// Every title and subtitle line whose box reaches beyond the canvas's
// right edge (the <svg> element's width), as its text. (The legend is
// sized by its own, narrower estimate, Svg::legend_width.)
std::vector<std::string> titles_beyond_canvas(const std::vector<Element>& xs) {
  double width = 0.0;
  for (const Element& e : xs) {
    if (e.name == "svg") width = attr(e, "width");
  }
  std::vector<std::string> out;
  for (const Element& e : xs) {
    const auto c = e.attrs.find("class");
    const bool title = c != e.attrs.end() && (c->second == "title" || c->second == "subtitle");
    if (e.name == "text" && title && box_of(e).x1 > width) out.push_back(unescaped(e.text));
  }
  return out;
}

std::vector<const Element*> with_class(const std::vector<Element>& xs, const std::string& name,
                                       const std::string& cls) {
  std::vector<const Element*> out;
  for (const Element& e : xs) {
    const auto c = e.attrs.find("class");
    if (e.name == name && c != e.attrs.end() && c->second == cls) out.push_back(&e);
  }
  return out;
}

// The centre of a diamond written by diamond_points(): its first point is
// the top corner, its third the bottom one.
std::pair<double, double> diamond_center(const Element& e) {
  std::istringstream in(e.attrs.at("points"));
  double x[4], y[4];
  char comma = 0;
  for (int i = 0; i < 4; ++i) in >> x[i] >> comma >> y[i];
  return {x[0], (y[0] + y[2]) / 2};
}

Box box3(double x0, double x1, double y0, double y1, double z0, double z1) {
  return {Interval(x0, x1), Interval(y0, y1), Interval(z0, z1)};
}

PaveResult spatial_paving() {
  PaveResult p;
  p.dimension = 3;
  p.inner = {box3(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5)};
  p.boundary = {box3(0.5, 0.6, -0.5, 0.5, -0.5, 0.5)};
  p.outer = {box3(-1, -0.5, -1, 1, -1, 1)};
  return p;
}

}  // namespace

TEST_CASE("layout: text boxes, overlaps and the label placer", "[figures][layout]") {
  CHECK(fig::glyph_count("\u03bb (R\u2032)") == 6);  // λ, space, (, R, ′, )
  const PixelBox b = fig::text_box(100, 50, "abcd", 10, fig::Anchor::End);
  CHECK(b.x1 == Approx(100));
  CHECK(b.x0 == Approx(100 - 4 * 6.2));
  CHECK(b.y0 == Approx(42));
  CHECK(b.y1 == Approx(52.5));
  CHECK(fig::overlaps({0, 0, 10, 10}, {9, 9, 20, 20}));
  CHECK_FALSE(fig::overlaps({0, 0, 10, 10}, {10, 0, 20, 10}));  // touching is not overlapping

  // Five points a few pixels apart, each with a long label: the placer
  // must spread them so that no two boxes, and no box and a marker, meet.
  const std::vector<std::pair<double, double>> pts{{200, 200}, {204, 203}, {208, 200}, {212, 203}, {216, 200}};
  const std::vector<std::string_view> labels{"1e3", "1.1e4", "9.7e4", "1e6", "1e5"};
  std::vector<PixelBox> markers;
  for (const auto& [x, y] : pts) markers.push_back({x - 4, y - 4, x + 4, y + 4});
  const auto placed = fig::place_labels(pts, labels, 10, markers, {0, 0, 400, 400});
  REQUIRE(placed.size() == 5);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    for (const PixelBox& m : markers) CHECK_FALSE(fig::overlaps(placed[i].box, m));
    for (std::size_t j = i + 1; j < placed.size(); ++j) CHECK_FALSE(fig::overlaps(placed[i].box, placed[j].box));
    CHECK(placed[i].box.x0 >= 0);
    // Each label stays next to its own point.
    CHECK(std::abs(placed[i].x - pts[i].first) < 60);
  }
  // With no room at all a label is still placed (overlapping least).
  const auto cramped = fig::place_labels({{5, 5}}, {"long label"}, 10, {}, {0, 0, 10, 10});
  CHECK(cramped.size() == 1);
}

TEST_CASE("sections go through the binding point, moved onto the cube's faces", "[figures][layout]") {
  fig::CubeFigure cube{{0.25, 0.25, 0.5}, 0.4, 0.41, dexcube::Point{0.4502, 0.3, 0.1}, "\u03c8\u2083 > \u03c8max"};
  // x beyond the +x face (0.45), y within the cube's span, z below its bottom face (0.3).
  const dexcube::Point t = fig::section_planes(cube.center, cube);
  CHECK(t[0] == Approx(0.45));
  CHECK(t[1] == 0.3);
  CHECK(t[2] == Approx(0.3));
  fig::CubeFigure plain = cube;
  plain.binding.reset();
  CHECK(fig::section_planes(plain.center, plain) == plain.center);

  fig::FigureInfo info;
  info.title = "orthoglide";
  info.cylinders = dexcube::make_machine(dexcube::orthoglide_spec("1")).description.cylinders;
  const fig::CubeFigure paper{{0.25, 0.25, 0.5}, 0.38, std::nullopt};
  const auto xs = parse_xml(fig::sections_svg(spatial_paving(), info, cube.center, cube, paper));
  const auto headings = with_class(xs, "text", "panel-title");
  REQUIRE(headings.size() == 3);
  CHECK(unescaped(headings[0]->text) == "x\u2013y section at z = 0.3, the cube's bottom face");
  CHECK(unescaped(headings[1]->text) == "y\u2013z section at x = 0.45, the cube's +x face");
  CHECK(unescaped(headings[2]->text) == "x\u2013z section at y = 0.3 (through the binding point)");

  // One diamond per panel, where the panel's map puts the point: measured
  // from the cube's square in the same panel (x-y, y-z, x-z).
  const auto diamonds = with_class(xs, "polygon", "binding");
  const auto squares = with_class(xs, "rect", "cube");
  REQUIRE(diamonds.size() == 3);
  REQUIRE(squares.size() == 3);
  const int axes[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  for (int i = 0; i < 3; ++i) {
    const Element& sq = *squares[static_cast<std::size_t>(i)];
    const double scale = attr(sq, "width") / cube.edge;
    const auto [a, b] = std::pair{axes[i][0], axes[i][1]};
    const double left = cube.center[static_cast<std::size_t>(a)] - 0.2;
    const double top = cube.center[static_cast<std::size_t>(b)] + 0.2;
    const auto [cx, cy] = diamond_center(*diamonds[static_cast<std::size_t>(i)]);
    CHECK(cx == Approx(attr(sq, "x") + ((*cube.binding)[static_cast<std::size_t>(a)] - left) * scale).margin(0.05));
    CHECK(cy == Approx(attr(sq, "y") + (top - (*cube.binding)[static_cast<std::size_t>(b)]) * scale).margin(0.05));
  }
  // The legend names it, and draws the diamond as the panels do.
  bool named = false;
  for (const Element& e : xs) named |= e.name == "text" && inside_class(e, "legend") && e.text == "binding point (proven outside W)";
  CHECK(named);
  CHECK(count(xs, "polygon", "legend") == 1);

  // The certified cube and the paper's differ in colour and in line style,
  // and the legend draws each with the figure's stroke and dashes.
  const Element& c = *squares[0];
  const Element& r = *with_class(xs, "rect", "reference").at(0);
  CHECK(c.attrs.at("stroke") != r.attrs.at("stroke"));
  CHECK(c.attrs.count("stroke-dasharray") == 0);
  REQUIRE(r.attrs.count("stroke-dasharray") == 1);
  CHECK(c.attrs.at("fill") == "none");  // no tint that would blend with the inner boxes
  std::size_t matching = 0;
  for (const Element& e : xs) {
    if (e.name != "rect" || !inside_class(e, "legend") || !e.attrs.count("stroke")) continue;
    const bool as_cube = e.attrs.at("stroke") == c.attrs.at("stroke") && e.attrs.at("stroke-width") == c.attrs.at("stroke-width") &&
                         !e.attrs.count("stroke-dasharray");
    const bool as_ref = e.attrs.at("stroke") == r.attrs.at("stroke") && e.attrs.at("stroke-width") == r.attrs.at("stroke-width") &&
                        e.attrs.count("stroke-dasharray") && e.attrs.at("stroke-dasharray") == r.attrs.at("stroke-dasharray");
    matching += as_cube || as_ref;
  }
  CHECK(matching == 2);
  CHECK(overlapping_texts(xs).empty());
}

TEST_CASE("without a binding point the sections go through the centre and mark nothing", "[figures][layout]") {
  fig::FigureInfo info;
  info.title = "orthoglide";
  const fig::CubeFigure cube{{0.25, 0.25, 0.5}, 0.4, std::nullopt};
  const auto xs = parse_xml(fig::sections_svg(spatial_paving(), info, cube.center, cube));
  CHECK(with_class(xs, "polygon", "binding").empty());
  const auto headings = with_class(xs, "text", "panel-title");
  REQUIRE(headings.size() == 3);
  CHECK(unescaped(headings[0]->text) == "x\u2013y section at z = 0.5 (the centre)");
  // No cylinders given (as for the Delta): none in the legend either.
  for (const Element& e : xs) {
    if (e.name == "text" && inside_class(e, "legend")) CHECK(e.text.find("cylinders") == std::string::npos);
  }
}

TEST_CASE("sweep SVG: bracket labels clear of each other, of the dots and rings, ticks with one format",
          "[figures][layout]") {
  // Crowded on purpose: edges and paper values almost equal, points close.
  std::vector<fig::SweepPointFigure> pts;
  for (int k = 0; k <= 8; ++k) {
    const double e = 0.52 - 0.025 * k;
    pts.push_back({0.025 * k, e, e + 0.001, e - 0.004});
  }
  const auto xs = parse_xml(fig::sweep_svg(pts, "uranesx sweep", "\u03bb (R\u2032 = 7/13 + \u03bb)", "square edge"));
  const auto problems = overlapping_texts(xs);
  CHECK(problems.empty());
  for (const std::string& p : problems) WARN(p);
  std::vector<PixelBox> marks;
  for (const Element& e : xs) {
    if (e.name == "circle" && (inside_class(e, "edges") || inside_class(e, "paper"))) {
      const double r = attr(e, "r");
      marks.push_back({attr(e, "cx") - r, attr(e, "cy") - r, attr(e, "cx") + r, attr(e, "cy") + r});
    }
  }
  REQUIRE(marks.size() == 18);
  std::size_t labels = 0;
  for (const Element& e : xs) {
    if (e.name != "text" || !inside_class(e, "bracket-labels")) continue;
    ++labels;
    for (const PixelBox& m : marks) CHECK_FALSE(fig::overlaps(box_of(e), m));
  }
  CHECK(labels == 9);
  // Tick labels of one axis share their number of decimals.
  std::map<std::string, std::set<std::size_t>> decimals_by_axis;
  for (const Element& e : xs) {
    if (e.name != "text" || !inside_class(e, "ticks")) continue;
    const std::string t = unescaped(e.text);
    const auto dot = t.find('.');
    decimals_by_axis[style(e, "text-anchor")].insert(dot == std::string::npos ? 0 : t.size() - dot - 1);
  }
  // x ticks (middle) of both panels, y ticks (end) of each panel.
  CHECK(decimals_by_axis["middle"].size() == 1);
}

TEST_CASE("log-log panels: each quantity on its own axis, ticks all 10^n, labels clear", "[figures][layout]") {
  CHECK(fig::decade_label(-3) == "10\u207b\u00b3");
  CHECK(fig::decade_label(0) == "10\u2070");
  CHECK(fig::decade_label(12) == "10\u00b9\u00b2");
  using M = fig::LogSeries::Marker;
  // Two sampling series crossing each other with labels on every point, as
  // the benchmark's UraneSX panel does, and a certified series beside them.
  fig::LogPanel sampling{"sampling", "wall time [s]", "sampling error |edge \u2212 H|",
                         {{"grid", "#d55e00", M::Circle, "", {}}, {"Sobol", "#009e73", M::Square, "5 3", {}}}};
  fig::LogPanel certified{"certified", "wall time [s]", "bracket width edge_upper \u2212 edge",
                          {{"certified", "#0072b2", M::Triangle, "", {}}}};
  const std::vector<double> t{3e-4, 8e-4, 5e-3, 5e-2, 0.7};
  const std::vector<double> grid{0.18, 9e-3, 4.6e-3, 5e-3, 1.3e-3}, sobol{0.11, 0.024, 0.015, 5e-3, 1.8e-3};
  const std::vector<std::string> n{"100", "1,024", "10,000", "99,856", "1,000,000"};
  for (std::size_t i = 0; i < t.size(); ++i) {
    sampling.series[0].points.push_back({t[i], grid[i], n[i]});
    sampling.series[1].points.push_back({t[i] * 1.2, sobol[i], n[i]});
  }
  for (int e = -2; e >= -5; --e) certified.series[0].points.push_back({0.015, std::pow(10.0, e), fig::decade_label(e)});
  const fig::LogFigure figure{"certifier versus sampling", {{sampling, certified}, {sampling, certified}}, {"a note"}};
  const auto xs = parse_xml(fig::log_figure_svg(figure));
  const auto problems = overlapping_texts(xs);
  CHECK(problems.empty());
  for (const std::string& p : problems) WARN(p);
  // Point labels clear of every marker.
  std::vector<PixelBox> marks;
  for (const Element& e : xs) {
    if (!inside_class(e, "markers")) continue;
    if (e.name == "circle") marks.push_back({attr(e, "cx") - 4.5, attr(e, "cy") - 4.5, attr(e, "cx") + 4.5, attr(e, "cy") + 4.5});
    if (e.name == "rect") marks.push_back({attr(e, "x"), attr(e, "y"), attr(e, "x") + attr(e, "width"), attr(e, "y") + attr(e, "height")});
  }
  CHECK(marks.size() == 2 * 10);
  std::size_t labels = 0;
  for (const Element& e : xs) {
    if (e.name != "text" || !inside_class(e, "point-labels")) continue;
    ++labels;
    for (const PixelBox& m : marks) CHECK_FALSE(fig::overlaps(box_of(e), m));
  }
  CHECK(labels == 2 * (10 + 4));
  // Every tick label a power of ten written the same way.
  std::size_t ticks = 0;
  for (const Element& e : xs) {
    if (e.name != "text" || !inside_class(e, "ticks")) continue;
    ++ticks;
    CHECK(e.text.rfind("10", 0) == 0);
    CHECK(e.text.find('e') == std::string::npos);
  }
  CHECK(ticks > 20);
  // The two quantities on separate axes: one y label each per row.
  std::size_t sampling_axes = 0, bracket_axes = 0;
  for (const Element& e : xs) {
    if (e.name != "text" || !inside_class(e, "axis-labels")) continue;
    sampling_axes += unescaped(e.text) == "sampling error |edge \u2212 H|";
    bracket_axes += unescaped(e.text) == "bracket width edge_upper \u2212 edge";
  }
  CHECK(sampling_axes == 2);
  CHECK(bracket_axes == 2);
  // The legend draws each series' marker: a circle, a square, a triangle.
  CHECK(count(xs, "circle", "legend") == 1);
  CHECK(count(xs, "polygon", "legend") == 1);
  CHECK(count(xs, "rect", "legend") == 2 + 1);  // two backgrounds and the square
}

#if defined(DEXCUBE_EXE) && defined(DEXCUBE_SCENARIO_DIR) && defined(DEXCUBE_TEST_OUTPUT_DIR)
namespace {

int run_dexcube(const std::string& args) {
  const std::string cmd = std::string(DEXCUBE_EXE) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("dexcube solve --svg on the Orthoglide shows the binding corner on all three sections",
          "[figures][layout][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-layout";
  fs::create_directories(dir);
  const std::string svg = (dir / "orthoglide.svg").string();
  REQUIRE(run_dexcube(std::string("solve ") + DEXCUBE_SCENARIO_DIR + "/orthoglide.toml --figure-accuracy 0.05 --svg " +
                      svg) == 0);
  const auto xs = parse_xml(read_all(svg));
  CHECK(with_class(xs, "polygon", "binding").size() == 3);
  // The Orthoglide's cube is limited at its (+, +, +) corner by psi_3 > psi_max:
  // every section is one of the cube's faces, with the corner on it.
  const auto headings = with_class(xs, "text", "panel-title");
  REQUIRE(headings.size() == 3);
  for (const Element* h : headings) CHECK(unescaped(h->text).find("face") != std::string::npos);
  bool said = false;
  for (const Element* s : with_class(xs, "text", "subtitle")) {
    const std::string t = unescaped(s->text);
    said |= t.find("limited by the binding point") != std::string::npos &&
            t.find("\u03c8max") != std::string::npos;
  }
  CHECK(said);
  const auto problems = overlapping_texts(xs);
  CHECK(problems.empty());
  for (const std::string& p : problems) WARN(p);
  // The title and the subtitle's lines (issue 23: the UraneSX's ran off it).
  const auto beyond = titles_beyond_canvas(xs);
  CHECK(beyond.empty());
  for (const std::string& t : beyond) WARN(t);
}

TEST_CASE("dexcube solve --svg on the UraneSX: the titles on the canvas, no cylinder named that the view leaves out",
          "[figures][layout][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-layout";
  fs::create_directories(dir);
  for (const char* view : {"workspace", "region"}) {
    const std::string svg = (dir / (std::string("uranesx-") + view + ".svg")).string();
    REQUIRE(run_dexcube(std::string("solve ") + DEXCUBE_SCENARIO_DIR + "/uranesx.toml --figure-accuracy 0.01 --view " +
                        view + " --svg " + svg) == 0);
    const auto xs = parse_xml(read_all(svg));
    const auto beyond = titles_beyond_canvas(xs);
    CHECK(beyond.empty());
    for (const std::string& t : beyond) WARN(t);
    CHECK(overlapping_texts(xs).empty());
    // The leg cylinders lie beyond the UraneSX's workspace: in the legend
    // only when the whole region is shown.
    bool named = false;
    for (const Element& e : xs) {
      named |= e.name == "text" && inside_class(e, "legend") && e.text.find("cylinders") != std::string::npos;
    }
    CHECK(named == (std::string(view) == "region"));
  }
}

TEST_CASE("dexcube solve --svg on the UraneSX sweep: the x axis is lambda, labels do not overlap",
          "[figures][layout][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-layout";
  fs::create_directories(dir);
  const std::string svg = (dir / "sweep.svg").string();
  REQUIRE(run_dexcube(std::string("solve ") + DEXCUBE_SCENARIO_DIR + "/uranesx-sweep.toml --set task.accuracy=0.01 --svg " +
                      svg) == 0);
  const auto xs = parse_xml(read_all(svg));
  std::vector<std::string> axis_labels;
  for (const Element& e : xs) {
    if (e.name == "text" && inside_class(e, "axis-labels") && !e.text.empty()) axis_labels.push_back(unescaped(e.text));
  }
  CHECK(std::find(axis_labels.begin(), axis_labels.end(), "\u03bb (R\u2032 = 7/13 + \u03bb)") != axis_labels.end());
  CHECK(std::find(axis_labels.begin(), axis_labels.end(), "square edge (normalized)") != axis_labels.end());
  CHECK(count(xs, "rect", "gaps") == 5);
  const auto problems = overlapping_texts(xs);
  CHECK(problems.empty());
  for (const std::string& p : problems) WARN(p);
}
#endif
