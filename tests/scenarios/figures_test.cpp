// The figure writers (SVG, VTK, OBJ) and the --svg/--vtk/--obj flags.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"
#include "figures/corners.hpp"
#include "figures/figures.hpp"
#include "figures/svg.hpp"
#include "svg_reader.hpp"

namespace fig = dexcube::scenarios::figures;
using dexcube::Box;
using dexcube::Interval;
using dexcube::PaveResult;

namespace {

using namespace svg_reader;

Box box2(double x0, double x1, double y0, double y1) {
  return {Interval(x0, x1), Interval(y0, y1), Interval(0.0)};
}

Box box3(double x0, double x1, double y0, double y1, double z0, double z1) {
  return {Interval(x0, x1), Interval(y0, y1), Interval(z0, z1)};
}

PaveResult planar(std::vector<Box> inner, std::vector<Box> boundary, std::vector<Box> outer) {
  PaveResult p;
  p.dimension = 2;
  p.inner = std::move(inner);
  p.boundary = std::move(boundary);
  p.outer = std::move(outer);
  return p;
}

fig::FigureInfo uranesx_info() {
  fig::FigureInfo info;
  info.title = "uranesx & <test>";
  info.cylinders = dexcube::make_machine(dexcube::uranesx_spec("1", "7/13", "3/26")).description.cylinders;
  return info;
}

// The lines of a text file after the line starting with `keyword`, and
// that line's second field.
std::size_t header_count(const std::string& text, const std::string& keyword) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(keyword + " ", 0) == 0) return std::stoul(line.substr(keyword.size() + 1));
  }
  throw std::runtime_error("no " + keyword + " line");
}

struct ObjCounts {
  std::size_t vertices = 0, faces = 0, max_index = 0, corners = 0;
  // Edges (1-based vertex pairs) not traversed exactly once each way by
  // the faces of their object: 0 for a closed, consistently oriented mesh.
  std::size_t open_edges = 0;
  std::vector<std::string> objects;
  // Volume enclosed by each object's faces (divergence theorem): positive
  // and equal to the solid's volume only if every face points outwards and
  // the surface is closed.
  std::map<std::string, double> volume;
};

ObjCounts obj_counts(const std::string& text) {
  ObjCounts c;
  std::map<std::string, std::map<std::pair<std::size_t, std::size_t>, int>> directed;
  std::vector<std::array<double, 3>> points;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      ++c.vertices;
      std::array<double, 3> p{};
      ls >> p[0] >> p[1] >> p[2];
      points.push_back(p);
    }
    if (tag == "o") c.objects.push_back(line.substr(2));
    if (tag == "f") {
      ++c.faces;
      std::size_t idx = 0;
      std::vector<std::size_t> ids;
      while (ls >> idx) c.max_index = std::max(c.max_index, idx), ids.push_back(idx);
      if (ids.size() < 4) throw std::runtime_error("a face of fewer than 4 corners: " + line);
      if (c.max_index > points.size()) throw std::runtime_error("a face before its vertices: " + line);
      c.corners += ids.size();
      for (std::size_t k = 0; k < ids.size(); ++k) {
        ++directed[c.objects.empty() ? "" : c.objects.back()][{ids[k], ids[(k + 1) % ids.size()]}];
      }
      const auto det = [&](std::size_t a, std::size_t b, std::size_t d) {
        const auto& p = points[a - 1];
        const auto& q = points[b - 1];
        const auto& r = points[d - 1];
        return (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
                p[2] * (q[0] * r[1] - q[1] * r[0])) / 6.0;
      };
      for (std::size_t k = 1; k + 1 < ids.size(); ++k) {
        c.volume[c.objects.empty() ? "" : c.objects.back()] += det(ids[0], ids[k], ids[k + 1]);
      }
    }
  }
  for (const auto& [object, edges] : directed) {
    for (const auto& [e, n] : edges) {
      const auto back = edges.find({e.second, e.first});
      if (n != 1 || back == edges.end() || back->second != 1) ++c.open_edges;
    }
  }
  return c;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("svg helpers: numbers, escapes, ticks", "[figures]") {
  CHECK(fig::num(0.5) == "0.5");
  CHECK(fig::num(12.0) == "12");
  CHECK(fig::num(-0.0001) == "0");
  CHECK(fig::num(-0.01781, 4) == "-0.0178");
  CHECK(fig::xml_escape("a<b & \"c\"") == "a&lt;b &amp; &quot;c&quot;");
  const auto t = fig::nice_ticks(-0.58, 0.79, 6);
  REQUIRE(t.size() >= 4);
  CHECK(t.front() >= -0.58);
  CHECK(t.back() <= 0.79);
  CHECK(std::find(t.begin(), t.end(), 0.0) != t.end());
  CHECK(fig::nice_ticks(1.0, 1.0).empty());
}

TEST_CASE("the tiny XML checker rejects what is not well formed", "[figures]") {
  CHECK_NOTHROW(parse_xml("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/><!-- c --><c>t &amp; u</c></a>\n"));
  CHECK_THROWS(parse_xml("<a><b></a></b>"));
  CHECK_THROWS(parse_xml("<a x=1/>"));
  CHECK_THROWS(parse_xml("<a>1 < 2</a>"));
  CHECK_THROWS(parse_xml("<a/><b/>"));
  CHECK_THROWS(parse_xml("<a>"));
  CHECK_THROWS(parse_xml("<a x=\"1\" x=\"2\"/>"));
}

TEST_CASE("planar paving SVG: one rect per box, cylinders, legend, square", "[figures]") {
  // Non-touching boxes, so merging cannot join any.
  const PaveResult p = planar({box2(-0.2, 0.0, -0.2, 0.0), box2(0.1, 0.3, 0.1, 0.3), box2(-0.4, -0.3, 0.2, 0.3)},
                              {box2(0.4, 0.45, 0.0, 0.05), box2(0.5, 0.55, 0.0, 0.05)},
                              {box2(-0.6, -0.5, -0.6, -0.5)});
  const fig::CubeFigure square{{-0.0178, -0.0045, 0.0}, 0.2, 0.21};
  const fig::CubeFigure paper{{0.0, 0.0, 0.0}, 0.3, std::nullopt};
  for (bool merge : {false, true}) {
    const std::string svg = fig::paving_svg(p, uranesx_info(), square, paper, {.merge = merge});
    const auto xs = parse_xml(svg);
    REQUIRE(xs.front().name == "svg");
    CHECK(count(xs, "rect", "inner") == 3);
    CHECK(count(xs, "rect", "boundary") == 2);
    CHECK(count(xs, "rect", "outer") == 1);
    // The UraneSX's three cylinders are normal to the x-y plane: circles.
    CHECK(count(xs, "circle", "cylinders") == 3);
    // Inner, boundary, outer, cylinders, the square, its centre, the paper's.
    CHECK(count(xs, "text", "legend") == 7);
    REQUIRE(find_class(xs, "title") != nullptr);
    CHECK(find_class(xs, "title")->text == "uranesx &amp; &lt;test&gt;");

    // The data-to-pixel map from two inner boxes, then the square and the
    // circles where that map puts them.
    std::vector<const Element*> inner;
    for (const Element& e : xs) {
      if (e.name == "rect" && inside_class(e, "inner")) inner.push_back(&e);
    }
    REQUIRE(inner.size() == 3);
    std::sort(inner.begin(), inner.end(),
              [](const Element* l, const Element* r) { return attr(*l, "x") < attr(*r, "x"); });
    const Element* a = inner[1];
    const Element* b = inner[2];
    // a = [-0.2, 0] x [-0.2, 0], b = [0.1, 0.3] x [0.1, 0.3]
    const double sx = attr(*a, "width") / 0.2;
    const double x0 = attr(*a, "x") + 0.2 * sx;          // pixel of x = 0
    const double y0 = attr(*a, "y");                     // pixel of y = 0 (top edge of a)
    CHECK(attr(*b, "x") == Approx(x0 + 0.1 * sx).margin(0.02));
    CHECK(attr(*b, "y") == Approx(y0 - 0.3 * sx).margin(0.02));
    CHECK(attr(*a, "height") == Approx(attr(*a, "width")).margin(0.02));  // equal aspect
    const Element* cube = find_class(xs, "cube");
    REQUIRE(cube != nullptr);
    CHECK(attr(*cube, "x") == Approx(x0 + (-0.0178 - 0.1) * sx).margin(0.02));
    CHECK(attr(*cube, "y") == Approx(y0 - (-0.0045 + 0.1) * sx).margin(0.02));
    CHECK(attr(*cube, "width") == Approx(0.2 * sx).margin(0.02));
    CHECK(attr(*cube, "height") == Approx(0.2 * sx).margin(0.02));
    const Element* ref = find_class(xs, "reference");
    REQUIRE(ref != nullptr);
    CHECK(attr(*ref, "x") == Approx(x0 - 0.15 * sx).margin(0.02));
    CHECK(count(xs, "line", "cube-center") == 2);
    // Cylinder 0 is centred at (R - r, 0) = (11/26, 0), radius L = 1.
    bool found = false;
    for (const Element& e : xs) {
      if (e.name == "circle" && inside_class(e, "cylinders") &&
          std::abs(attr(e, "cx") - (x0 + 11.0 / 26 * sx)) < 0.02) {
        found = true;
        CHECK(attr(e, "cy") == Approx(y0).margin(0.02));
        CHECK(attr(e, "r") == Approx(sx).margin(0.1));  // sx itself is known to ~0.05
      }
    }
    CHECK(found);
  }
}

TEST_CASE("paving SVG: boundary boxes coloured by the criteria left undecided, a legend of those present", "[figures]") {
  // Boundary boxes told apart by their x: psi_min, psi_max, both, none.
  const PaveResult p = planar({box2(-0.2, 0.0, -0.2, 0.0)},
                              {box2(0.4, 0.45, 0.0, 0.05), box2(0.5, 0.55, 0.0, 0.05), box2(0.6, 0.65, 0.0, 0.05),
                               box2(0.7, 0.75, 0.0, 0.05), box2(0.8, 0.85, 0.0, 0.05)},
                              {box2(-0.6, -0.5, -0.6, -0.5)});
  fig::PavingSvgOptions options{.merge = false};
  options.undecided_by = [](const Box& b) -> std::vector<std::string> {
    const double x = b[0].inf();
    if (x < 0.45) return {"psi_min"};
    if (x < 0.55) return {"psi_max"};
    if (x < 0.65) return {"psi_max", "reach"};
    if (x < 0.75) return {"joint_limit"};
    return {};
  };
  fig::FigureInfo info = uranesx_info();
  info.joint_limit = "theta_limit";
  const auto xs = parse_xml(fig::paving_svg(p, info, std::nullopt, std::nullopt, options));
  CHECK(count(xs, "rect", "psi_min") == 1);
  CHECK(count(xs, "rect", "psi_max") == 1);
  CHECK(count(xs, "rect", "several") == 1);
  CHECK(count(xs, "rect", "joint_limit") == 1);
  CHECK(count(xs, "rect", "conjunction") == 1);
  CHECK(count(xs, "rect", "boundary") == 0);
  CHECK(count(xs, "rect", "reach") == 0);
  std::vector<std::string> legend;
  for (const Element& e : xs) {
    if (e.name == "text" && inside_class(e, "legend")) legend.push_back(e.text);
  }
  const auto has = [&](const std::string& word) {
    return std::any_of(legend.begin(), legend.end(), [&](const std::string& t) { return t.find(word) != std::string::npos; });
  };
  CHECK(has("psi_min"));
  CHECK(has("psi_max"));
  CHECK(has("theta_limit"));
  CHECK(has("several"));
  CHECK(has("each criterion proven alone"));
  CHECK(legend[legend.size() - 3].find("each criterion proven alone") != std::string::npos);  // then outer, cylinders
  CHECK_FALSE(has("reach"));
  CHECK_FALSE(has("kappa"));
  CHECK_FALSE(has("rho_limit"));
  // inner, outer, five boundary kinds, the cylinders
  CHECK(legend.size() == 8);
  // Without a classifier: one boundary colour, as before.
  const auto plain = parse_xml(fig::paving_svg(p, info, std::nullopt, std::nullopt, {.merge = false}));
  CHECK(count(plain, "rect", "boundary") == 5);
  CHECK(count(plain, "rect", "psi_min") == 0);
}

TEST_CASE("paving SVG merges boxes sharing a face and rasterises huge pavings", "[figures]") {
  SECTION("merge") {
    const PaveResult p = planar({box2(0, 1, 0, 1), box2(1, 2, 0, 1), box2(0, 1, 1, 2), box2(1, 2, 1, 2)}, {}, {});
    const auto merged = parse_xml(fig::paving_svg(p, uranesx_info(), std::nullopt));
    CHECK(count(merged, "rect", "inner") == 1);
    const auto plain = parse_xml(fig::paving_svg(p, uranesx_info(), std::nullopt, std::nullopt, {.merge = false}));
    CHECK(count(plain, "rect", "inner") == 4);
  }
  SECTION("raster") {
    // A 200 x 200 checkerboard: 40000 boxes no merge can join.
    std::vector<Box> inner, outer;
    for (int i = 0; i < 200; ++i) {
      for (int j = 0; j < 200; ++j) {
        ((i + j) % 2 ? inner : outer).push_back(box2(i / 200.0, (i + 1) / 200.0, j / 200.0, (j + 1) / 200.0));
      }
    }
    const std::string svg = fig::paving_svg(planar(inner, {}, outer), uranesx_info(), std::nullopt,
                                            std::nullopt, {.max_rects = 1000, .plot_size = 100});
    const auto xs = parse_xml(svg);
    CHECK(svg.find("rasterised") != std::string::npos);
    // At most one rectangle per pixel of the 100 x 100 panel.
    CHECK(count(xs, "rect", "inner") + count(xs, "rect", "outer") <= 100 * 100);
    CHECK(count(xs, "rect", "inner") > 0);
    CHECK(svg.size() < 1'000'000);
  }
}

TEST_CASE("sections SVG: three panels, half-open selection, traces", "[figures]") {
  PaveResult p;
  p.dimension = 3;
  p.inner = {box3(0, 0.5, 0, 0.5, 0, 0.5), box3(0, 0.5, 0, 0.5, 0.5, 1)};
  p.boundary = {box3(-0.5, 0, -0.5, 0, -0.5, 0)};
  fig::FigureInfo info;
  info.title = "orthoglide";
  info.cylinders = dexcube::make_machine(dexcube::orthoglide_spec("1")).description.cylinders;
  const fig::CubeFigure cube{{0.25, 0.25, 0.5}, 0.4, std::nullopt};
  const auto xs = parse_xml(fig::sections_svg(p, info, cube.center, cube));
  // The plane z = 0.5 meets both inner boxes, but only the one whose
  // [inf, sup) along z holds it is drawn: one rect in x-y; in y-z at
  // x = 0.25 and x-z at y = 0.25 both boxes, merged into one.
  CHECK(count(xs, "rect", "inner") == 3);
  CHECK(count(xs, "rect", "boundary") == 0);  // [-0.5, 0) misses every plane
  std::size_t cubes = 0;
  for (const Element& e : xs) cubes += e.attrs.count("class") && e.attrs.at("class") == "cube";
  CHECK(cubes == 3);
  // Per panel: one circle (the cylinder normal to it) and two pairs of lines.
  CHECK(count(xs, "circle", "cylinders") == 3);
  CHECK(count(xs, "line", "cylinders") == 3 * 4);
  std::size_t headings = 0;
  for (const Element& e : xs) headings += e.attrs.count("class") && e.attrs.at("class") == "panel-title";
  CHECK(headings == 3);
}

TEST_CASE("sections SVG: a plane chosen (--section) cuts there, and shows the cube only if it cuts it", "[figures]") {
  PaveResult p;
  p.dimension = 3;
  p.inner = {box3(0, 0.5, 0, 0.5, 0, 0.5), box3(0, 0.5, 0, 0.5, 0.5, 1)};
  fig::FigureInfo info;
  info.title = "orthoglide";
  const fig::CubeFigure cube{{0.25, 0.25, 0.25}, 0.4, std::nullopt};
  fig::PavingSvgOptions options;
  options.section_at[2] = 0.75;  // above the cube (z in [0.05, 0.45]), through the upper box
  const std::string svg = fig::sections_svg(p, info, cube.center, cube, std::nullopt, options);
  const auto xs = parse_xml(svg);
  CHECK(svg.find("section at z = 0.75 (chosen)") != std::string::npos);
  CHECK(svg.find("section at x = 0.25") != std::string::npos);
  std::size_t cubes = 0;
  for (const Element& e : xs) cubes += e.attrs.count("class") && e.attrs.at("class") == "cube";
  CHECK(cubes == 2);  // the y-z and x-z panels; the x-y plane misses the cube
  // x-y at z = 0.75: the upper box only; y-z and x-z: both, merged.
  CHECK(count(xs, "rect", "inner") == 3);
}

TEST_CASE("sweep SVG: a dot per point, rings for the paper, the bracket widths as bars", "[figures]") {
  const std::vector<fig::SweepPointFigure> pts{{0.0, 0.51, 0.511, 0.510}, {0.05, 0.47, 0.4712, 0.470},
                                               {0.1, 0.42, 0.421, std::nullopt}};
  const auto xs = parse_xml(fig::sweep_svg(pts, "uranesx sweep", "lambda"));
  CHECK(count(xs, "text", "bracket-labels") == 3);
  CHECK(count(xs, "circle", "edges") == 3);
  CHECK(count(xs, "circle", "paper") == 2);
  // The widths 0.001, 0.0012, 0.001 as bars from one baseline, in proportion.
  std::vector<const Element*> bars;
  for (const Element& e : xs) {
    if (e.name == "rect" && inside_class(e, "gaps")) bars.push_back(&e);
  }
  REQUIRE(bars.size() == 3);
  CHECK(attr(*bars[1], "height") / attr(*bars[0], "height") == Approx(1.2).margin(0.01));
  CHECK(attr(*bars[0], "y") + attr(*bars[0], "height") == Approx(attr(*bars[1], "y") + attr(*bars[1], "height")));
  // Two legends: the dot and the ring above, the bar below, each drawn as
  // the figure draws it (a filled dot, a ring, a filled rectangle).
  CHECK(count(xs, "text", "legend") == 3);
  CHECK(count(xs, "circle", "legend") == 2);
  CHECK(count(xs, "rect", "legend") == 2 + 1);  // two backgrounds and the bar's sample
  CHECK(count(xs, "line", "legend") == 0);      // no error-bar symbol: none is drawn
}

TEST_CASE("map SVG: a cell per design coloured by its edge, the optimum ringed, a colour bar", "[figures]") {
  fig::MapFigure m;
  m.title = "uranesx map";
  m.xlabel = "R \u2212 r";
  m.ylabel = "L";
  m.value_label = "certified edge";
  m.xs = {0.4, 0.5, 0.7};  // uneven: the last cell is wider
  m.ys = {0.9, 1.1};
  m.edge = {0.30, 0.50, 0.35, 0.60, std::nullopt, std::nullopt};  // the last column not solved
  m.edge_upper = {0.31, 0.51, 0.36, 0.61, 0.0, 0.0};
  m.converged = {true, false, true, true, true, true};
  m.best = 3;
  m.best_label = "best";
  const auto xs = parse_xml(fig::map_svg(m));
  std::vector<const Element*> cells;
  for (const Element& e : xs) {
    if (e.name == "rect" && !e.ancestors_class.empty() && e.ancestors_class.back() == "cells") cells.push_back(&e);
  }
  REQUIRE(cells.size() == 6);
  // Viridis ends: the smallest edge darkest, the largest yellow; unsolved grey.
  CHECK(cells[0]->attrs.at("fill") == "#440154");
  CHECK(cells[3]->attrs.at("fill") == "#fde725");
  CHECK(cells[4]->attrs.at("fill") == "#bdbdbd");
  CHECK(cells[5]->attrs.at("fill") == "#bdbdbd");
  // Cells end halfway between designs: the third column (0.6 to 0.8) is
  // twice as wide as the first (0.35 to 0.45).
  CHECK(std::stod(cells[4]->attrs.at("width")) == Approx(2 * std::stod(cells[0]->attrs.at("width"))).epsilon(0.01));
  CHECK(count(xs, "line", "not-converged") == 2);  // one design crossed out
  CHECK(count(xs, "circle", "optimum") == 2);      // a ring and its white halo
  CHECK(count(xs, "rect", "colour-bar") == 64 + 1);
  CHECK(count(xs, "text", "colour-bar-ticks") >= 3);
  std::size_t labels = 0;
  for (const Element& e : xs) labels += e.name == "text" && (e.text == "R \u2212 r" || e.text == "L" || e.text == "certified edge");
  CHECK(labels == 3);
}

TEST_CASE("VTK: one hexahedron per inner and boundary box plus the cube, shared corners once",
          "[figures]") {
  PaveResult p;
  p.dimension = 3;
  p.inner = {box3(0, 1, 0, 1, 0, 1), box3(1, 2, 0, 1, 0, 1)};
  p.boundary = {box3(2, 2.5, 0, 0.5, 0, 0.5)};
  const fig::CubeFigure cube{{0.5, 0.5, 0.5}, 0.5, std::nullopt};
  const std::string vtk = fig::paving_vtk(p, cube, "test");
  CHECK(vtk.rfind("# vtk DataFile Version 3.0\ntest\nASCII\nDATASET UNSTRUCTURED_GRID\n", 0) == 0);
  // The two inner boxes share four corners, the boundary box shares
  // (2, 0, 0) with the second; the cube [0.25, 0.75]^3 shares none.
  std::set<std::array<double, 3>> corners;
  for (const Box& b : {p.inner[0], p.inner[1], p.boundary[0], box3(0.25, 0.75, 0.25, 0.75, 0.25, 0.75)}) {
    for (int m = 0; m < 8; ++m) {
      corners.insert({m & 1 ? b[0].sup() : b[0].inf(), m & 2 ? b[1].sup() : b[1].inf(), m & 4 ? b[2].sup() : b[2].inf()});
    }
  }
  CHECK(header_count(vtk, "POINTS") == corners.size());
  CHECK(header_count(vtk, "CELLS") == 4);
  CHECK(header_count(vtk, "CELL_TYPES") == 4);
  CHECK(header_count(vtk, "CELL_DATA") == 4);
  CHECK(vtk.find("SCALARS kind int 1\nLOOKUP_TABLE default\n1\n1\n2\n3\n") != std::string::npos);
}

TEST_CASE("VTK and OBJ of a real planar paving are extruded and counted", "[figures]") {
  const auto mech = dexcube::make_mechanism(dexcube::uranesx_spec("1", "7/13", "3/26"));
  const dexcube::Criteria criteria{Interval(0.5), Interval(2.0)};
  dexcube::PaveOptions o;
  o.accuracy = 0.05;
  o.region = mech->workspace_bounds();
  o.threads = 1;
  const PaveResult p = dexcube::pave(*mech, criteria, o);
  REQUIRE(p.dimension == 2);
  REQUIRE(!p.inner.empty());
  const fig::CubeFigure square{{0.0, 0.0, 0.0}, 0.3, std::nullopt};
  const std::string vtk = fig::paving_vtk(p, square, "uranesx");
  std::set<std::array<double, 3>> corners;
  std::vector<Box> all = p.inner;
  all.insert(all.end(), p.boundary.begin(), p.boundary.end());
  for (Box b : all) {
    b[2] = Interval(0.0, 0.3);  // extruded to the square's edge
    for (int m = 0; m < 8; ++m) {
      corners.insert({m & 1 ? b[0].sup() : b[0].inf(), m & 2 ? b[1].sup() : b[1].inf(), m & 4 ? b[2].sup() : b[2].inf()});
    }
  }
  for (int m = 0; m < 8; ++m) corners.insert({m & 1 ? 0.15 : -0.15, m & 2 ? 0.15 : -0.15, m & 4 ? 0.3 : 0.0});
  CHECK(header_count(vtk, "POINTS") == corners.size());
  CHECK(header_count(vtk, "CELLS") == p.inner.size() + p.boundary.size() + 1);

  const ObjCounts c = obj_counts(fig::paving_obj(p, square, "uranesx"));
  CHECK(c.objects == std::vector<std::string>{"cube", "inner_union"});
  CHECK(c.max_index == c.vertices);
  CHECK(c.faces > 6);
  // Merged faces never outnumber the exposed faces of the boxes themselves.
  CHECK(c.faces <= 6 + 6 * p.inner.size());
  // Closed and outward: the enclosed volumes are the cube's and the inner
  // area times the extrusion height.
  CHECK(c.volume.at("cube") == Approx(0.3 * 0.3 * 0.3));
  CHECK(c.volume.at("inner_union") == Approx(mid(p.inner_volume) * 0.3).epsilon(1e-9));
  CHECK(c.open_edges == 0);
}

TEST_CASE("OBJ: the cube and the outer faces of the union of the inner boxes", "[figures]") {
  PaveResult p;
  p.dimension = 3;
  SECTION("one box") {
    p.inner = {box3(0, 1, 0, 1, 0, 1)};
    const ObjCounts c = obj_counts(fig::paving_obj(p, std::nullopt, "t"));
    CHECK(c.vertices == 8);
    CHECK(c.faces == 6);
    CHECK(c.objects == std::vector<std::string>{"inner_union"});
  }
  SECTION("two boxes sharing a face are one block") {
    p.inner = {box3(0, 1, 0, 1, 0, 1), box3(1, 2, 0, 1, 0, 1)};
    const ObjCounts c = obj_counts(fig::paving_obj(p, fig::CubeFigure{{0.5, 0.5, 0.5}, 0.5, std::nullopt}, "t"));
    CHECK(c.vertices == 8 + 8);
    CHECK(c.faces == 6 + 6);
    CHECK(c.max_index == 16);
  }
  SECTION("an L-shaped prism") {
    p.inner = {box3(0, 1, 0, 1, 0, 1), box3(1, 2, 0, 1, 0, 1), box3(0, 1, 1, 2, 0, 1)};
    const ObjCounts c = obj_counts(fig::paving_obj(p, std::nullopt, "t"));
    // Top and bottom: two rectangles each; six side walls, x = 0 and y = 0 whole.
    CHECK(c.faces == 10);
    // The 12 corners of the L, and (0, 1, z) where the top's rectangles meet.
    CHECK(c.vertices == 14);
    CHECK(c.volume.at("inner_union") == Approx(3.0));
  }
  SECTION("a big box against small neighbours keeps the uncovered part of its face") {
    // [0, 2]^3 and, on its face x = 2, two unit boxes at y in [0, 1] and [1, 2], z in [0, 1].
    p.inner = {box3(0, 2, 0, 2, 0, 2), box3(2, 3, 0, 1, 0, 1), box3(2, 3, 1, 2, 0, 1)};
    const ObjCounts c = obj_counts(fig::paving_obj(p, std::nullopt, "t"));
    CHECK(c.volume.at("inner_union") == Approx(8.0 + 2.0));
    // No T-junctions: on y = 0 the rectangle [0, 3] x [0, 1] (in x, z)
    // meets [0, 2] x [1, 2] along z = 1, so its edge passes through
    // (2, 0, 1); an edge not split there would be open.
    CHECK(c.open_edges == 0);
    CHECK(c.vertices == 14);
    CHECK(c.corners > 4 * c.faces);
  }
  SECTION("a face between four smaller neighbours has them all as corners") {
    // [0, 2] x [0, 2] x [0, 1] under four unit boxes: the union is the
    // cube [0, 2]^3, six rectangles over its eight corners.
    p.inner = {box3(0, 2, 0, 2, 0, 1), box3(0, 1, 0, 1, 1, 2), box3(1, 2, 0, 1, 1, 2), box3(0, 1, 1, 2, 1, 2),
               box3(1, 2, 1, 2, 1, 2)};
    const ObjCounts c = obj_counts(fig::paving_obj(p, std::nullopt, "t"));
    CHECK(c.faces == 6);
    CHECK(c.vertices == 8);
    CHECK(c.open_edges == 0);
    CHECK(c.volume.at("inner_union") == Approx(8.0));
  }
  SECTION("boxes meeting only along an edge are two sheets") {
    p.inner = {box3(0, 1, 0, 1, 0, 1), box3(1, 2, 1, 2, 0, 1)};
    const ObjCounts c = obj_counts(fig::paving_obj(p, std::nullopt, "t"));
    CHECK(c.faces == 12);
    // The shared edge's two ends are written once per box.
    CHECK(c.vertices == 16);
    CHECK(c.open_edges == 0);
    CHECK(c.volume.at("inner_union") == Approx(2.0));
    CHECK(fig::paving_obj(p, std::nullopt, "t").find("2 vertices repeated where inner boxes meet") != std::string::npos);
  }
  SECTION("boxes meeting only at a corner are two sheets") {
    p.inner = {box3(0, 1, 0, 1, 0, 1), box3(1, 2, 1, 2, 1, 2)};
    const ObjCounts c = obj_counts(fig::paving_obj(p, std::nullopt, "t"));
    CHECK(c.vertices == 16);
    CHECK(c.open_edges == 0);
  }
  SECTION("a cavity is a shell of its own, oriented inwards") {
    // A 3 x 3 x 3 block of unit boxes without its centre.
    for (int i = 0; i < 27; ++i) {
      if (i != 13) p.inner.push_back(box3(i % 3, i % 3 + 1, i / 3 % 3, i / 3 % 3 + 1, i / 9, i / 9 + 1));
    }
    const ObjCounts c = obj_counts(fig::paving_obj(p, std::nullopt, "t"));
    CHECK(c.faces == 12);
    CHECK(c.vertices == 16);
    CHECK(c.open_edges == 0);
    CHECK(c.volume.at("inner_union") == Approx(26.0));
  }
  SECTION("too fine a plane is refused") {
    p.inner = {box3(0, 1, 0, 1, 0, 1), box3(0, 1, 2, 3, 0, 1)};
    // The plane x = 0 holds y in {0, 1, 2, 3} x z in {0, 1}: 3 cells.
    CHECK_NOTHROW(fig::paving_obj(p, std::nullopt, "t", 0.0, 3));
    CHECK_THROWS_WITH(fig::paving_obj(p, std::nullopt, "t", 0.0, 2), Catch::Contains("pave more coarsely"));
  }
}

#if defined(DEXCUBE_EXE) && defined(DEXCUBE_SCENARIO_DIR) && defined(DEXCUBE_TEST_OUTPUT_DIR)
namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(DEXCUBE_EXE) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("dexcube pave --svg --vtk --obj writes all three", "[figures][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-cli";
  fs::create_directories(dir);
  const std::string svg = (dir / "u.svg").string(), vtk = (dir / "u.vtk").string(),
                    obj = (dir / "u.obj").string(), json = (dir / "u.json").string();
  for (const auto& f : {svg, vtk, obj, json}) fs::remove(f);
  REQUIRE(run(std::string("pave ") + DEXCUBE_SCENARIO_DIR + "/uranesx.toml --set task.accuracy=0.05 --svg " +
              svg + " --vtk " + vtk + " --obj " + obj + " --json " + json) == 0);
  const auto xs = parse_xml(slurp(svg));
  CHECK(count(xs, "circle", "cylinders") == 3);
  CHECK(count(xs, "rect", "inner") > 0);
  CHECK(header_count(slurp(vtk), "CELLS") > 0);
  CHECK(obj_counts(slurp(obj)).faces > 0);
  CHECK(fs::exists(json));
  // No temporary file is left beside them.
  for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("dexcube pave --svg into a missing directory fails first and writes nothing", "[figures][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-cli-err";
  fs::create_directories(dir);
  const std::string json = (dir / "e.json").string();
  fs::remove(json);
  CHECK(run(std::string("pave ") + DEXCUBE_SCENARIO_DIR + "/uranesx.toml --set task.accuracy=0.05 --json " +
            json + " --svg " + (dir / "no-such-dir" / "e.svg").string()) == 2);
  CHECK(!fs::exists(json));
  CHECK(run(std::string("pave ") + DEXCUBE_SCENARIO_DIR + "/uranesx.toml --svg -") == 2);
}

TEST_CASE("dexcube solve --svg --obj draws the certified square on a coarse paving", "[figures][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-cli";
  fs::create_directories(dir);
  const std::string svg = (dir / "s.svg").string(), obj = (dir / "s.obj").string();
  REQUIRE(run(std::string("solve ") + DEXCUBE_SCENARIO_DIR + "/uranesx.toml --set task.accuracy=0.01 " +
              "--figure-accuracy 0.05 --svg " + svg + " --obj " + obj) == 0);
  const auto xs = parse_xml(slurp(svg));
  REQUIRE(find_class(xs, "cube") != nullptr);
  CHECK(count(xs, "line", "cube-center") == 2);
  const ObjCounts c = obj_counts(slurp(obj));
  CHECK(c.objects == std::vector<std::string>{"cube", "inner_union"});
  // The square of edge e extruded to height e: a cube of volume e^3 > 0.5^3.
  CHECK(c.volume.at("cube") > 0.125);
}

TEST_CASE("dexcube solve on a design map: the heat map and the CSV hold every design", "[figures][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-cli";
  fs::create_directories(dir);
  const std::string svg = (dir / "map.svg").string(), csv = (dir / "map.csv").string();
  fs::remove(svg);
  fs::remove(csv);
  REQUIRE(run(std::string("solve ") + DEXCUBE_SCENARIO_DIR +
              "/uranesx-map.toml --set 'sweep.axes[0].offsets={from = 0, to = 0.2, steps = 3}' "
              "--set 'sweep.axes[1].values=[0.9, 1.1]' --svg " + svg + " --csv " + csv) == 0);
  const auto xs = parse_xml(slurp(svg));
  std::size_t cells = 0, labels = 0;
  for (const Element& e : xs) {
    cells += e.name == "rect" && !e.ancestors_class.empty() && e.ancestors_class.back() == "cells";
    labels += e.name == "text" && (e.text == "R \u2212 r (r = 3/26)" || e.text == "L");
  }
  CHECK(cells == 6);
  CHECK(labels == 2);
  CHECK(count(xs, "circle", "optimum") == 2);
  const std::string table = slurp(csv);
  CHECK(table.rfind("base_radius,base_radius_literal,base_radius_offset,base_radius_offset_literal,leg_length,"
                    "leg_length_literal,center_x,center_y,center_z,edge,edge_upper,paper,termination,seconds\n",
                    0) == 0);
  CHECK(std::count(table.begin(), table.end(), '\n') == 7);  // the header and one line per design
  // 7/13 + 0.1 = 83/130 exactly, as a number and as its literal, beside the offset.
  CHECK(table.find("\n0.6384615384615384,83/130,0.1,0.1,1.1,1.1,") != std::string::npos);
  std::size_t converged = 0;
  for (std::size_t at = table.find(",converged,"); at != std::string::npos; at = table.find(",converged,", at + 1)) {
    ++converged;
  }
  CHECK(converged == 6);  // every design's termination
}

TEST_CASE("dexcube solve on a sweep: --svg plots every point, --vtk is refused up front", "[figures][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-cli";
  fs::create_directories(dir);
  const std::string svg = (dir / "sweep.svg").string(), vtk = (dir / "sweep.vtk").string();
  fs::remove(vtk);
  CHECK(run(std::string("solve ") + DEXCUBE_SCENARIO_DIR + "/uranesx-sweep.toml --vtk " + vtk) == 2);
  CHECK(!fs::exists(vtk));
  REQUIRE(run(std::string("solve ") + DEXCUBE_SCENARIO_DIR + "/uranesx-sweep.toml --set task.accuracy=0.01 --svg " +
              svg) == 0);
  const auto xs = parse_xml(slurp(svg));
  CHECK(count(xs, "circle", "edges") == 5);
  CHECK(count(xs, "circle", "paper") == 5);
}

TEST_CASE("dexcube solve --method sampling refuses figures: nothing it finds is proven", "[figures][cli]") {
  namespace fs = std::filesystem;
  const fs::path svg = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "figures-cli" / "sampling.svg";
  fs::create_directories(svg.parent_path());
  fs::remove(svg);
  CHECK(run(std::string("solve ") + DEXCUBE_SCENARIO_DIR + "/uranesx.toml --method sampling --svg " +
            svg.string()) == 2);
  CHECK(!fs::exists(svg));
}
#endif

// The corner numbering the .vtu and the legacy file share (corners.cpp,
// numbered slab by slab along x) against the plainest reference: every
// corner sorted lexicographically and deduplicated, each cell's corner
// looked up, the cells ordered by (first corner, index). Random dyadic
// boxes that overlap (as the cube overlaps the paving's boxes), flat
// ones (zero width in x, y or z), repeats and -0.
TEST_CASE("number_corners equals one sort of every corner", "[figures][vtu]") {
  namespace d = dexcube::scenarios::figures::detail;
  std::uint64_t state = 0x9e3779b97f4a7c15u;
  const auto next = [&state] {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
  };
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<d::Block> cells;
    const int n = 1 + static_cast<int>(next() % 300);
    for (int i = 0; i < n; ++i) {
      d::Block b{};
      for (std::size_t k = 0; k < 3; ++k) {
        const double lo = static_cast<double>(static_cast<int>(next() % 17) - 8) / 8;
        const double w = static_cast<double>(next() % 5) / 8;  // 0: flat
        b.lo[k] = lo == 0 && next() % 2 ? -0.0 : lo;
        b.hi[k] = lo + w;
      }
      cells.push_back(b);
      if (next() % 10 == 0) cells.push_back(b);  // a repeat
    }
    const auto corner = [&](std::size_t i, std::size_t k) {
      static constexpr int kX[8]{0, 1, 1, 0, 0, 1, 1, 0}, kY[8]{0, 0, 1, 1, 0, 0, 1, 1}, kZ[8]{0, 0, 0, 0, 1, 1, 1, 1};
      const d::Block& b = cells[i];
      // -0 is 0: the numbering writes +0.
      const auto plus = [](double v) { return v == 0 ? 0.0 : v; };
      return d::Corner{plus(kX[k] ? b.hi[0] : b.lo[0]), plus(kY[k] ? b.hi[1] : b.lo[1]),
                       plus(kZ[k] ? b.hi[2] : b.lo[2])};
    };
    std::vector<d::Corner> all;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      for (std::size_t k = 0; k < 8; ++k) all.push_back(corner(i, k));
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    std::vector<std::size_t> order(cells.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return corner(a, 0) < corner(b, 0); });

    const d::NumberedCorners<std::int32_t> g = d::number_corners<std::int32_t>(cells);
    REQUIRE(g.points.size() == 3 * all.size());
    for (std::size_t p = 0; p < all.size(); ++p) {
      CHECK(d::Corner{g.points[3 * p], g.points[3 * p + 1], g.points[3 * p + 2]} == all[p]);
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      for (std::size_t k = 0; k < 8; ++k) {
        const auto want = std::lower_bound(all.begin(), all.end(), corner(i, k)) - all.begin();
        CHECK(g.by_slot[8 * i + k] == want);
      }
    }
    CHECK(g.order == order);
  }
}
