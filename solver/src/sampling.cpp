#include "dexcube/sampling.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

namespace dexcube {

const char* to_string(SamplePattern p) {
  switch (p) {
    case SamplePattern::Grid: return "grid";
    case SamplePattern::Sobol: return "sobol";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

// Sobol direction numbers V_j = m_j 2^(32-j) for the first three
// dimensions (Joe and Kuo, new-joe-kuo-6.21201: dimension 2 has s = 1,
// a = 0, m = {1}; dimension 3 has s = 2, a = 1, m = {1, 3}; dimension 1 is
// van der Corput's sequence in base 2).
std::array<std::array<std::uint32_t, 32>, 3> sobol_directions() {
  std::array<std::array<std::uint32_t, 32>, 3> v{};
  for (int j = 0; j < 32; ++j) v[0][j] = std::uint32_t{1} << (31 - j);
  v[1][0] = std::uint32_t{1} << 31;
  for (int j = 1; j < 32; ++j) v[1][j] = v[1][j - 1] ^ (v[1][j - 1] >> 1);
  v[2][0] = std::uint32_t{1} << 31;
  v[2][1] = std::uint32_t{3} << 30;
  for (int j = 2; j < 32; ++j) v[2][j] = v[2][j - 2] ^ (v[2][j - 2] >> 2) ^ v[2][j - 1];
  return v;
}

// Points per axis of a grid of about `samples` points.
std::size_t grid_side(std::size_t samples, int dim) {
  auto n = static_cast<std::size_t>(std::llround(std::pow(static_cast<double>(samples), 1.0 / dim)));
  return std::max<std::size_t>(n, 2);
}

// A static kd-tree over points for the L-inf distance to the nearest one.
class LinfTree {
 public:
  LinfTree(std::vector<Point> points, int dim) : pts_(std::move(points)), dim_(dim) {
    if (!pts_.empty()) build(0, pts_.size(), 0);
  }

  bool empty() const { return pts_.empty(); }

  // min over the points w of |w - q|_inf, or +inf for an empty tree.
  double distance(const Point& q) const {
    double best = std::numeric_limits<double>::infinity();
    if (!pts_.empty()) search(0, pts_.size(), 0, q, best);
    return best;
  }

 private:
  static constexpr std::size_t kLeaf = 8;

  // Points [b, e) are split at the median m on axis `axis`: [b, m) lie at or
  // below pts_[m][axis], (m, e) at or above.
  void build(std::size_t b, std::size_t e, int axis) {
    if (e - b <= kLeaf) return;
    const std::size_t m = b + (e - b) / 2;
    std::nth_element(pts_.begin() + static_cast<std::ptrdiff_t>(b),
                     pts_.begin() + static_cast<std::ptrdiff_t>(m),
                     pts_.begin() + static_cast<std::ptrdiff_t>(e),
                     [axis](const Point& x, const Point& y) { return x[axis] < y[axis]; });
    const int next = (axis + 1) % dim_;
    build(b, m, next);
    build(m + 1, e, next);
  }

  double linf(const Point& a, const Point& b) const {
    double d = 0.0;
    for (int k = 0; k < dim_; ++k) d = std::max(d, std::abs(a[k] - b[k]));
    return d;
  }

  void search(std::size_t b, std::size_t e, int axis, const Point& q, double& best) const {
    if (e - b <= kLeaf) {
      for (std::size_t i = b; i < e; ++i) best = std::min(best, linf(pts_[i], q));
      return;
    }
    const std::size_t m = b + (e - b) / 2;
    const double diff = q[axis] - pts_[m][axis];
    best = std::min(best, linf(pts_[m], q));
    const int next = (axis + 1) % dim_;
    // Near side first; the far side only if the slab is closer than best.
    if (diff < 0.0) {
      search(b, m, next, q, best);
      if (-diff < best) search(m + 1, e, next, q, best);
    } else {
      search(m + 1, e, next, q, best);
      if (diff < best) search(b, m, next, q, best);
    }
  }

  std::vector<Point> pts_;
  int dim_;
};

// h_N(c): the half-edge of the largest cube centred at c holding no failing
// sample in its interior and lying in the sampled region.
double half_edge(const LinfTree& failing, const Box& region, int dim, const Point& c) {
  double h = failing.distance(c);
  for (int k = 0; k < dim; ++k) h = std::min({h, c[k] - region[k].inf(), region[k].sup() - c[k]});
  return h;
}

// Compass search over the 3^dim - 1 directions {-1, 0, 1}^dim: h_N is
// piecewise linear with ridges along diagonals, where moves along the axes
// alone stall. The step halves whenever no direction improves.
std::pair<Point, double> pattern_search(const LinfTree& failing, const Box& region, int dim,
                                        Point c, double step, double min_step) {
  double h = half_edge(failing, region, dim, c);
  std::vector<Point> dirs;
  const int count = dim == 3 ? 27 : 9;
  for (int i = 0; i < count; ++i) {
    Point d{0.0, 0.0, 0.0};
    int r = i;
    for (int k = 0; k < dim; ++k) {
      d[k] = static_cast<double>(r % 3) - 1.0;
      r /= 3;
    }
    if (d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0) dirs.push_back(d);
  }
  for (int iter = 0; iter < 10'000 && step >= min_step; ++iter) {
    Point best_c = c;
    double best_h = h;
    for (const Point& d : dirs) {
      Point t = c;
      for (int k = 0; k < dim; ++k) t[k] += step * d[k];
      const double ht = half_edge(failing, region, dim, t);
      if (ht > best_h) {
        best_h = ht;
        best_c = t;
      }
    }
    if (best_h > h) {
      c = best_c;
      h = best_h;
    } else {
      step *= 0.5;
    }
  }
  return {c, h};
}

}  // namespace

std::vector<Point> sample_points(const Box& region, int dim, std::size_t samples,
                                 SamplePattern pattern) {
  std::vector<Point> out;
  const Point center = mid(region);
  if (pattern == SamplePattern::Grid) {
    const std::size_t n = grid_side(samples, dim);
    std::size_t total = 1;
    for (int k = 0; k < dim; ++k) total *= n;
    out.reserve(total);
    for (std::size_t i = 0; i < total; ++i) {
      Point p = center;
      std::size_t r = i;
      for (int k = 0; k < dim; ++k) {
        const double lo = region[k].inf(), hi = region[k].sup();
        const auto j = static_cast<double>(r % n);
        r /= n;
        p[k] = lo + (hi - lo) * j / static_cast<double>(n - 1);
      }
      out.push_back(p);
    }
    return out;
  }
  // Sobol in Gray-code order, skipping the all-zero first point.
  static const auto v = sobol_directions();
  std::array<std::uint32_t, 3> x{0, 0, 0};
  out.reserve(samples);
  for (std::size_t i = 1; i <= samples; ++i) {
    const int c = std::countr_one(static_cast<std::uint64_t>(i - 1));  // rightmost zero bit of i-1
    for (int k = 0; k < dim; ++k) x[k] ^= v[k][std::min(c, 31)];
    Point p = center;
    for (int k = 0; k < dim; ++k) {
      const double lo = region[k].inf(), hi = region[k].sup();
      p[k] = lo + (hi - lo) * (static_cast<double>(x[k]) * 0x1p-32);
    }
    out.push_back(p);
  }
  return out;
}

SamplingResult largest_cube_sampling(const Mechanism& mech, const Criteria& criteria,
                                     const SamplingOptions& options) {
  const auto t0 = Clock::now();
  SamplingResult result;
  const int dim = mech.dimension();
  result.dimension = dim;
  Box region = options.region ? *options.region : mech.workspace_bounds();
  if (dim == 2) region[2] = Interval(0.0);
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  result.threads = threads;
  tbb::task_arena arena(threads);

  std::vector<Point> pts = sample_points(region, dim, options.samples, options.pattern);
  result.samples_evaluated = pts.size();
  if (options.pattern == SamplePattern::Grid) {
    result.spacing = max_width(region, dim) / static_cast<double>(grid_side(options.samples, dim) - 1);
  } else {
    result.spacing = std::pow(measure(region, dim) / static_cast<double>(pts.size()), 1.0 / dim);
  }

  // The criterion at every sample, exactly as a NumPy script would do it:
  // double precision eigenvalues, no enclosure. In chunks, so that the
  // time limit is checked between them.
  const auto out_of_time = [&] {
    return options.time_limit > 0.0 &&
           std::chrono::duration<double>(Clock::now() - t0).count() > options.time_limit;
  };
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  std::vector<char> dextrous(pts.size(), 0);
  std::size_t evaluated = 0;
  while (evaluated < pts.size()) {
    // At least one chunk: generating the points may itself have used the
    // time (sample_points is not chunked), and an estimate needs samples.
    if (evaluated > 0 && out_of_time()) {
      result.termination = Termination::TimeLimit;
      break;
    }
    const std::size_t end = std::min(pts.size(), evaluated + kChunk);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(evaluated, end, 1024),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) {
                            dextrous[i] = point_margins(mech, pts[i], criteria).margin() >= 0.0;
                          }
                        });
    });
    evaluated = end;
  }
  pts.resize(evaluated);
  dextrous.resize(evaluated);
  result.samples_evaluated = evaluated;
  std::vector<Point> failing;
  std::vector<std::size_t> good;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (dextrous[i]) {
      good.push_back(i);
    } else {
      failing.push_back(pts[i]);
    }
  }
  result.dextrous_samples = good.size();
  if (good.empty()) {
    if (result.termination == Termination::Converged) result.termination = Termination::Empty;
    result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }
  const LinfTree tree(std::move(failing), dim);

  // h_N at every dextrous sample; the best few seed the pattern search.
  // In chunks as well: past the time limit, only the samples done count.
  std::vector<double> h(good.size());
  std::size_t measured = 0;
  while (measured < good.size()) {
    if (measured > 0 && out_of_time()) {
      result.termination = Termination::TimeLimit;
      break;
    }
    const std::size_t end = std::min(good.size(), measured + kChunk);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(measured, end, 256),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) {
                            h[i] = half_edge(tree, region, dim, pts[good[i]]);
                          }
                        });
    });
    measured = end;
  }
  good.resize(measured);
  h.resize(measured);
  std::vector<std::size_t> order(good.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t k = std::min(std::max<std::size_t>(options.refine, 1), order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                    [&](std::size_t a, std::size_t b) { return h[a] > h[b] || (h[a] == h[b] && a < b); });

  std::vector<std::pair<Point, double>> refined(k);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, k, [&](std::size_t i) {
      refined[i] = pattern_search(tree, region, dim, pts[good[order[i]]], result.spacing,
                                  result.spacing * 1e-6);
    });
  });
  std::size_t best = 0;
  for (std::size_t i = 1; i < k; ++i) {
    if (refined[i].second > refined[best].second) best = i;
  }
  Point center = refined[best].first;
  if (dim == 2) center[2] = 0.0;
  result.center = center;
  result.edge = 2.0 * refined[best].second;
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace dexcube
