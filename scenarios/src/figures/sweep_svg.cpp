// A sweep as SVG, in two panels over the same x axis: above, the certified
// edge (a dot) against the paper's value (a ring), each dot labelled with
// its proven bracket [edge, edge_upper]; below, the bracket's width
// edge_upper - edge as bars. The bracket (about the accuracy, 1e-3) is
// thinner than a dot on the edge's scale, so it gets a panel and an axis of
// its own instead of a bar that would be drawn as a blot.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figures.hpp"
#include "layout.hpp"
#include "svg.hpp"

namespace dexcube::scenarios::figures {

namespace {

// Okabe and Ito's palette: blue dots, vermillion rings, sky-blue bars.
const char* const kEdgeColour = "#0072b2";
const char* const kBarColour = "#56b4e9";
const char* const kPaperColour = "#d55e00";
const double kDot = 3.5, kRing = 7.0, kBarWidth = 14.0, kLabelSize = 10.0;

void grid_lines(Svg& svg, const Frame& f) {
  svg.open_group(R"(class="grid" stroke="#e5e5e5" stroke-width="1")");
  for (double y : nice_ticks(f.ymin, f.ymax, std::max(2, static_cast<int>(f.height / 50)))) {
    svg.line(f.left, f.py(y), f.left + f.width, f.py(y));
  }
  svg.close_group();
}

}  // namespace

std::string sweep_svg(const std::vector<SweepPointFigure>& points, const std::string& title,
                      const std::string& xlabel, const std::string& ylabel) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, gap = 0.0;
  bool any_paper = false;
  for (const SweepPointFigure& p : points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.edge), y1 = std::max(y1, p.edge);
    // A bound not proven yet (infinite) is drawn as a full bar, not scaled.
    if (std::isfinite(p.edge_upper)) gap = std::max(gap, p.edge_upper - p.edge);
    if (p.paper) {
      any_paper = true;
      y0 = std::min(y0, *p.paper), y1 = std::max(y1, *p.paper);
    }
  }
  if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
  if (!(y1 > y0)) y0 -= 0.5, y1 += 0.5;
  if (!(gap > 0)) gap = 1.0;
  const double px = 0.08 * (x1 - x0), py = 0.12 * (y1 - y0);
  using S = LegendEntry::Symbol;
  std::vector<LegendEntry> legend{{S::Marker, kEdgeColour, "certified edge (proven inside W)"}};
  if (any_paper) legend.push_back({S::Ring, kPaperColour, "paper (Chablat et al. 2003)"});
  const std::vector<LegendEntry> gap_legend{{S::Fill, kBarColour, "edge_upper \u2212 edge (proven)"}};
  const double legend_w = std::max(Svg::legend_width(legend), Svg::legend_width(gap_legend));
  const Frame f{90, 60, 560, 300, x0 - px, x1 + px, y0 - py, y1 + py};
  const Frame g{90, f.top + f.height + 40, 560, 120, f.xmin, f.xmax, 0.0, 1.15 * gap};
  Svg svg(f.left + f.width + 50 + legend_w, g.top + g.height + 60);
  svg.text(20, 28, title, R"(class="title" font-family="sans-serif" font-size="17" font-weight="bold")");

  // Above: the edges and the paper's values.
  grid_lines(svg, f);
  svg.open_group("class=\"edges\" fill=\"" + std::string(kEdgeColour) + "\"");
  for (const SweepPointFigure& p : points) svg.circle(f.px(p.x), f.py(p.edge), kDot);
  svg.close_group();
  svg.open_group("class=\"paper\" fill=\"none\" stroke=\"" + std::string(kPaperColour) +
                 "\" stroke-width=\"1.8\"");
  for (const SweepPointFigure& p : points) {
    if (p.paper) svg.circle(f.px(p.x), f.py(*p.paper), kRing);
  }
  svg.close_group();
  // Each dot's bracket written out, the edge rounded down and the upper
  // bound up, placed clear of every dot, ring and other label.
  std::vector<PixelBox> marks;
  std::vector<std::pair<double, double>> at;
  std::vector<std::string> labels;
  for (const SweepPointFigure& p : points) {
    marks.push_back({f.px(p.x) - kDot, f.py(p.edge) - kDot, f.px(p.x) + kDot, f.py(p.edge) + kDot});
    if (p.paper) marks.push_back({f.px(p.x) - kRing - 1, f.py(*p.paper) - kRing - 1, f.px(p.x) + kRing + 1,
                                  f.py(*p.paper) + kRing + 1});
    at.push_back({f.px(p.x), f.py(p.edge)});
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%.4f", std::floor(p.edge * 1e4) / 1e4);
    std::snprintf(hi, sizeof hi, "%.4f", std::ceil(p.edge_upper * 1e4) / 1e4);
    std::string label = "[";
    label.append(lo).append(", ").append(std::isfinite(p.edge_upper) ? hi : "\u221e").append("]");
    labels.push_back(std::move(label));
  }
  const std::vector<std::string_view> views(labels.begin(), labels.end());
  const auto placed = place_labels(at, views, kLabelSize, marks,
                                   {f.left + 2, f.top + 2, f.left + f.width - 2, f.top + f.height - 2});
  svg.open_group("class=\"bracket-labels\" font-family=\"sans-serif\" font-size=\"" + num(kLabelSize) +
                 "\" fill=\"" + kEdgeColour + "\"");
  for (std::size_t i = 0; i < placed.size(); ++i) svg.text(placed[i].x, placed[i].y, labels[i]);
  svg.close_group();
  svg.axes(f, "", ylabel);
  svg.legend(f.left + f.width + 30, f.top, legend);

  // Below: the proven bracket's width on its own axis.
  grid_lines(svg, g);
  svg.open_group("class=\"gaps\" fill=\"" + std::string(kBarColour) + "\" stroke=\"#1f4e79\" stroke-width=\"0.8\"");
  for (const SweepPointFigure& p : points) {
    const double top = g.py(std::min(p.edge_upper - p.edge, g.ymax));
    svg.rect(g.px(p.x) - kBarWidth / 2, top, kBarWidth, g.py(0.0) - top);
  }
  svg.close_group();
  svg.axes(g, xlabel, "bracket width");
  svg.legend(g.left + g.width + 30, g.top, gap_legend);
  return svg.str();
}

}  // namespace dexcube::scenarios::figures
