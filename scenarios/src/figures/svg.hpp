// A tiny SVG builder for the figures: elements appended as text, a frame
// mapping data coordinates to pixels, axes with ticks, and a legend. Pure:
// it builds a string, it never writes a file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dexcube::scenarios::figures {

// A number for an SVG attribute or label: fixed with `digits` decimals,
// trailing zeros removed ("0.5", "12", "-0.0178").
std::string num(double x, int digits = 2);

// Text with &, <, >, " and ' escaped for XML.
std::string xml_escape(std::string_view text);

// Ticks at 1, 2 or 5 times a power of ten, about `target` of them, inside
// [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// A plot panel: the data rectangle [xmin, xmax] x [ymin, ymax] drawn in the
// pixel rectangle whose top-left corner is (left, top), y pointing up.
struct Frame {
  double left = 0.0, top = 0.0, width = 100.0, height = 100.0;  // pixels
  double xmin = 0.0, xmax = 1.0, ymin = 0.0, ymax = 1.0;         // data

  double px(double x) const { return left + (x - xmin) / (xmax - xmin) * width; }
  double py(double y) const { return top + (ymax - y) / (ymax - ymin) * height; }
  double sx() const { return width / (xmax - xmin); }   // pixels per data unit in x
  double sy() const { return height / (ymax - ymin); }  // ... in y
};

// A frame of at most max_width x max_height pixels showing the data
// rectangle with the same scale on both axes (circles stay circles).
Frame equal_aspect_frame(double left, double top, double max_width, double max_height,
                         double xmin, double xmax, double ymin, double ymax);

struct LegendEntry {
  // Outline: a hollow square (a cube's section); Diamond: a filled diamond
  // with a black edge (a point); Cross: a plus sign (a centre).
  enum class Symbol { Fill, Line, DashedLine, Marker, Ring, Bar, Outline, Diamond, Cross };
  Symbol symbol = Symbol::Fill;
  std::string colour;
  std::string label;
  // For Line, DashedLine and Outline: the stroke-dasharray and width the
  // figure draws with, so the sample matches the drawing (empty, 0: the
  // defaults).
  std::string dash{};
  double stroke_width = 0.0;
};

// A diamond of half-diagonal r centred at (cx, cy), as a polygon's points.
std::string diamond_points(double cx, double cy, double r);

class Svg {
 public:
  Svg(double width, double height);

  double width() const { return width_; }
  double height() const { return height_; }

  // `attrs` is extra attribute text, e.g. R"(fill="red" opacity="0.5")".
  void rect(double x, double y, double w, double h, std::string_view attrs = {});
  void line(double x1, double y1, double x2, double y2, std::string_view attrs = {});
  void circle(double cx, double cy, double r, std::string_view attrs = {});
  // An ellipse turned by `degrees` (clockwise on screen) about its centre.
  void ellipse(double cx, double cy, double rx, double ry, double degrees,
               std::string_view attrs = {});
  void text(double x, double y, std::string_view content, std::string_view attrs = {});
  // `points` as diamond_points() writes them: "x,y x,y ...".
  void polygon(std::string_view points, std::string_view attrs = {});
  void polyline(std::string_view points, std::string_view attrs = {});
  void comment(std::string_view content);
  // <g attrs> ... </g>
  void open_group(std::string_view attrs);
  void close_group();
  // A clip path named `id` for the frame's pixel rectangle (inside <defs>).
  void clip_to(const Frame& frame, std::string_view id);

  // The frame's border, ticks and tick labels on the four sides, and the
  // axis names below and left of it.
  void axes(const Frame& frame, std::string_view xlabel, std::string_view ylabel);
  // Entries stacked downwards from (x, y), the top-left corner of the box.
  void legend(double x, double y, const std::vector<LegendEntry>& entries);
  // The width legend() gives that box, in pixels.
  static double legend_width(const std::vector<LegendEntry>& entries);

  // The complete document.
  std::string str() const;

 private:
  double width_, height_;
  std::string body_;
  int open_groups_ = 0;
};

}  // namespace dexcube::scenarios::figures
