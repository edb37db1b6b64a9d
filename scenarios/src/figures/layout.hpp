// Where text lands on a figure, in pixels: the estimated extent of a label
// and a placer that keeps point labels off each other and off the markers.
// The figure writers use it to avoid overlaps and the tests use it to prove
// there are none, so both reason with the same (deliberately generous)
// metrics.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace dexcube::scenarios::figures {

// An axis-aligned pixel rectangle, y down as on screen.
struct PixelBox {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

// Whether two boxes share interior points (touching edges do not count).
bool overlaps(const PixelBox& a, const PixelBox& b);

enum class Anchor { Start, Middle, End };

// The number of characters (UTF-8 code points) in `text`.
std::size_t glyph_count(std::string_view text);

// The box a sans-serif `text` of `font_size` pixels occupies when drawn at
// baseline (x, y) with the given anchor: 0.62 em a glyph (DejaVu Sans
// digits are 0.64 em, most letters less), 0.8 em above the baseline and
// 0.25 em below it.
PixelBox text_box(double x, double y, std::string_view text, double font_size,
                  Anchor anchor = Anchor::Start);

// A label placed beside a point: its baseline start and its box.
struct PlacedLabel {
  double x = 0.0, y = 0.0;  // baseline start (text-anchor start)
  PixelBox box;
};

// Places each labels[i] beside points[i] (pixel centres), trying eight
// positions around the point in turn (right, above right, below right,
// left, ...), then the same sides up to four lines farther out, and taking
// the first whose box stays inside `bounds` and
// overlaps neither an obstacle (markers, other series) nor a label placed
// before it. When no position is free it takes the one overlapping least,
// so a crowded plot still gets every label.
std::vector<PlacedLabel> place_labels(const std::vector<std::pair<double, double>>& points,
                                      const std::vector<std::string_view>& labels, double font_size,
                                      std::vector<PixelBox> obstacles, const PixelBox& bounds,
                                      double gap = 7.0);

}  // namespace dexcube::scenarios::figures
