// Axis-aligned boxes in R^3 as three intervals. A planar problem (the
// UraneSX, whose criterion ignores z) uses boxes whose z is thin [0, 0];
// only the first `dim` coordinates are bisected, measured and searched.
#pragma once

#include <array>

#include "dexcube/interval.hpp"

namespace dexcube {

template <class T>
using Vec3 = std::array<T, 3>;

using Box = Vec3<Interval>;
using Point = Vec3<double>;

inline Point mid(const Box& x) { return {mid(x[0]), mid(x[1]), mid(x[2])}; }

inline Box thin_box(const Point& p) { return {Interval(p[0]), Interval(p[1]), Interval(p[2])}; }

// The largest width over the first dim coordinates.
inline double max_width(const Box& x, int dim) {
  double w = 0.0;
  for (int k = 0; k < dim; ++k) w = std::max(w, width(x[k]));
  return w;
}

inline int widest_coordinate(const Box& x, int dim) {
  int best = 0;
  for (int k = 1; k < dim; ++k) {
    if (width(x[k]) > width(x[best])) best = k;
  }
  return best;
}

// Splits x at the midpoint of coordinate k; the halves share that face.
inline std::array<Box, 2> bisect(const Box& x, int k) {
  const double m = mid(x[k]);
  Box lo = x, hi = x;
  lo[k] = Interval(x[k].inf(), m);
  hi[k] = Interval(m, x[k].sup());
  return {lo, hi};
}

// Volume (dim = 3) or area (dim = 2), rounded to nearest: a measure for
// reports, not part of any certificate.
inline double measure(const Box& x, int dim) {
  double v = 1.0;
  for (int k = 0; k < dim; ++k) v *= x[k].sup() - x[k].inf();
  return v;
}

inline bool is_subset(const Box& x, const Box& y) {
  return is_subset(x[0], y[0]) && is_subset(x[1], y[1]) && is_subset(x[2], y[2]);
}

inline Box hull(const Box& x, const Box& y) {
  return {hull(x[0], y[0]), hull(x[1], y[1]), hull(x[2], y[2])};
}

inline Box intersect(const Box& x, const Box& y) {
  return {intersect(x[0], y[0]), intersect(x[1], y[1]), intersect(x[2], y[2])};
}

inline bool is_empty(const Box& x) { return is_empty(x[0]) || is_empty(x[1]) || is_empty(x[2]); }

// The cube [c - h, c + h] in the first dim coordinates (others thin at c),
// with its endpoints rounded outward so that it contains the real cube.
inline Box cube_box(const Point& c, double h, int dim) {
  Box b = thin_box(c);
  for (int k = 0; k < dim; ++k) {
    b[k] = Interval(rounding::sub_down(c[k], h), rounding::add_up(c[k], h));
  }
  return b;
}

}  // namespace dexcube

namespace dexcube {

// Volume or area enclosed with outward rounding, for certified totals.
inline Interval measure_enclosure(const Box& x, int dim) {
  // Widths are >= 0, so the product's ends are the directed products of
  // the widths' ends.
  double lo = 1.0, hi = 1.0;
  for (int k = 0; k < dim; ++k) {
    lo = rounding::mul_down(lo, rounding::sub_down(x[k].sup(), x[k].inf()));
    hi = rounding::mul_up(hi, rounding::sub_up(x[k].sup(), x[k].inf()));
  }
  return Interval(lo, hi);
}

}  // namespace dexcube
