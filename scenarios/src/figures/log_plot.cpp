#include "log_plot.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>

#include "layout.hpp"
#include "svg.hpp"

namespace dexcube::scenarios::figures {

std::string decade_label(int exponent) {
  static const char* const kDigits[10] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                          "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  std::string out = "10";
  if (exponent < 0) out += "\u207b";
  const std::string digits = std::to_string(std::abs(exponent));
  for (char d : digits) out += kDigits[d - '0'];
  return out;
}

namespace {

const double kPanelWidth = 360, kPanelHeight = 260, kColumnGap = 110, kRowGap = 95;
const double kLeft = 85, kTop = 70, kLabelSize = 10, kMarker = 4.5;

struct Decades {
  int lo = 0, hi = 1;
};

// The decades holding [lo, hi], a twentieth of a decade clear of each end
// so that no marker sits on the frame.
Decades decades(double lo, double hi) {
  Decades d{static_cast<int>(std::floor(std::log10(lo) - 0.05)), static_cast<int>(std::ceil(std::log10(hi) + 0.05))};
  if (d.hi <= d.lo) d.hi = d.lo + 1;
  return d;
}

// Pixel map of a panel: log10 of the data onto the frame.
struct LogFrame {
  double left, top, width, height;
  Decades x, y;
  double px(double v) const { return left + width * (std::log10(v) - x.lo) / (x.hi - x.lo); }
  double py(double v) const { return top + height - height * (std::log10(v) - y.lo) / (y.hi - y.lo); }
};

void marker(Svg& svg, LogSeries::Marker m, double x, double y, const std::string& colour) {
  const std::string fill = "fill=\"" + xml_escape(colour) + "\"";
  switch (m) {
    case LogSeries::Marker::Circle: svg.circle(x, y, kMarker, fill); break;
    case LogSeries::Marker::Square: svg.rect(x - kMarker, y - kMarker, 2 * kMarker, 2 * kMarker, fill); break;
    case LogSeries::Marker::Triangle:
      svg.polygon(num(x) + "," + num(y - kMarker - 1) + " " + num(x - kMarker - 0.5) + "," + num(y + kMarker) + " " +
                      num(x + kMarker + 0.5) + "," + num(y + kMarker),
                  fill);
      break;
  }
}

void axes(Svg& svg, const LogFrame& f, const LogPanel& p) {
  svg.open_group(R"(class="grid" stroke="#e3e3e3" stroke-width="1")");
  for (int e = f.x.lo; e <= f.x.hi; ++e) svg.line(f.px(std::pow(10.0, e)), f.top, f.px(std::pow(10.0, e)), f.top + f.height);
  for (int e = f.y.lo; e <= f.y.hi; ++e) svg.line(f.left, f.py(std::pow(10.0, e)), f.left + f.width, f.py(std::pow(10.0, e)));
  svg.close_group();
  svg.open_group(R"(class="axes" stroke="#222" stroke-width="1" fill="none")");
  svg.rect(f.left, f.top, f.width, f.height);
  for (int e = f.x.lo; e <= f.x.hi; ++e) {
    const double x = f.px(std::pow(10.0, e));
    svg.line(x, f.top + f.height, x, f.top + f.height + 5);
  }
  for (int e = f.y.lo; e <= f.y.hi; ++e) {
    const double y = f.py(std::pow(10.0, e));
    svg.line(f.left - 5, y, f.left, y);
  }
  svg.close_group();
  svg.open_group(R"(class="ticks" font-family="sans-serif" font-size="11" fill="#222")");
  for (int e = f.x.lo; e <= f.x.hi; ++e) {
    svg.text(f.px(std::pow(10.0, e)), f.top + f.height + 19, decade_label(e), R"(text-anchor="middle")");
  }
  double widest = 0;
  for (int e = f.y.lo; e <= f.y.hi; ++e) {
    const std::string t = decade_label(e);
    const PixelBox b = text_box(f.left - 8, f.py(std::pow(10.0, e)) + 4, t, 11, Anchor::End);
    widest = std::max(widest, b.x1 - b.x0);
    svg.text(f.left - 8, f.py(std::pow(10.0, e)) + 4, t, R"(text-anchor="end")");
  }
  svg.close_group();
  svg.open_group(R"(class="axis-labels" font-family="sans-serif" font-size="12" fill="#222")");
  svg.text(f.left + f.width / 2, f.top + f.height + 40, p.xlabel, R"(text-anchor="middle")");
  const double lx = f.left - 8 - widest - 8 - 0.25 * 12, ly = f.top + f.height / 2;
  svg.text(lx, ly, p.ylabel, "text-anchor=\"middle\" transform=\"rotate(-90 " + num(lx) + " " + num(ly) + ")\"");
  svg.close_group();
  svg.text(f.left + f.width / 2, f.top - 10, p.title,
           R"(class="panel-title" font-family="sans-serif" font-size="13" font-weight="bold" text-anchor="middle")");
}

void series(Svg& svg, const LogFrame& f, const LogPanel& p) {
  std::vector<PixelBox> marks;
  for (const LogSeries& s : p.series) {
    for (const LogPoint& q : s.points) {
      marks.push_back({f.px(q.x) - kMarker - 1, f.py(q.y) - kMarker - 1, f.px(q.x) + kMarker + 1, f.py(q.y) + kMarker + 1});
    }
  }
  // The connecting lines too, as small boxes every few pixels along them.
  for (const LogSeries& s : p.series) {
    for (std::size_t i = 1; i < s.points.size(); ++i) {
      const double x0 = f.px(s.points[i - 1].x), y0 = f.py(s.points[i - 1].y);
      const double x1 = f.px(s.points[i].x), y1 = f.py(s.points[i].y);
      const int steps = std::max(1, static_cast<int>(std::hypot(x1 - x0, y1 - y0) / 3));
      for (int k = 0; k <= steps; ++k) {
        const double x = x0 + (x1 - x0) * k / steps, y = y0 + (y1 - y0) * k / steps;
        marks.push_back({x - 1, y - 1, x + 1, y + 1});
      }
    }
  }
  std::vector<std::pair<double, double>> at;
  std::vector<std::string_view> labels;
  std::vector<const std::string*> colours;
  for (const LogSeries& s : p.series) {
    std::string points;
    for (const LogPoint& q : s.points) points += num(f.px(q.x)) + "," + num(f.py(q.y)) + " ";
    svg.polyline(points, "class=\"series\" fill=\"none\" stroke=\"" + xml_escape(s.colour) +
                                  "\" stroke-width=\"1.5\"" +
                                  (s.dash.empty() ? std::string() : " stroke-dasharray=\"" + xml_escape(s.dash) + "\""));
    svg.open_group("class=\"markers\"");
    for (const LogPoint& q : s.points) marker(svg, s.marker, f.px(q.x), f.py(q.y), s.colour);
    svg.close_group();
    for (const LogPoint& q : s.points) {
      if (q.label.empty()) continue;
      at.push_back({f.px(q.x), f.py(q.y)});
      labels.push_back(q.label);
      colours.push_back(&s.colour);
    }
  }
  const auto placed = place_labels(at, labels, kLabelSize, marks, {f.left + 2, f.top + 2, f.left + f.width - 2, f.top + f.height - 2});
  svg.open_group("class=\"point-labels\" font-family=\"sans-serif\" font-size=\"" + num(kLabelSize) + "\"");
  for (std::size_t i = 0; i < placed.size(); ++i) {
    svg.text(placed[i].x, placed[i].y, labels[i], "fill=\"" + xml_escape(*colours[i]) + "\"");
  }
  svg.close_group();
}

// Each series as drawn: its line (with its dashes) through its marker.
void legend(Svg& svg, double x, double y, const std::vector<LogSeries>& series) {
  double longest = 0;
  for (const LogSeries& s : series) longest = std::max(longest, text_box(0, 0, s.name, 12).x1);
  svg.open_group(R"(class="legend" font-family="sans-serif" font-size="12" fill="#222")");
  svg.rect(x, y, longest + 56, 20.0 * static_cast<double>(series.size()) + 10, R"(fill="white" stroke="#888")");
  for (std::size_t i = 0; i < series.size(); ++i) {
    const LogSeries& s = series[i];
    const double cy = y + 15 + 20.0 * static_cast<double>(i);
    svg.line(x + 8, cy, x + 36, cy, "stroke=\"" + xml_escape(s.colour) + "\" stroke-width=\"1.5\"" +
                                          (s.dash.empty() ? std::string() : " stroke-dasharray=\"" + xml_escape(s.dash) + "\""));
    marker(svg, s.marker, x + 22, cy, s.colour);
    svg.text(x + 44, cy + 4, s.name);
  }
  svg.close_group();
}

}  // namespace

std::string log_figure_svg(const LogFigure& fig) {
  const std::size_t columns = fig.rows.empty() ? 0 : fig.rows.front().size();
  const double rows = static_cast<double>(fig.rows.size());
  // One legend per column: as many rows as its series.
  std::size_t legend_rows = 0;
  if (!fig.rows.empty()) {
    for (const LogPanel& p : fig.rows.back()) legend_rows = std::max(legend_rows, p.series.size());
  }
  const double legend_top = kTop + rows * kPanelHeight + (rows - 1) * kRowGap + 58;
  const double notes_top = legend_top + 20.0 * static_cast<double>(legend_rows) + 10 + 20;
  const double width = kLeft + static_cast<double>(columns) * (kPanelWidth + kColumnGap) - kColumnGap + 40;
  Svg svg(width, notes_top + 16.0 * static_cast<double>(fig.notes.size()) + 10);
  svg.text(20, 28, fig.title, R"(class="title" font-family="sans-serif" font-size="17" font-weight="bold")");
  for (std::size_t r = 0; r < fig.rows.size(); ++r) {
    const auto& row = fig.rows[r];
    double xlo = INFINITY, xhi = -INFINITY;
    for (const LogPanel& p : row) {
      for (const LogSeries& s : p.series) {
        for (const LogPoint& q : s.points) xlo = std::min(xlo, q.x), xhi = std::max(xhi, q.x);
      }
    }
    if (!(xhi >= xlo)) xlo = 0.1, xhi = 1;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const LogPanel& p = row[c];
      double ylo = INFINITY, yhi = -INFINITY;
      for (const LogSeries& s : p.series) {
        for (const LogPoint& q : s.points) ylo = std::min(ylo, q.y), yhi = std::max(yhi, q.y);
      }
      if (!(yhi >= ylo)) ylo = 0.1, yhi = 1;
      const LogFrame f{kLeft + static_cast<double>(c) * (kPanelWidth + kColumnGap),
                       kTop + static_cast<double>(r) * (kPanelHeight + kRowGap), kPanelWidth, kPanelHeight,
                       decades(xlo, xhi), decades(ylo, yhi)};
      svg.open_group("class=\"panel\"");
      axes(svg, f, p);
      series(svg, f, p);
      svg.close_group();
    }
  }
  if (!fig.rows.empty()) {
    for (std::size_t c = 0; c < fig.rows.back().size(); ++c) {
      legend(svg, kLeft + static_cast<double>(c) * (kPanelWidth + kColumnGap), legend_top, fig.rows.back()[c].series);
    }
  }
  svg.open_group(R"(class="notes" font-family="sans-serif" font-size="11" fill="#444")");
  for (std::size_t i = 0; i < fig.notes.size(); ++i) svg.text(20, notes_top + 16.0 * static_cast<double>(i), fig.notes[i]);
  svg.close_group();
  return svg.str();
}

}  // namespace dexcube::scenarios::figures
