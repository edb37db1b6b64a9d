// The joint and psi ranges over a certified cube (cube_ranges.hpp).
#include "cube_ranges.hpp"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "dexcube/verify.hpp"

namespace dexcube {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

bool certify_outside(const Mechanism& mech, const Box& box, const Criteria& criteria,
                     std::size_t budget, const Deadline& deadline, std::size_t& verifications) {
  const int dim = mech.dimension();
  std::vector<Box> stack{box};
  std::size_t spent = 0;
  while (!stack.empty()) {
    const Box b = stack.back();
    stack.pop_back();
    if (budget-- == 0) return false;
    if (spent++ % 64 == 0 && deadline.passed()) return false;
    ++verifications;
    const Verdict v = verify(mech, b, criteria);
    if (v == Verdict::Outside) continue;
    if (v == Verdict::Inside) return false;
    const int k = widest_coordinate(b, dim);
    if (width(b[k]) < 1e-12) return false;
    const auto halves = bisect(b, k);
    stack.push_back(halves[1]);
    stack.push_back(halves[0]);
  }
  return true;
}

bool cube_ranges(const RangeContext& ctx, LargestCubeResult& result) {
  const Mechanism& mech = ctx.mech;
  const Criteria& criteria = ctx.criteria;
  const int dim = ctx.dim;
  const Deadline& deadline = ctx.deadline;
  const Point center = *result.center;
  const double h = 0.5 * result.edge;
  const Box cube = cube_box(center, h, dim);
  std::size_t& verifications = result.stats.verifications;

  // rho_i over the cube: natural extension intersected with the mean-value
  // form on 4^dim pieces.
  constexpr int kPieces = 4;
  Vec3<Interval> rho{Interval::empty(), Interval::empty(), Interval::empty()};
  const int total = dim == 3 ? kPieces * kPieces * kPieces : kPieces * kPieces;
  for (int idx = 0; idx < total; ++idx) {
    Box piece = cube;
    int r = idx;
    for (int k = 0; k < dim; ++k) {
      const int j = r % kPieces;
      r /= kPieces;
      const double w = (cube[k].sup() - cube[k].inf()) / kPieces;
      const double lo = j == 0 ? cube[k].inf() : cube[k].inf() + j * w;
      const double hi = j == kPieces - 1 ? cube[k].sup() : cube[k].inf() + (j + 1) * w;
      piece[k] = Interval(lo, hi);
    }
    // Adjacent pieces share their rounded cut points, so they cover the cube.
    const Vec3<DualI> x{DualI::variable(piece[0], 0), DualI::variable(piece[1], 1),
                        DualI::variable(piece[2], 2)};
    const Vec3<DualI> jx = mech.joints(x);
    const Point m = mid(piece);
    const Vec3<Interval> jm = mech.joints(thin_box(m));
    for (int i = 0; i < 3; ++i) {
      Interval mv = jm[i];
      for (int k = 0; k < dim; ++k) mv = mv + jx[i].d[k] * (piece[k] - Interval(m[k]));
      rho[i] = hull(rho[i], intersect(mv, jx[i].v));
    }
  }
  result.joint_ranges = rho;
  for (int i = 0; i < 3; ++i) {
    const double w = width(rho[i]);
    result.strokes[i] = dim == 2 ? rounding::add_up(result.edge, w) : w;
  }

  // psi ranges: sample to find where the extremes are, then prove bounds a
  // little beyond them with narrowed criteria (falling back to the
  // scenario's bounds, which the certified cube satisfies).
  constexpr int kSamples = 7;
  const int samples = dim == 3 ? kSamples * kSamples * kSamples : kSamples * kSamples;
  std::vector<Point> grid;
  std::vector<std::array<double, 2>> grid_psi;  // psi_1, psi_3
  for (int idx = 0; idx < samples; ++idx) {
    Point p = center;
    int r = idx;
    for (int k = 0; k < dim; ++k) {
      p[k] = center[k] - h + 2.0 * h * (r % kSamples) / (kSamples - 1);
      r /= kSamples;
    }
    const PointMargins pm = point_margins(mech, p, criteria);
    grid.push_back(p);
    grid_psi.push_back({pm.psi[0], pm.psi[2]});
  }
  // The grid misses interior extremes (the Orthoglide's psi_1 peaks at the
  // isotropic point inside the cube; the UraneSX's psi_3 has its least
  // value near x = 0 and other local minima at corners): refine each
  // extreme by a compass search over the cube, in double precision, from
  // the centre and the best few grid points. The proofs below only need
  // good guesses; a wrong guess costs a looser bound.
  auto compass = [&](int which, int sign, Point p) {
    double best = point_margins(mech, p, criteria).psi[which];
    double step = h / (kSamples - 1);
    for (int iter = 0; iter < 400 && step > 1e-9 * h; ++iter) {
      bool moved = false;
      for (int k = 0; k < dim && !moved; ++k) {
        for (const double dir : {-1.0, 1.0}) {
          Point q = p;
          q[k] = std::clamp(p[k] + dir * step, center[k] - h, center[k] + h);
          const double v = point_margins(mech, q, criteria).psi[which];
          if (sign * v > sign * best) {
            best = v;
            p = q;
            moved = true;
            break;
          }
        }
      }
      if (!moved) step /= 2;
    }
    return best;
  };
  auto extreme = [&](int which, int sign) {
    const int column = which == 0 ? 0 : 1;
    std::vector<int> order(grid.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    constexpr std::size_t kStarts = 4;
    const std::size_t starts = std::min(kStarts, order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(starts), order.end(),
                      [&](int a, int b) { return sign * grid_psi[a][column] > sign * grid_psi[b][column]; });
    double best = compass(which, sign, center);
    for (std::size_t i = 0; i < starts; ++i) {
      const double v = compass(which, sign, grid[order[i]]);
      if (sign * v > sign * best) best = v;
    }
    return best;
  };
  const double s1_min = extreme(0, -1), s1_max = extreme(0, +1);
  const double s3_min = extreme(2, -1), s3_max = extreme(2, +1);
  const std::size_t budget = ctx.certify_budget;
  const Interval huge(1e6), tiny(1e-6);
  auto slack = [](double v, int t) { return std::ldexp(1e-4, 2 * t) * std::max(1.0, std::fabs(v)); };
  // Four independent proofs (each relies only on the cube's certificate for
  // psi_min <= psi <= psi_max), run side by side.
  double psi1_lo = criteria.psi_min.inf(), psi3_hi = criteria.psi_max.sup();
  double psi1_hi = kInf, psi3_lo = -kInf;
  std::array<std::size_t, 4> spent{0, 0, 0, 0};
  // A proof that failed once the deadline had passed may have been cut
  // short (one slot per proof: they run side by side).
  std::array<bool, 4> cut{false, false, false, false};
  auto raise_psi1_lo = [&] {
    for (int t = 0; t < 3; ++t) {
      const double a = s1_min - slack(s1_min, t);
      if (!(a > criteria.psi_min.inf())) break;
      const CertifyResult r =
          certify_inside(mech, cube, {Interval(a), criteria.psi_max}, {budget, 1e-12, false, deadline});
      spent[0] += r.boxes;
      if (r.verdict == Verdict::Inside) {
        psi1_lo = a;
        break;
      }
      if (r.stopped) {
        cut[0] = true;
        break;
      }
    }
  };
  auto lower_psi3_hi = [&] {
    for (int t = 0; t < 3; ++t) {
      const double b = s3_max + slack(s3_max, t);
      if (!(b < criteria.psi_max.sup())) break;
      const CertifyResult r =
          certify_inside(mech, cube, {criteria.psi_min, Interval(b)}, {budget, 1e-12, false, deadline});
      spent[1] += r.boxes;
      if (r.verdict == Verdict::Inside) {
        psi3_hi = b;
        break;
      }
      if (r.stopped) {
        cut[1] = true;
        break;
      }
    }
  };
  auto lower_psi1_hi = [&] {
    for (int t = 0; t < 3; ++t) {
      // Every point fails psi >= a with psi_3 <= 1e6, so psi_1 < a there.
      const double a = s1_max + slack(s1_max, t);
      if (!(a < criteria.psi_max.sup())) break;
      if (certify_outside(mech, cube, {Interval(a), huge}, budget, deadline, spent[2])) {
        psi1_hi = a;
        break;
      }
      if (deadline.passed()) {
        cut[2] = true;
        break;
      }
    }
  };
  auto raise_psi3_lo = [&] {
    for (int t = 0; t < 3; ++t) {
      // Every point fails psi <= b with psi_1 >= 1e-6, so psi_3 > b there.
      const double b = s3_min - slack(s3_min, t);
      if (!(b > criteria.psi_min.inf())) break;
      if (certify_outside(mech, cube, {tiny, Interval(b)}, budget, deadline, spent[3])) {
        psi3_lo = b;
        break;
      }
      if (deadline.passed()) {
        cut[3] = true;
        break;
      }
    }
  };
  if (ctx.threads > 1) {
    ctx.arena.execute([&] { tbb::parallel_invoke(raise_psi1_lo, lower_psi3_hi, lower_psi1_hi, raise_psi3_lo); });
  } else {
    raise_psi1_lo();
    lower_psi3_hi();
    lower_psi1_hi();
    raise_psi3_lo();
  }
  for (const std::size_t n : spent) verifications += n;
  // psi_1 <= psi_3 <= sup psi_3 and psi_3 >= psi_1 >= inf psi_1.
  psi1_hi = std::min(psi1_hi, psi3_hi);
  psi3_lo = std::max(psi3_lo, psi1_lo);
  result.psi_range = {Interval(psi1_lo, psi1_hi), Interval(psi1_lo, psi3_hi), Interval(psi3_lo, psi3_hi)};
  return !(cut[0] || cut[1] || cut[2] || cut[3]);
}

}  // namespace dexcube
