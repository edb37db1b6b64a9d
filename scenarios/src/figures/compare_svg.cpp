// The machines of a comparison side by side: each one's x-y section of
// its paving (a planar machine's whole paving) with its certified cube's
// square, every panel at the same scale.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "figures.hpp"
#include "svg.hpp"

namespace dexcube::scenarios::figures {

namespace {

const char* const kInnerColour = "#8dcbef";
const char* const kBoundaryColour = "#e69f00";
const char* const kCylinderColour = "#555555";
const char* const kCubeColour = "#000000";

struct Rect {
  double x0, x1, y0, y1;
};

// The boxes whose z range [inf, sup) holds the plane (all of a planar
// paving's), as x-y rectangles; runs along x that share their y range are
// joined, so that a section of a fine paving stays a small file.
std::vector<Rect> section(const std::vector<Box>& boxes, int dim, double z) {
  std::vector<Rect> out;
  for (const Box& b : boxes) {
    if (dim == 3 && !(b[2].inf() <= z && z < b[2].sup())) continue;
    out.push_back({b[0].inf(), b[0].sup(), b[1].inf(), b[1].sup()});
  }
  std::sort(out.begin(), out.end(),
            [](const Rect& a, const Rect& b) { return std::tie(a.y0, a.y1, a.x0) < std::tie(b.y0, b.y1, b.x0); });
  std::vector<Rect> merged;
  for (const Rect& r : out) {
    if (!merged.empty() && merged.back().y0 == r.y0 && merged.back().y1 == r.y1 && merged.back().x1 == r.x0) {
      merged.back().x1 = r.x1;
    } else {
      merged.push_back(r);
    }
  }
  return merged;
}

double plane_of(const ComparePanel& p) { return p.dimension == 3 && p.cube ? p.cube->center[2] : 0.0; }

}  // namespace

std::string compare_svg(const std::vector<ComparePanel>& panels, const std::string& title) {
  constexpr double kPanel = 380.0, kMargin = 60.0, kTop = 84.0, kGap = 70.0, kLegend = 100.0;
  // One data window for every panel: the hull of the sections drawn.
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  std::vector<std::array<std::vector<Rect>, 2>> layers;
  for (const ComparePanel& p : panels) {
    const double z = plane_of(p);
    layers.push_back({section(p.paving->inner, p.dimension, z), section(p.paving->boundary, p.dimension, z)});
    for (const auto& layer : layers.back()) {
      for (const Rect& r : layer) {
        xmin = std::min(xmin, r.x0), xmax = std::max(xmax, r.x1);
        ymin = std::min(ymin, r.y0), ymax = std::max(ymax, r.y1);
      }
    }
    if (p.cube) {
      const double h = p.cube->edge / 2;
      xmin = std::min(xmin, p.cube->center[0] - h), xmax = std::max(xmax, p.cube->center[0] + h);
      ymin = std::min(ymin, p.cube->center[1] - h), ymax = std::max(ymax, p.cube->center[1] + h);
    }
  }
  if (!(xmin < xmax) || !(ymin < ymax)) xmin = ymin = -1.0, xmax = ymax = 1.0;
  const double pad = 0.05 * std::max(xmax - xmin, ymax - ymin);
  xmin -= pad, xmax += pad, ymin -= pad, ymax += pad;

  const double n = static_cast<double>(panels.size());
  Svg svg(kMargin + n * kPanel + (n - 1) * kGap + kMargin / 2, kTop + kPanel + kMargin + kLegend);
  svg.text(kMargin, 28, title, R"(font-family="sans-serif" font-size="16" font-weight="bold")");
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const ComparePanel& p = panels[i];
    const Frame f = equal_aspect_frame(kMargin + static_cast<double>(i) * (kPanel + kGap), kTop, kPanel, kPanel, xmin,
                                       xmax, ymin, ymax);
    const std::string clip = "panel" + std::to_string(i);
    svg.clip_to(f, clip);
    svg.text(f.left, kTop - 26, p.title + (p.dimension == 3 ? ", section z = " + num(plane_of(p), 4) : ""),
             R"(font-family="sans-serif" font-size="13")");
    if (p.cube) {
      svg.text(f.left, kTop - 10,
               (p.dimension == 2 ? "certified square (extruded to the cube), edge " : "certified cube, edge ") +
                   num(p.cube->edge, 4),
               R"(font-family="sans-serif" font-size="12")");
    }
    svg.open_group("clip-path=\"url(#" + clip + ")\"");
    for (int kind = 0; kind < 2; ++kind) {
      // Crisp edges: antialiased, neighbouring rectangles leave pale seams.
      svg.open_group(std::string(kind == 0 ? "class=\"inner\"" : "class=\"boundary\"") + " fill=\"" +
                     (kind == 0 ? kInnerColour : kBoundaryColour) +
                     "\" shape-rendering=\"crispEdges\"");
      for (const Rect& r : layers[i][static_cast<std::size_t>(kind)]) {
        svg.rect(f.px(r.x0), f.py(r.y1), (r.x1 - r.x0) * f.sx(), (r.y1 - r.y0) * f.sy());
      }
      svg.close_group();
    }
    // The cylinders along z are circles in this plane; the others cut it
    // in lines or ellipses, which the section's boxes already show.
    for (const Cylinder& c : p.cylinders) {
      if (std::fabs(std::fabs(c.direction[2]) - 1.0) > 1e-12) continue;
      svg.circle(f.px(c.axis_point[0]), f.py(c.axis_point[1]), c.radius * f.sx(),
                 std::string("fill=\"none\" stroke=\"") + kCylinderColour + "\" stroke-dasharray=\"2 3\"");
    }
    if (p.cube) {
      const double h = p.cube->edge / 2;
      svg.rect(f.px(p.cube->center[0] - h), f.py(p.cube->center[1] + h), p.cube->edge * f.sx(), p.cube->edge * f.sy(),
               std::string("fill=\"none\" stroke=\"") + kCubeColour + "\" stroke-width=\"2\"");
    }
    svg.close_group();
    const std::string unit = p.unit.empty() ? " (normalized)" : " [" + p.unit + "]";
    svg.axes(f, "x" + unit, "y" + unit);
  }
  std::vector<LegendEntry> legend{{LegendEntry::Symbol::Fill, kInnerColour, "proven dextrous"},
                                  {LegendEntry::Symbol::Fill, kBoundaryColour, "boundary (undecided)"},
                                  {LegendEntry::Symbol::Outline, kCubeColour, "certified cube (square)", "", 2.0}};
  const bool along_z = std::any_of(panels.begin(), panels.end(), [](const ComparePanel& p) {
    return std::any_of(p.cylinders.begin(), p.cylinders.end(),
                       [](const Cylinder& c) { return std::fabs(std::fabs(c.direction[2]) - 1.0) <= 1e-12; });
  });
  if (along_z) legend.push_back({LegendEntry::Symbol::DashedLine, kCylinderColour, "leg cylinders along z", "2 3", 1.0});
  svg.legend(kMargin, kTop + kPanel + kMargin + 4, legend);
  return svg.str();
}

std::string compare_sweep_svg(const std::vector<double>& xs, const std::vector<CompareSweepSeries>& series,
                              const std::string& title, const std::string& xlabel, const std::string& ylabel) {
  // Okabe and Ito's palette, one colour a machine.
  static const char* const kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                         "#e69f00", "#56b4e9", "#f0e442", "#000000"};
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (double x : xs) x0 = std::min(x0, x), x1 = std::max(x1, x);
  for (const CompareSweepSeries& m : series) {
    for (const auto& b : m.brackets) {
      if (!b) continue;
      y0 = std::min(y0, (*b)[0]);
      if (std::isfinite((*b)[1])) y1 = std::max(y1, (*b)[1]);
      y1 = std::max(y1, (*b)[0]);
    }
  }
  if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
  if (!(y1 > y0)) y0 -= 0.5, y1 += 0.5;
  const double px = 0.08 * (x1 - x0), py = 0.12 * (y1 - y0);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < series.size(); ++i) {
    legend.push_back({LegendEntry::Symbol::Marker, kColours[i % 8], series[i].name + ": certified [lower, upper]"});
  }
  const Frame f{90, 60, 560, 340, x0 - px, x1 + px, y0 - py, y1 + py};
  Svg svg(f.left + f.width + 50 + Svg::legend_width(legend), f.top + f.height + 70);
  svg.text(f.left, 28, title, R"(font-family="sans-serif" font-size="14" font-weight="bold")");
  // Each machine's points a little apart in x, so that brackets at one
  // value do not hide each other; the bar is the certified bracket, the dot
  // its lower end (the edge proven inside W).
  const double spread = 6.0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string colour = kColours[i % 8];
    const double shift = (static_cast<double>(i) - 0.5 * static_cast<double>(series.size() - 1)) * spread;
    std::string path;
    for (std::size_t n = 0; n < xs.size() && n < series[i].brackets.size(); ++n) {
      const auto& b = series[i].brackets[n];
      if (!b) continue;
      const double x = f.px(xs[n]) + shift;
      const double top = std::isfinite((*b)[1]) ? (*b)[1] : f.ymax;
      svg.line(x, f.py((*b)[0]), x, f.py(top), "stroke=\"" + colour + "\" stroke-width=\"3\"");
      svg.line(x - 4, f.py(top), x + 4, f.py(top), "stroke=\"" + colour + "\" stroke-width=\"1.5\"");
      svg.circle(x, f.py((*b)[0]), 3.5, "fill=\"" + colour + "\"");
      path += num(x, 2) + "," + num(f.py((*b)[0]), 2) + " ";
    }
    if (!path.empty()) svg.polyline(path, "fill=\"none\" stroke=\"" + colour + "\" stroke-opacity=\"0.5\"");
  }
  svg.axes(f, xlabel, ylabel);
  svg.legend(f.left + f.width + 20, f.top, legend);
  return svg.str();
}

}  // namespace dexcube::scenarios::figures
