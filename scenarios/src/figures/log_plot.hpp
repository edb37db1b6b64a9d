// Log-log panels in a grid, for benchmark figures: each panel with its own
// y axis and series, the panels of a row sharing their x decades (so times
// compare across a row), ticks at powers of ten all written 10ⁿ, point
// labels placed clear of each other and of every marker (layout.hpp), one
// legend per column under the last row. Pure: returns the SVG text.
#pragma once

#include <string>
#include <vector>

namespace dexcube::scenarios::figures {

struct LogPoint {
  double x = 1.0, y = 1.0;  // both > 0
  std::string label;        // written beside the point; may be empty
};

struct LogSeries {
  enum class Marker { Circle, Square, Triangle };
  std::string name;
  std::string colour;
  Marker marker = Marker::Circle;
  std::string dash;  // the connecting line's stroke-dasharray; empty: solid
  std::vector<LogPoint> points;
};

struct LogPanel {
  std::string title, xlabel, ylabel;
  std::vector<LogSeries> series;
};

struct LogFigure {
  std::string title;
  std::vector<std::vector<LogPanel>> rows;  // every row with the same number of panels
  std::vector<std::string> notes;           // lines of small text at the bottom
};

// "10⁻³", "10⁰", "10¹": every decade in one format.
std::string decade_label(int exponent);

std::string log_figure_svg(const LogFigure& figure);

}  // namespace dexcube::scenarios::figures
