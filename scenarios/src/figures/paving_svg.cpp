// The paving as SVG: x-y for a planar machine, three sections through the
// cube centre for a spatial one.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "figures.hpp"
#include "layout.hpp"
#include "svg.hpp"

namespace dexcube::scenarios::figures {

FigureInfo figure_info(const Scenario& s) {
  FigureInfo info;
  const std::string unit = length_unit(s);
  // psi is a ratio of two lengths for linear actuators, a length per radian
  // for revolute ones (docs/method.md §1): said where it has a unit.
  const std::string psi_unit =
      s.machine.actuation == Actuation::Revolute ? " " + (unit.empty() ? std::string("lengths") : unit.substr(1)) + "/rad"
      : unit.empty()                             ? std::string()
                                                 : std::string(" (dimensionless)");
  info.title = s.model->name() + ": dextrous workspace, \u03c8 \u2208 [" + s.criteria.psi_min.literal +
               ", " + s.criteria.psi_max.literal + "]" + psi_unit;
  if (s.criteria.kappa) info.title += ", \u03ba \u2264 " + s.criteria.kappa->literal;
  // The machine's scalars from the table of machine keys (parameters.hpp),
  // as the preset gives them: "L = 1", "R = 7/13, r = 3/26", "R = ..., a = ...".
  for (const MachineKey& k : machine_keys()) {
    const std::optional<Real>& x = s.mechanism.*k.slot;
    if (x) info.title += std::string(", ") + k.symbol + " = " + x->literal + unit;
  }
  info.cylinders = s.machine.cylinders;  // none for the Delta
  info.joint_limit = s.machine.actuation == Actuation::Revolute ? "theta_limit" : "rho_limit";
  return info;
}

namespace {

// Okabe and Ito's colour-blind-safe palette: light tints of sky blue and
// orange for the areas, black for the certified cube, vermillion for the
// paper's, reddish purple for the binding point. Lines differ in style as
// well as colour (solid cube, dashed reference, dotted cylinders), so the
// figure reads in grey too.
const char* const kOuterColour = "#e4e4e4";
const char* const kInnerColour = "#8dcbef";
const char* const kBoundaryColour = "#e69f00";
const char* const kCylinderColour = "#555555";
const char* const kCubeColour = "#000000";
const char* const kReferenceColour = "#d55e00";
const char* const kBindingColour = "#cc79a7";
const char* const kCylinderDash = "2 3";
const char* const kReferenceDash = "7 4";

// Boundary boxes by the criterion whose own verdict is not Inside
// (PavingSvgOptions::undecided_by): orange and bluish green for the psi
// bounds, the rest of the palette for the others, and two colours apart
// for a box that several criteria leave undecided and for one that each
// criterion proves alone (so it lies in W, which the paver's test, with
// gradients inherited from the box's parents, did not prove). A pixel of
// several kinds shows the last one (rasterise).
enum Kind {
  Outer = 0,
  Inner,
  Boundary,     // not classified
  Conjunction,  // every criterion Inside alone
  PsiMin,
  PsiMax,
  Reach,
  JointLimit,
  PassiveLimit,
  Kappa,
  Several,
  kKinds
};

struct KindStyle {
  const char* colour;
  const char* name;   // the SVG class, and the criterion's name as the solver reports it
  const char* label;  // in the legend
};

const KindStyle kKindStyles[kKinds] = {
    {kOuterColour, "outer", "outer: proven not dextrous"},
    {kInnerColour, "inner", "inner: proven dextrous"},
    {kBoundaryColour, "boundary", "boundary: undecided, \u2264 \u03b5"},
    {"#f7c6d9", "conjunction", "boundary: each criterion proven alone"},
    {kBoundaryColour, "psi_min", "boundary: psi_min undecided"},
    {"#009e73", "psi_max", "boundary: psi_max undecided"},
    {"#0072b2", "reach", "boundary: reach undecided"},
    {"#f0e442", "joint_limit", "boundary: joint limit undecided"},
    {"#a0522d", "passive_limit", "boundary: passive_limit undecided"},
    {"#882255", "kappa", "boundary: kappa undecided"},
    {"#6b6b6b", "several", "boundary: several criteria undecided"},
};

// The kind of a boundary box from the names of the criteria it leaves
// undecided.
Kind boundary_kind(const std::vector<std::string>& names) {
  if (names.empty()) return Conjunction;
  if (names.size() > 1) return Several;
  const std::string& n = names.front();
  if (n == "psi_min") return PsiMin;
  if (n == "psi_max") return PsiMax;
  if (n == "reach") return Reach;
  if (n == "joint_limit") return JointLimit;
  if (n == "passive_limit") return PassiveLimit;
  if (n == "kappa") return Kappa;
  return Several;  // a criterion this figure has no colour for
}

// An axis-aligned rectangle in data coordinates.
struct Rect {
  double x0, x1, y0, y1;
};

using Layers = std::array<std::vector<Rect>, kKinds>;  // by Kind

// Joins rectangles that share a whole edge: first along x within rows of
// equal y-range, then along y within columns of equal x-range. Box
// endpoints come from bisection, so shared faces are equal doubles.
std::vector<Rect> merge(std::vector<Rect> rs) {
  const auto pass = [](std::vector<Rect>& v, bool along_x) {
    const auto key = [along_x](const Rect& r) {
      return along_x ? std::tie(r.y0, r.y1, r.x0) : std::tie(r.x0, r.x1, r.y0);
    };
    std::sort(v.begin(), v.end(), [&](const Rect& a, const Rect& b) { return key(a) < key(b); });
    std::vector<Rect> out;
    for (const Rect& r : v) {
      if (!out.empty()) {
        Rect& last = out.back();
        if (along_x && last.y0 == r.y0 && last.y1 == r.y1 && last.x1 == r.x0) {
          last.x1 = r.x1;
          continue;
        }
        if (!along_x && last.x0 == r.x0 && last.x1 == r.x1 && last.y1 == r.y0) {
          last.y1 = r.y1;
          continue;
        }
      }
      out.push_back(r);
    }
    v = std::move(out);
  };
  pass(rs, true);
  pass(rs, false);
  return rs;
}

// Rectangles in pixels, one per run of equal pixels, for pavings too fine
// to draw box by box. A pixel takes the kind of the boxes covering its
// centre, boundary over inner over outer; a box narrower than a pixel
// still marks the pixel holding its centre, so thin boundary bands show.
Layers rasterise(const Layers& layers, const Frame& f) {
  const int w = std::max(1, static_cast<int>(std::ceil(f.width)));
  const int h = std::max(1, static_cast<int>(std::ceil(f.height)));
  std::vector<signed char> grid(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1);
  const auto span = [](double a, double b, int n) {
    int i0 = static_cast<int>(std::ceil(a - 0.5)), i1 = static_cast<int>(std::ceil(b - 0.5));
    if (i1 <= i0) {
      i0 = static_cast<int>(std::floor((a + b) / 2));
      i1 = i0 + 1;
    }
    return std::pair{std::clamp(i0, 0, n), std::clamp(i1, 0, n)};
  };
  for (int kind = Outer; kind < kKinds; ++kind) {
    for (const Rect& r : layers[static_cast<std::size_t>(kind)]) {
      const auto [i0, i1] = span(f.px(r.x0) - f.left, f.px(r.x1) - f.left, w);
      const auto [j0, j1] = span(f.py(r.y1) - f.top, f.py(r.y0) - f.top, h);
      for (int j = j0; j < j1; ++j) {
        for (int i = i0; i < i1; ++i) {
          signed char& g = grid[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                                static_cast<std::size_t>(i)];
          g = std::max(g, static_cast<signed char>(kind));
        }
      }
    }
  }
  // Runs per row, extended downwards while the row below has the same run.
  Layers out;
  std::map<std::tuple<int, int, int>, std::pair<std::size_t, int>> open;  // run -> (rect, last row)
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w;) {
      const signed char k = grid[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                                 static_cast<std::size_t>(i)];
      int e = i + 1;
      while (e < w && grid[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                           static_cast<std::size_t>(e)] == k) {
        ++e;
      }
      if (k >= 0) {
        auto& layer = out[static_cast<std::size_t>(k)];
        const auto key = std::tuple{i, e, static_cast<int>(k)};
        const auto it = open.find(key);
        if (it != open.end() && it->second.second == j - 1) {
          layer[it->second.first].y1 = j + 1;
          it->second.second = j;
        } else {
          // Pixel rectangles, stored as x0, x1, y0 (top), y1 (bottom).
          layer.push_back(Rect{static_cast<double>(i), static_cast<double>(e),
                               static_cast<double>(j), static_cast<double>(j + 1)});
          open[key] = {layer.size() - 1, j};
        }
      }
      i = e;
    }
  }
  return out;
}

double round2(double x) { return std::round(x * 100.0) / 100.0; }

const char* kind_colour(int kind) { return kKindStyles[kind].colour; }

const char* kind_name(int kind) { return kKindStyles[kind].name; }

// The boxes, as rectangles in frame f, clipped to it.
void draw_boxes(Svg& svg, const Frame& f, Layers layers, const PavingSvgOptions& options) {
  std::size_t total = 0;
  for (auto& layer : layers) {
    if (options.merge) layer = merge(std::move(layer));
    total += layer.size();
  }
  const bool raster = total > options.max_rects;
  if (raster) {
    svg.comment("rasterised: " + std::to_string(total) + " rectangles after merging exceed " +
                std::to_string(options.max_rects) + "; one rectangle per run of pixels");
    layers = rasterise(layers, f);
  }
  for (int kind = Outer; kind < kKinds; ++kind) {
    if (layers[static_cast<std::size_t>(kind)].empty() && kind > Boundary) continue;
    svg.open_group(std::string("class=\"") + kind_name(kind) + "\" fill=\"" + kind_colour(kind) +
                   "\" shape-rendering=\"crispEdges\"");
    for (const Rect& r : layers[static_cast<std::size_t>(kind)]) {
      if (raster) {
        svg.rect(f.left + r.x0, f.top + r.y0, r.x1 - r.x0, r.y1 - r.y0);
      } else {
        // Both edges rounded as written, so that neighbours meet without a seam.
        const double x0 = round2(f.px(r.x0)), x1 = round2(f.px(r.x1));
        const double y0 = round2(f.py(r.y1)), y1 = round2(f.py(r.y0));
        svg.rect(x0, y0, x1 - x0, y1 - y0);
      }
    }
    svg.close_group();
  }
}

// The trace of a cylinder in the plane {p : p_n = t}, drawn in coordinates
// (p_a, p_b): an ellipse when the axis crosses the plane (a circle when it is
// normal to it), two lines when the axis is parallel to the plane and
// closer than the radius, nothing when it is farther.
void draw_cylinder(Svg& svg, const Frame& f, const Cylinder& c, int a, int b, int n, double t) {
  const auto A = static_cast<std::size_t>(a), B = static_cast<std::size_t>(b),
             N = static_cast<std::size_t>(n);
  const double en = c.direction[N];
  const double ea = c.direction[A], eb = c.direction[B];
  const std::string style = std::string("fill=\"none\" stroke=\"") + kCylinderColour +
                            "\" stroke-width=\"1.2\" stroke-dasharray=\"" + kCylinderDash + "\"";
  if (std::abs(en) > 1e-12) {
    const double s = (t - c.axis_point[N]) / en;
    const double ca = c.axis_point[A] + s * ea, cb = c.axis_point[B] + s * eb;
    // |d perp e|^2 = |d|^2 - (d.e)^2 on the plane: eigenvalue e_n^2 along
    // (e_a, e_b), 1 across it.
    const double along = c.radius / std::abs(en);
    const double degrees = std::hypot(ea, eb) > 1e-12 ? std::atan2(eb, ea) * 180.0 / std::numbers::pi : 0.0;
    if (std::abs(std::abs(en) - 1.0) < 1e-12) {
      svg.circle(f.px(ca), f.py(cb), c.radius * f.sx(), style);
      return;
    }
    // y points down on screen, so a counter-clockwise data angle is negated.
    svg.ellipse(f.px(ca), f.py(cb), along * f.sx(), c.radius * f.sy(), -degrees, style);
    return;
  }
  const double dist = std::abs(c.axis_point[N] - t);
  if (dist >= c.radius) return;
  const double half = std::sqrt(c.radius * c.radius - dist * dist);
  const double norm = std::hypot(ea, eb);
  const double ua = ea / norm, ub = eb / norm;  // along the axis, in the plane
  const double big = 4.0 * std::max(f.xmax - f.xmin, f.ymax - f.ymin) +
                     std::abs(c.axis_point[A]) + std::abs(c.axis_point[B]);
  for (double side : {-1.0, 1.0}) {
    const double pa = c.axis_point[A] - side * half * ub, pb = c.axis_point[B] + side * half * ua;
    svg.line(f.px(pa - big * ua), f.py(pb - big * ub), f.px(pa + big * ua), f.py(pb + big * ub), style);
  }
}

// Whether draw_cylinder() draws anything inside frame f: the trace sampled
// (an ellipse) or its lines tested against the frame's corners, so that
// the legend names no cylinder the view (--view workspace) leaves out.
bool cylinder_visible(const Frame& f, const Cylinder& c, int a, int b, int n, double t) {
  const auto A = static_cast<std::size_t>(a), B = static_cast<std::size_t>(b),
             N = static_cast<std::size_t>(n);
  const double en = c.direction[N], ea = c.direction[A], eb = c.direction[B];
  const double norm = std::hypot(ea, eb);
  const double ua = norm > 1e-12 ? ea / norm : 1.0, ub = norm > 1e-12 ? eb / norm : 0.0;
  const auto inside = [&f](double x, double y) { return f.xmin <= x && x <= f.xmax && f.ymin <= y && y <= f.ymax; };
  if (std::abs(en) > 1e-12) {
    const double s = (t - c.axis_point[N]) / en;
    const double ca = c.axis_point[A] + s * ea, cb = c.axis_point[B] + s * eb;
    const double along = c.radius / std::abs(en);
    for (int i = 0; i < 720; ++i) {
      const double u = std::cos(i * std::numbers::pi / 360), v = std::sin(i * std::numbers::pi / 360);
      if (inside(ca + along * u * ua - c.radius * v * ub, cb + along * u * ub + c.radius * v * ua)) return true;
    }
    return false;
  }
  const double dist = std::abs(c.axis_point[N] - t);
  if (dist >= c.radius) return false;
  const double half = std::sqrt(c.radius * c.radius - dist * dist);
  for (double side : {-1.0, 1.0}) {
    const double pa = c.axis_point[A] - side * half * ub, pb = c.axis_point[B] + side * half * ua;
    // The line crosses the frame when its corners are not all on one side.
    double lo = INFINITY, hi = -INFINITY;
    for (double x : {f.xmin, f.xmax}) {
      for (double y : {f.ymin, f.ymax}) {
        const double d = -(x - pa) * ub + (y - pb) * ua;
        lo = std::min(lo, d), hi = std::max(hi, d);
      }
    }
    if (lo <= 0 && 0 <= hi) return true;
  }
  return false;
}

void draw_square(Svg& svg, const Frame& f, const CubeFigure& c, int a, int b, bool reference) {
  const double h = c.edge / 2;
  const double ca = c.center[static_cast<std::size_t>(a)], cb = c.center[static_cast<std::size_t>(b)];
  if (reference) {
    // Drawn over the cube: where the two coincide its dashes alternate with
    // the cube's black line instead of hiding it.
    svg.rect(f.px(ca - h), f.py(cb + h), c.edge * f.sx(), c.edge * f.sy(),
             std::string("class=\"reference\" fill=\"none\" stroke=\"") + kReferenceColour +
                 "\" stroke-width=\"1.5\" stroke-dasharray=\"" + kReferenceDash + "\"");
    return;
  }
  // No fill: a tint over the inner boxes would make a third colour.
  svg.rect(f.px(ca - h), f.py(cb + h), c.edge * f.sx(), c.edge * f.sy(),
           std::string("class=\"cube\" fill=\"none\" stroke=\"") + kCubeColour + "\" stroke-width=\"3\"");
  const double x = f.px(ca), y = f.py(cb);
  svg.open_group(std::string("class=\"cube-center\" stroke=\"") + kCubeColour + "\" stroke-width=\"2\"");
  svg.line(x - 6, y, x + 6, y);
  svg.line(x, y - 6, x, y + 6);
  svg.close_group();
}

// The binding point (a witness proven outside W) at (a, b): a diamond
// drawn last, so it stays visible on the cube's corner or edge.
void draw_binding(Svg& svg, const Frame& f, const Point& w, int a, int b) {
  svg.polygon(diamond_points(f.px(w[static_cast<std::size_t>(a)]), f.py(w[static_cast<std::size_t>(b)]), 6.5),
              std::string("class=\"binding\" fill=\"") + kBindingColour + "\" stroke=\"#000\" stroke-width=\"1\"");
}

// Which kinds the panels draw: the legend lists only those (inner and
// outer always, and the unclassified boundary kind when nothing is).
std::array<bool, kKinds> kinds_present(const std::vector<const Layers*>& panels) {
  std::array<bool, kKinds> present{};
  present[Inner] = present[Outer] = true;
  bool classified = false;
  for (const Layers* l : panels) {
    for (int k = Boundary; k < kKinds; ++k) {
      if (!(*l)[static_cast<std::size_t>(k)].empty()) {
        present[static_cast<std::size_t>(k)] = true;
        classified = classified || k > Boundary;
      }
    }
  }
  if (!classified) present[Boundary] = true;
  return present;
}

std::vector<LegendEntry> legend_entries(const FigureInfo& info, const std::optional<CubeFigure>& cube,
                                        bool has_reference, bool spatial, const std::array<bool, kKinds>& present,
                                        bool cylinders_shown) {
  using S = LegendEntry::Symbol;
  std::vector<LegendEntry> out{
      {S::Fill, kInnerColour, kKindStyles[Inner].label},
  };
  // The criteria first, the box every criterion proves alone last.
  for (int k : {Boundary, PsiMin, PsiMax, Reach, JointLimit, PassiveLimit, Kappa, Several, Conjunction}) {
    if (!present[static_cast<std::size_t>(k)]) continue;
    std::string label = kKindStyles[k].label;
    if (k == JointLimit) label = "boundary: " + info.joint_limit + " undecided";
    out.push_back({S::Fill, kKindStyles[k].colour, label});
  }
  out.push_back({S::Fill, kOuterColour, kKindStyles[Outer].label});
  // The Delta has none to draw, and a view zoomed to the workspace may
  // leave every trace out.
  if (cylinders_shown) {
    out.push_back({S::DashedLine, kCylinderColour, "leg cylinders |q\u1d62\u22a5| = L", kCylinderDash, 1.2});
  }
  if (cube) {
    out.push_back({S::Outline, kCubeColour, spatial ? "certified cube" : "certified square", "", 3});
    out.push_back({S::Cross, kCubeColour, "its centre"});
    // The constraint it violates is in the subtitle, too long for here.
    if (cube->binding) out.push_back({S::Diamond, kBindingColour, "binding point (proven outside W)"});
  }
  if (has_reference) {
    out.push_back({S::Outline, kReferenceColour, spatial ? "paper's cube" : "paper's square", kReferenceDash, 1.5});
  }
  return out;
}

// "x [mm]", or "x (normalized)" for lengths in units of the leg.
std::string axis_label(const char* name, const std::string& unit) {
  return std::string(name) + (unit.empty() ? " (normalized)" : " [" + unit + "]");
}

// The data rectangle a panel shows: the hull of the boxes (View::Region)
// or of the inner and boundary ones (View::Workspace; all of them when the
// section holds none), and of the squares, padded by 3%.
std::array<double, 4> extent(const Layers& layers, const std::vector<const CubeFigure*>& squares,
                             int a, int b, View view) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  const bool workspace = view == View::Workspace &&
                         std::any_of(layers.begin() + Inner, layers.end(), [](const auto& l) { return !l.empty(); });
  for (std::size_t k = workspace ? Inner : Outer; k < layers.size(); ++k) {
    for (const Rect& r : layers[k]) {
      x0 = std::min(x0, r.x0), x1 = std::max(x1, r.x1);
      y0 = std::min(y0, r.y0), y1 = std::max(y1, r.y1);
    }
  }
  for (const CubeFigure* c : squares) {
    const double h = c->edge / 2;
    x0 = std::min(x0, c->center[static_cast<std::size_t>(a)] - h);
    x1 = std::max(x1, c->center[static_cast<std::size_t>(a)] + h);
    y0 = std::min(y0, c->center[static_cast<std::size_t>(b)] - h);
    y1 = std::max(y1, c->center[static_cast<std::size_t>(b)] + h);
  }
  if (!(x1 > x0) || !(y1 > y0)) return {-1.0, 1.0, -1.0, 1.0};
  const double pad = 0.03 * std::max(x1 - x0, y1 - y0);
  return {x0 - pad, x1 + pad, y0 - pad, y1 + pad};
}

// Only the boxes drawn are classified, so the cost is that of the
// figure, not of the paving.
Layers project(const PaveResult& p, int a, int b, int n, double t, double top, const PavingSvgOptions& options) {
  Layers out;
  const auto add = [&](const std::vector<Box>& boxes, Kind kind) {
    for (const Box& x : boxes) {
      if (n >= 0) {
        const Interval& z = x[static_cast<std::size_t>(n)];
        if (!(z.inf() <= t && (t < z.sup() || z.sup() == top))) continue;
      }
      const Interval& u = x[static_cast<std::size_t>(a)];
      const Interval& v = x[static_cast<std::size_t>(b)];
      const Kind k = kind == Boundary && options.undecided_by ? boundary_kind(options.undecided_by(x)) : kind;
      out[k].push_back(Rect{u.inf(), u.sup(), v.inf(), v.sup()});
    }
  };
  add(p.outer, Outer);
  add(p.inner, Inner);
  add(p.boundary, Boundary);
  return out;
}

double top_along(const PaveResult& p, int n) {
  double top = -INFINITY;
  for (const auto* boxes : {&p.inner, &p.boundary, &p.outer}) {
    for (const Box& x : *boxes) top = std::max(top, x[static_cast<std::size_t>(n)].sup());
  }
  return top;
}

const char* axis_name(int k) { return k == 0 ? "x" : k == 1 ? "y" : "z"; }

// The subtitle's lines (split at '\n') under the title; returns the
// baseline of the last line.
double draw_titles(Svg& svg, const FigureInfo& info, double x) {
  svg.text(x, 26, info.title, R"(class="title" font-family="sans-serif" font-size="17" font-weight="bold")");
  double y = 26;
  std::size_t start = 0;
  while (start < info.subtitle.size()) {
    std::size_t end = info.subtitle.find('\n', start);
    if (end == std::string::npos) end = info.subtitle.size();
    y += 19;
    svg.text(x, y, info.subtitle.substr(start, end - start),
             R"(class="subtitle" font-family="sans-serif" font-size="13" fill="#333")");
    start = end + 1;
  }
  return y;
}

// Lines of the subtitle: each adds one row above the panels.
double subtitle_rows(const FigureInfo& info) {
  if (info.subtitle.empty()) return 0;
  return 1.0 + static_cast<double>(std::count(info.subtitle.begin(), info.subtitle.end(), '\n'));
}

// Where the title and the subtitle's longest line end, drawn from x (so
// that the canvas is made wide enough for them); bold text taken 10% wider.
double titles_right(const FigureInfo& info, double x) {
  double right = x + 1.1 * (text_box(x, 26, info.title, 17).x1 - x);
  std::size_t start = 0;
  while (start < info.subtitle.size()) {
    std::size_t end = info.subtitle.find('\n', start);
    if (end == std::string::npos) end = info.subtitle.size();
    right = std::max(right, text_box(x, 0, info.subtitle.substr(start, end - start), 13).x1);
    start = end + 1;
  }
  return right;
}

struct Panel {
  int a, b, n;   // drawn axes and the section's normal (-1: none)
  double t;      // the section's coordinate along n
  std::string heading;
  bool chosen = false;  // t chosen by the user (--section)
};

void draw_panel(Svg& svg, const Frame& f, const Layers& layers,
                const FigureInfo& info, const Panel& p, const std::optional<CubeFigure>& cube,
                const std::optional<CubeFigure>& reference, const PavingSvgOptions& options,
                const std::string& id) {
  svg.clip_to(f, id);
  svg.open_group("clip-path=\"url(#" + id + ")\"");
  draw_boxes(svg, f, layers, options);
  svg.open_group(R"(class="cylinders")");
  for (const Cylinder& c : info.cylinders) draw_cylinder(svg, f, c, p.a, p.b, p.n < 0 ? 2 : p.n, p.t);
  svg.close_group();
  // A plane chosen with --section may pass beside the certified cube: that
  // section then shows neither the cube nor its binding point (the planes
  // chosen by section_planes() always cut it). The paper's cube stays, as
  // the outline it always is.
  const bool misses = p.chosen && cube && std::abs(p.t - cube->center[static_cast<std::size_t>(p.n)]) > cube->edge / 2;
  if (cube && !misses) draw_square(svg, f, *cube, p.a, p.b, false);
  if (reference) draw_square(svg, f, *reference, p.a, p.b, true);
  if (cube && cube->binding && !misses) draw_binding(svg, f, *cube->binding, p.a, p.b);
  svg.close_group();
  svg.axes(f, axis_label(axis_name(p.a), info.unit), axis_label(axis_name(p.b), info.unit));
  if (!p.heading.empty()) {
    svg.text(f.left + f.width / 2, f.top - 8, p.heading,
             R"(class="panel-title" font-family="sans-serif" font-size="13" text-anchor="middle")");
  }
}

}  // namespace

std::string paving_svg(const PaveResult& paving, const FigureInfo& info,
                       const std::optional<CubeFigure>& cube,
                       const std::optional<CubeFigure>& reference, const PavingSvgOptions& options) {
  const Layers layers = project(paving, 0, 1, -1, 0.0, 0.0, options);
  std::vector<const CubeFigure*> squares;
  if (cube) squares.push_back(&*cube);
  const auto [x0, x1, y0, y1] = extent(layers, squares, 0, 1, options.view);
  const double left = 80, top = 51 + 19 * subtitle_rows(info);
  const Frame f = equal_aspect_frame(left, top, options.plot_size, options.plot_size, x0, x1, y0, y1);
  const double legend_x = f.left + f.width + 30;
  const bool cylinders_shown = std::any_of(info.cylinders.begin(), info.cylinders.end(),
                                           [&f](const Cylinder& c) { return cylinder_visible(f, c, 0, 1, 2, 0.0); });
  const auto entries =
      legend_entries(info, cube, reference.has_value(), false, kinds_present({&layers}), cylinders_shown);
  Svg svg(std::max({legend_x + Svg::legend_width(entries) + 20, 760.0, titles_right(info, left - 60) + 20}),
          f.top + f.height + 60);
  draw_titles(svg, info, left - 60);
  draw_panel(svg, f, layers, info, Panel{0, 1, -1, 0.0, ""}, cube, reference, options, "plot");
  svg.legend(legend_x, f.top, entries);
  return svg.str();
}

Point section_planes(const Point& center, const std::optional<CubeFigure>& cube) {
  if (!cube || !cube->binding) return center;
  Point t{};
  const double h = cube->edge / 2;
  for (std::size_t k = 0; k < 3; ++k) {
    t[k] = std::clamp((*cube->binding)[k], cube->center[k] - h, cube->center[k] + h);
  }
  return t;
}

std::string sections_svg(const PaveResult& paving, const FigureInfo& info, const Point& center,
                         const std::optional<CubeFigure>& cube,
                         const std::optional<CubeFigure>& reference, const PavingSvgOptions& options) {
  // (a, b, normal): x-y at z, y-z at x, x-z at y.
  const std::array<std::array<int, 3>, 3> planes{{{0, 1, 2}, {1, 2, 0}, {0, 2, 1}}};
  const double size = options.plot_size * 0.6;
  const double gap = 85, left = 80, top = 71 + 19 * subtitle_rows(info);
  Point planes_at = section_planes(center, cube);
  for (std::size_t k = 0; k < 3; ++k) {
    if (options.section_at[k]) planes_at[k] = *options.section_at[k];
  }
  std::vector<const CubeFigure*> squares;
  if (cube) squares.push_back(&*cube);
  std::array<Layers, 3> layers;
  std::array<Frame, 3> frames;
  double x = left, height = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto [a, b, n] = planes[i];
    const double t = planes_at[static_cast<std::size_t>(n)];
    layers[i] = project(paving, a, b, n, t, top_along(paving, n), options);
    const auto [x0, x1, y0, y1] = extent(layers[i], squares, a, b, options.view);
    frames[i] = equal_aspect_frame(x, top, size, size, x0, x1, y0, y1);
    x = frames[i].left + frames[i].width + gap;
    height = std::max(height, frames[i].height);
  }
  const double legend_x = x - gap + 30;
  bool cylinders_shown = false;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto [a, b, n] = planes[i];
    for (const Cylinder& c : info.cylinders) {
      cylinders_shown = cylinders_shown || cylinder_visible(frames[i], c, a, b, n, planes_at[static_cast<std::size_t>(n)]);
    }
  }
  const auto entries = legend_entries(info, cube, reference.has_value(), true,
                                      kinds_present({&layers[0], &layers[1], &layers[2]}), cylinders_shown);
  Svg svg(std::max(legend_x + Svg::legend_width(entries) + 20, titles_right(info, left - 60) + 20), top + height + 60);
  draw_titles(svg, info, left - 60);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto [a, b, n] = planes[i];
    const std::size_t N = static_cast<std::size_t>(n);
    const double t = planes_at[N];
    // Which face of the cube the plane is, when the binding point lies beyond it.
    static const char* const kFaces[3][2] = {{"\u2212x", "+x"}, {"\u2212y", "+y"}, {"bottom", "top"}};
    std::string where = cube ? " (the centre)" : "";
    if (options.section_at[N]) {
      where = " (chosen)";
    } else if (cube && cube->binding) {
      where = (*cube->binding)[N] == t ? " (through the binding point)"
                                       : std::string(", the cube's ") + kFaces[N][t > cube->center[N]] + " face";
    }
    const std::string heading = std::string(axis_name(a)) + "\u2013" + axis_name(b) + " section at " +
                                axis_name(n) + " = " + num(t, 4) + where;
    draw_panel(svg, frames[i], layers[i], info, Panel{a, b, n, t, heading, options.section_at[N].has_value()}, cube, reference,
               options, std::string("section-") + axis_name(a) + axis_name(b));
  }
  svg.legend(legend_x, top, entries);
  return svg.str();
}

}  // namespace dexcube::scenarios::figures
