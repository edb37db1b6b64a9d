// A design map as SVG: a heat map of the certified edge over a grid of two
// design parameters, its colour bar, and the optimum ringed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "figures.hpp"
#include "svg.hpp"

namespace dexcube::scenarios::figures {

namespace {

// Viridis at five stops: perceptually uniform and readable in grey and by
// colour-blind readers, so equal steps of edge look like equal steps.
std::string colour_at(double t) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {{{68, 1, 84},
                                                                    {59, 82, 139},
                                                                    {33, 145, 140},
                                                                    {94, 201, 98},
                                                                    {253, 231, 37}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double u = t * 4.0;
  const std::size_t i = std::min<std::size_t>(3, static_cast<std::size_t>(u));
  const double f = u - static_cast<double>(i);
  char out[8];
  int rgb[3];
  for (int k = 0; k < 3; ++k) {
    rgb[k] = static_cast<int>(std::lround(kStops[i][static_cast<std::size_t>(k)] * (1 - f) +
                                          kStops[i + 1][static_cast<std::size_t>(k)] * f));
  }
  std::snprintf(out, sizeof out, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return out;
}

// Cell boundaries halfway between neighbouring designs (the ends mirrored),
// so uneven spacing shows as uneven cells.
std::vector<double> cell_bounds(const std::vector<double>& v) {
  std::vector<double> b(v.size() + 1);
  if (v.size() == 1) {
    const double h = v[0] != 0.0 ? 0.05 * std::fabs(v[0]) : 0.5;
    return {v[0] - h, v[0] + h};
  }
  for (std::size_t i = 1; i < v.size(); ++i) b[i] = (v[i - 1] + v[i]) / 2;
  b.front() = v.front() - (v[1] - v[0]) / 2;
  b.back() = v.back() + (v.back() - v[v.size() - 2]) / 2;
  return b;
}

}  // namespace

std::string map_svg(const MapFigure& map) {
  const std::vector<double> bx = cell_bounds(map.xs), by = cell_bounds(map.ys);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& e : map.edge) {
    if (e) lo = std::min(lo, *e), hi = std::max(hi, *e);
  }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;
  if (!(hi > lo)) lo -= 0.5e-3, hi += 0.5e-3;
  const auto level = [&](double e) { return (e - lo) / (hi - lo); };

  Frame f{100, 78, 520, 440, bx.front(), bx.back(), by.front(), by.back()};
  const double bar_left = f.left + f.width + 36, bar_width = 22;
  Svg svg(bar_left + bar_width + 130, f.top + f.height + 74);
  svg.text(20, 28, map.title, R"(class="title" font-family="sans-serif" font-size="17" font-weight="bold")");
  if (!map.best_label.empty()) {
    svg.text(20, 52, map.best_label, R"(class="optimum-label" font-family="sans-serif" font-size="13" fill="#222")");
  }

  const std::size_t ny = map.ys.size();
  svg.open_group(R"(class="cells" stroke="white" stroke-width="0.5")");
  for (std::size_t ix = 0; ix < map.xs.size(); ++ix) {
    for (std::size_t iy = 0; iy < ny; ++iy) {
      const std::size_t c = ix * ny + iy;
      const double x0 = f.px(bx[ix]), x1 = f.px(bx[ix + 1]), y0 = f.py(by[iy + 1]), y1 = f.py(by[iy]);
      const std::string fill = c < map.edge.size() && map.edge[c] ? colour_at(level(*map.edge[c])) : "#bdbdbd";
      svg.rect(x0, y0, x1 - x0, y1 - y0, "fill=\"" + fill + "\"");
    }
  }
  svg.close_group();
  // A search stopped by a limit: its edge is certified but its bracket
  // wider than asked; two diagonals say so without hiding the colour.
  svg.open_group(R"(class="not-converged" stroke="#000" stroke-width="0.8" stroke-opacity="0.6")");
  for (std::size_t c = 0; c < map.edge.size() && c < map.converged.size(); ++c) {
    if (!map.edge[c] || map.converged[c]) continue;
    const std::size_t ix = c / ny, iy = c % ny;
    const double x0 = f.px(bx[ix]), x1 = f.px(bx[ix + 1]), y0 = f.py(by[iy + 1]), y1 = f.py(by[iy]);
    svg.line(x0, y1, x1, y0);
    svg.line(x0, y0, x1, y1);
  }
  svg.close_group();
  if (map.best && *map.best < map.edge.size()) {
    const std::size_t ix = *map.best / ny, iy = *map.best % ny;
    const double cx = f.px(map.xs[ix]), cy = f.py(map.ys[iy]);
    const double r = std::clamp(0.42 * std::min(f.px(bx[ix + 1]) - f.px(bx[ix]), f.py(by[iy]) - f.py(by[iy + 1])),
                                5.0, 14.0);
    svg.open_group(R"(class="optimum" fill="none")");
    svg.circle(cx, cy, r + 1.5, R"(stroke="white" stroke-width="2")");
    svg.circle(cx, cy, r, R"(stroke="#c0392b" stroke-width="2.5")");
    svg.close_group();
  }
  svg.axes(f, map.xlabel, map.ylabel);

  // The colour bar: 64 bands (a gradient would need a renderer that
  // supports it), its ticks at round values of the edge.
  constexpr int kBands = 64;
  svg.open_group(R"(class="colour-bar")");
  for (int k = 0; k < kBands; ++k) {
    const double t = (k + 0.5) / kBands;
    const double y = f.top + f.height * (1.0 - static_cast<double>(k + 1) / kBands);
    svg.rect(bar_left, y, bar_width, f.height / kBands + 0.5, "fill=\"" + colour_at(t) + "\"");
  }
  svg.rect(bar_left, f.top, bar_width, f.height, R"(fill="none" stroke="#222" stroke-width="1")");
  svg.close_group();
  const std::vector<double> ticks = nice_ticks(lo, hi, 6);
  const int decimals =
      ticks.size() < 2 ? 3 : std::clamp(static_cast<int>(std::ceil(-std::log10(ticks[1] - ticks[0]) + 1e-9)), 0, 6);
  svg.open_group(R"(class="colour-bar-ticks" font-family="sans-serif" font-size="11" fill="#222" stroke="#222")");
  for (double t : ticks) {
    const double y = f.top + f.height * (1.0 - level(t));
    svg.line(bar_left + bar_width, y, bar_left + bar_width + 5, y);
    svg.text(bar_left + bar_width + 8, y + 4, num(t, decimals), R"(stroke="none")");
  }
  svg.close_group();
  const double lx = bar_left + bar_width + 70, ly = f.top + f.height / 2;
  svg.text(lx, ly, map.value_label,
           "font-family=\"sans-serif\" font-size=\"13\" fill=\"#222\" text-anchor=\"middle\" transform=\"rotate(-90 " +
               num(lx) + " " + num(ly) + ")\"");
  return svg.str();
}

}  // namespace dexcube::scenarios::figures
