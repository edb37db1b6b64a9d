#include "layout.hpp"

#include <algorithm>
#include <limits>

namespace dexcube::scenarios::figures {

bool overlaps(const PixelBox& a, const PixelBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

std::size_t glyph_count(std::string_view text) {
  // Continuation bytes 10xxxxxx do not start a character.
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

PixelBox text_box(double x, double y, std::string_view text, double font_size, Anchor anchor) {
  const double w = 0.62 * font_size * static_cast<double>(glyph_count(text));
  const double x0 = anchor == Anchor::Start ? x : anchor == Anchor::Middle ? x - w / 2 : x - w;
  return {x0, y - 0.8 * font_size, x0 + w, y + 0.25 * font_size};
}

namespace {

double overlap_area(const PixelBox& a, const PixelBox& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0.0;
}

}  // namespace

std::vector<PlacedLabel> place_labels(const std::vector<std::pair<double, double>>& points,
                                      const std::vector<std::string_view>& labels, double font_size,
                                      std::vector<PixelBox> obstacles, const PixelBox& bounds,
                                      double gap) {
  std::vector<PlacedLabel> out;
  const double up = 0.8 * font_size, down = 0.25 * font_size;
  for (std::size_t i = 0; i < labels.size() && i < points.size(); ++i) {
    const auto [px, py] = points[i];
    const double w = 0.62 * font_size * static_cast<double>(glyph_count(labels[i]));
    // Baseline starts: right (centred vertically), above right, below right,
    // left, above left, below left, above, below.
    const double mid_y = py + (up - down) / 2;
    std::vector<std::pair<double, double>> tries{{px + gap, mid_y},
                                                 {px + gap / 2, py - gap},
                                                 {px + gap / 2, py + gap + up},
                                                 {px - gap - w, mid_y},
                                                 {px - gap / 2 - w, py - gap},
                                                 {px - gap / 2 - w, py + gap + up},
                                                 {px - w / 2, py - gap - 2},
                                                 {px - w / 2, py + gap + up + 2}};
    // Then the same sides a line or more farther out, for crowded points.
    const double line = up + down + 2;
    for (int k = 1; k <= 4; ++k) {
      for (double sign : {-1.0, 1.0}) {
        tries.push_back({px + gap, mid_y + sign * k * line});
        tries.push_back({px - gap - w, mid_y + sign * k * line});
        tries.push_back({px - w / 2, (sign < 0 ? py - gap - 2 : py + gap + up + 2) + sign * k * line});
      }
    }
    double best_cost = std::numeric_limits<double>::infinity();
    PlacedLabel best;
    for (const auto& [x, y] : tries) {
      const PixelBox b{x, y - up, x + w, y + down};
      double cost = 0.0;
      // Leaving the frame costs as much as covering a whole other label.
      if (b.x0 < bounds.x0 || b.x1 > bounds.x1 || b.y0 < bounds.y0 || b.y1 > bounds.y1) {
        cost += (b.x1 - b.x0) * (b.y1 - b.y0);
      }
      for (const PixelBox& o : obstacles) cost += overlap_area(b, o);
      if (cost < best_cost) {
        best_cost = cost;
        best = {x, y, b};
      }
      if (cost == 0.0) break;
    }
    out.push_back(best);
    obstacles.push_back(best.box);
  }
  return out;
}

}  // namespace dexcube::scenarios::figures
