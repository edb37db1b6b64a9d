#include "cube_upper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dexcube/dual.hpp"
#include "dexcube/local/local_search.hpp"
#include "dexcube/rounding.hpp"

namespace dexcube::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// max over c in [a, b] of |w - c|, rounded up.
double farthest(double w, const Interval& c) {
  const double to_inf = w >= c.inf() ? rounding::sub_up(w, c.inf()) : rounding::sub_up(c.inf(), w);
  const double to_sup = w >= c.sup() ? rounding::sub_up(w, c.sup()) : rounding::sub_up(c.sup(), w);
  return std::max(to_inf, to_sup);
}

}  // namespace

UpperProver::UpperProver(const Mechanism& mech, const Criteria& criteria, const BoxVerifier& verifier,
                         const Box& bounds)
    : mech_(mech),
      criteria_(criteria),
      verifier_(verifier),
      dim_(mech.dimension()),
      bounds_(bounds),
      lsq_(mech.length_squared()),
      lambda_lo_(criteria.lambda_lo()),
      lambda_hi_(criteria.lambda_hi()) {
  grid_.reset(bounds_, dim_);
}

void UpperProver::add_witness(const Point& w) {
  grid_.add(w, static_cast<std::uint32_t>(witnesses_.size()));
  witnesses_.push_back(w);
}

double UpperProver::upper_bound(const Box& c, double inherited, std::size_t count, double drop_at) const {
  double u = inherited;
  for (int k = 0; k < dim_; ++k) {
    u = std::min(u, rounding::sub_up(c[k].sup(), bounds_[k].inf()));
    u = std::min(u, rounding::sub_up(bounds_[k].sup(), c[k].inf()));
  }
  if (!(u > drop_at)) return u;
  // Only a witness within |w - mid c|_inf < u of the centre can lower u.
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int k = 0; k < dim_; ++k) {
    lo[k] = grid_.index(k, c[k].sup() - u);
    hi[k] = grid_.index(k, c[k].inf() + u);
  }
  for (int i0 = lo[0]; i0 <= hi[0]; ++i0) {
    for (int i1 = lo[1]; i1 <= hi[1]; ++i1) {
      for (int i2 = lo[2]; i2 <= hi[2]; ++i2) {
        for (const std::uint32_t i : grid_.cell(i0, i1, i2)) {
          if (i >= count) break;  // cells list witnesses in the order found
          u = std::min(u, witness_bound(witnesses_[i], c));
        }
        if (!(u > drop_at)) return u;
      }
    }
  }
  return u;
}

BoundEvidence UpperProver::explain_bound(const Box& c, double u, std::size_t count) const {
  BoundEvidence e;
  double from_bounds = kInf;
  for (int k = 0; k < dim_; ++k) {
    from_bounds = std::min(from_bounds, rounding::sub_up(c[k].sup(), bounds_[k].inf()));
    from_bounds = std::min(from_bounds, rounding::sub_up(bounds_[k].sup(), c[k].inf()));
  }
  if (from_bounds <= u) {
    e.kind = BoundProof::Bounds;
    return e;
  }
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int k = 0; k < dim_; ++k) {
    lo[k] = grid_.index(k, c[k].sup() - from_bounds);
    hi[k] = grid_.index(k, c[k].inf() + from_bounds);
  }
  for (int i0 = lo[0]; i0 <= hi[0]; ++i0) {
    for (int i1 = lo[1]; i1 <= hi[1]; ++i1) {
      for (int i2 = lo[2]; i2 <= hi[2]; ++i2) {
        for (const std::uint32_t i : grid_.cell(i0, i1, i2)) {
          if (i >= count) break;
          if (witness_bound(witnesses_[i], c) <= u) {
            e.kind = BoundProof::Witness;
            e.point = witnesses_[i];
            return e;
          }
        }
      }
    }
  }
  return e;  // not reached: u came from one of these candidates
}

double UpperProver::witness_bound(const Point& w, const Box& c) const {
  double d = 0.0;
  for (int k = 0; k < dim_; ++k) d = std::max(d, farthest(w[k], c[k]));
  return d;
}

bool UpperProver::prove_witness(const Point& m, Point& w, std::size_t& verifications) const {
  ++verifications;
  if (verifier_(thin_box(w)) == Verdict::Outside) return true;
  Point v = w;
  for (int k = 0; k < dim_; ++k) v[k] = w[k] + 1e-6 * (w[k] - m[k]);
  ++verifications;
  if (verifier_(thin_box(v)) == Verdict::Outside) {
    w = v;
    return true;
  }
  return false;
}

Point UpperProver::relative_place(const Point& m, const Point& w) const {
  Point s{0.0, 0.0, 0.0};
  int big = 0;
  for (int k = 1; k < dim_; ++k) {
    if (std::fabs(w[k] - m[k]) > std::fabs(w[big] - m[big])) big = k;
  }
  const double norm = std::fabs(w[big] - m[big]);
  if (!(norm > 0.0)) return s;
  for (int k = 0; k < dim_; ++k) s[k] = k == big ? std::copysign(1.0, w[k] - m[k]) : (w[k] - m[k]) / norm;
  return s;
}

MovingBound UpperProver::moving_bound(const Box& box, const Point& m, const Point& w, double hi, double r,
                                      std::size_t& verifications) const {
  Point s{0.0, 0.0, 0.0};
  double norm = 0.0;
  for (int k = 0; k < dim_; ++k) norm = std::max(norm, std::fabs(w[k] - m[k]));
  if (!(norm > 0.0)) return {};
  double s_max = 0.0;  // |s|_inf, about 1
  for (int k = 0; k < dim_; ++k) {
    s[k] = (w[k] - m[k]) / norm;
    s_max = std::max(s_max, std::fabs(s[k]));
  }
  auto outside_at = [&](double h) {
    Box o = box;
    for (int k = 0; k < dim_; ++k) {
      o[k] = Interval(rounding::add_down(box[k].inf(), rounding::mul_down(h, s[k])),
                      rounding::add_up(box[k].sup(), rounding::mul_up(h, s[k])));
    }
    ++verifications;
    return verifier_(o) == Verdict::Outside;
  };
  double bad = hi, good = hi + r;
  if (!outside_at(good)) return {};
  for (int i = 0; i < 4; ++i) {
    const double h = 0.5 * (bad + good);
    (outside_at(h) ? good : bad) = h;
  }
  return {rounding::mul_up(good, s_max), good, s};
}

UpperProver::Linearised UpperProver::linearise(const Box& x, const Point& y, int which) const {
  Linearised out;
  const Vec3<DualI> p{DualI::variable(x[0], 0), DualI::variable(x[1], 1), DualI::variable(x[2], 2)};
  const LegGram<DualI> g = mech_.legs(p);
  for (int i = 0; i < 3; ++i) {
    if (!certainly_positive(g.clearance[i].v)) return out;
  }
  const DualI d = which == 0 ? det(lower_pencil(g, lsq_, lambda_lo_)) : det(upper_pencil(g, lsq_, lambda_hi_));
  const LegGram<Interval> gy = mech_.legs(thin_box(y));
  out.value = which == 0 ? det(lower_pencil(gy, lsq_, lambda_lo_)) : det(upper_pencil(gy, lsq_, lambda_hi_));
  out.grad = {d.d[0], d.d[1], d.d[2]};
  out.ok = !is_empty(out.value);
  for (const Interval& gk : out.grad) out.ok = out.ok && !is_empty(gk);
  return out;
}

UpperProver::ContactForm UpperProver::contact_form(const Box& box, const Point& m, double h, const Point& s) const {
  ContactForm f;
  Point y = m;
  Box x = box;
  for (int k = 0; k < dim_; ++k) {
    y[k] = m[k] + h * s[k];
    x[k] = Interval(rounding::add_down(box[k].inf(), rounding::mul_down(h, s[k])),
                    rounding::add_up(box[k].sup(), rounding::mul_up(h, s[k])));
    f.offset[k] = Interval(m[k]) + Interval(h) * Interval(s[k]) - Interval(y[k]);
    if (!contains(x[k], y[k])) return f;
  }
  const local::SmoothMargins sm = local::smooth_margins(mech_, criteria_, y);
  f.which = sm.g[0] < sm.g[1] ? 0 : 1;
  f.lin = linearise(x, y, f.which);
  f.ok = f.lin.ok;
  return f;
}

std::optional<double> UpperProver::pair_certificate(const Box& box, const Point& m, const ContactForm& f1,
                                                    const ContactForm& f2) const {
  std::array<Interval, 3> delta{};
  for (int k = 0; k < dim_; ++k) delta[k] = box[k] - Interval(m[k]);
  std::vector<double> weights{0.0, 1.0};
  for (int k = 0; k < dim_; ++k) {
    const double g1 = mid(f1.lin.grad[k]), g2 = mid(f2.lin.grad[k]);
    if (g2 != g1) {
      const double t = g2 / (g2 - g1);  // a g1 + (1 - a) g2 = 0
      if (t > 0.0 && t < 1.0) weights.push_back(t);
    }
  }
  for (const double t : weights) {
    const Interval a(t), b(1.0 - t);  // both >= 0: any such pair is valid
    Interval total = a * f1.lin.value + b * f2.lin.value;
    for (int k = 0; k < dim_; ++k) {
      total = total + (a * f1.lin.grad[k] + b * f2.lin.grad[k]) * delta[k] +
              a * f1.lin.grad[k] * f1.offset[k] + b * f2.lin.grad[k] * f2.offset[k];
    }
    if (certainly_negative(total)) return t;
  }
  return std::nullopt;
}

}  // namespace dexcube::detail
