// A sweep as SVG: at each parameter value the certified edge (a dot), the
// proven bracket [edge, edge_upper] (a bar) and the paper's value (a ring).
#include <algorithm>
#include <cmath>

#include "figures.hpp"
#include "svg.hpp"

namespace dexcube::scenarios::figures {

namespace {

const char* const kEdgeColour = "#1f4e79";
const char* const kBarColour = "#6fa8dc";
const char* const kPaperColour = "#c0392b";

}  // namespace

std::string sweep_svg(const std::vector<SweepPointFigure>& points, const std::string& title,
                      const std::string& xlabel) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  bool any_paper = false;
  for (const SweepPointFigure& p : points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.edge), y1 = std::max(y1, std::max(p.edge, p.edge_upper));
    if (p.paper) {
      any_paper = true;
      y0 = std::min(y0, *p.paper), y1 = std::max(y1, *p.paper);
    }
  }
  if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
  if (!(y1 > y0)) y0 -= 0.5, y1 += 0.5;
  const double px = 0.08 * (x1 - x0), py = 0.1 * (y1 - y0);
  using S = LegendEntry::Symbol;
  std::vector<LegendEntry> legend{{S::Marker, kEdgeColour, "edge (proven inside)"},
                                  {S::Bar, kBarColour, "bracket [edge, edge_upper] (proven)"}};
  if (any_paper) legend.push_back({S::Ring, kPaperColour, "paper (Chablat et al. 2003)"});
  Frame f{90, 70, 560, 380, x0 - px, x1 + px, y0 - py, y1 + py};
  Svg svg(f.left + f.width + 50 + Svg::legend_width(legend), f.top + f.height + 70);
  svg.text(20, 28, title, R"(class="title" font-family="sans-serif" font-size="17" font-weight="bold")");

  svg.open_group(R"(class="grid" stroke="#e5e5e5" stroke-width="1")");
  for (double y : nice_ticks(f.ymin, f.ymax, static_cast<int>(f.height / 50))) {
    svg.line(f.left, f.py(y), f.left + f.width, f.py(y));
  }
  svg.close_group();

  // An error bar with caps 16 pixels wide, which show even where the
  // bracket is thinner than the dot.
  svg.open_group("class=\"brackets\" stroke=\"" + std::string(kBarColour) + "\" stroke-width=\"2\"");
  for (const SweepPointFigure& p : points) {
    const double top = f.py(std::max(p.edge, p.edge_upper)), bottom = f.py(p.edge), x = f.px(p.x);
    svg.line(x, bottom, x, top);
    svg.line(x - 8, top, x + 8, top);
    svg.line(x - 8, bottom, x + 8, bottom);
  }
  svg.close_group();
  svg.open_group("class=\"edges\" fill=\"" + std::string(kEdgeColour) + "\"");
  for (const SweepPointFigure& p : points) svg.circle(f.px(p.x), f.py(p.edge), 3);
  svg.close_group();
  // The bracket is often thinner than the dot, so its ends are written
  // out too: the edge rounded down, the upper bound rounded up.
  svg.open_group(R"(class="bracket-labels" font-family="sans-serif" font-size="10" fill="#1f4e79")");
  for (const SweepPointFigure& p : points) {
    std::string label = "[";
    label.append(num(std::floor(p.edge * 1e4) / 1e4, 4)).append(", ");
    label.append(num(std::ceil(p.edge_upper * 1e4) / 1e4, 4)).append("]");
    svg.text(f.px(p.x) + 10, f.py(p.edge) - 8, label);
  }
  svg.close_group();
  svg.open_group("class=\"paper\" fill=\"none\" stroke=\"" + std::string(kPaperColour) +
                 "\" stroke-width=\"1.8\"");
  for (const SweepPointFigure& p : points) {
    if (p.paper) svg.circle(f.px(p.x), f.py(*p.paper), 7);
  }
  svg.close_group();

  svg.axes(f, xlabel, "edge");
  svg.legend(f.left + f.width + 30, f.top, legend);
  return svg.str();
}

}  // namespace dexcube::scenarios::figures
