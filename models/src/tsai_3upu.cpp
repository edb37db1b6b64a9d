#include "dexcube/models/tsai_3upu.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "dexcube/model_adapter.hpp"
#include "dexcube/trig.hpp"

namespace dexcube {
namespace {

// The clearance of leg i from rho_i^2 (tsai_3upu.hpp): B_ii^2 = 1 where the
// unit direction n_i = w_i / rho_i is defined. An enclosure of rho_i^2 that
// is not certainly positive may hold the leg's singular point, where n_i
// is not defined: [0, 1], never certainly positive, so such a box is never
// Inside. In double precision (proposals only) a point at rho_i = 0 gets -1,
// which point_margins reads as outside. No derivative: the clearance is
// constant wherever it is smooth.
double defined_one(double rho_sq) { return rho_sq > 0.0 ? 1.0 : -1.0; }
Interval defined_one(const Interval& rho_sq) {
  return certainly_positive(rho_sq) ? Interval(1.0) : Interval(0.0, 1.0);
}
Ball defined_one(const Ball& rho_sq) {
  return certainly_positive(to_interval(rho_sq)) ? Ball(1.0) : Ball(0.5, 0.5);
}
template <class T, int N>
Dual<T, N> defined_one(const Dual<T, N>& rho_sq) {
  return Dual<T, N>(defined_one(rho_sq.v));
}

// An enclosed constant as a constant of S (no derivative), for the family's
// scalars; model_constant (model_adapter.hpp) for the point scalars.
template <class S>
S lift(const Interval& x);
template <>
Interval lift<Interval>(const Interval& x) { return x; }
template <>
DualI lift<DualI>(const Interval& x) { return DualI(x); }
template <>
DualDI lift<DualDI>(const Interval& x) { return DualDI(DualI(x)); }

template <class S>
struct Constants {
  std::array<S, 3> cu, su;  // cos phi_i, sin phi_i
  S r_minus_r;              // r - R
  S one;
};

// One leg at p: w_i = p + (r - R) u_i and rho_i^2 = |w_i|^2.
template <class S>
struct Leg {
  Vec3<S> w;
  S rho_sq;
};

template <class S>
Leg<S> leg(const Constants<S>& k, std::size_t i, const Vec3<S>& p) {
  Leg<S> l;
  l.w = {p[0] + k.r_minus_r * k.cu[i], p[1] + k.r_minus_r * k.su[i], p[2]};
  l.rho_sq = sqr_of(l.w[0]) + sqr_of(l.w[1]) + sqr_of(l.w[2]);
  return l;
}

// Every leg's direction defined: the clearance's innermost value positive.
bool certainly_defined(const Interval& c) { return certainly_positive(c); }
template <class T, int N>
bool certainly_defined(const Dual<T, N>& c) { return certainly_defined(c.v); }
template <class S>
bool defined(const LegGram<S>& g) {
  for (const S& c : g.clearance) {
    if (!certainly_defined(c)) return false;
  }
  return true;
}

// The model (model_adapter.hpp): equations written once over the scalar.
class Tsai3Upu {
 public:
  explicit Tsai3Upu(const TsaiSpec& spec) : name_(spec.name) {
    if (!certainly_positive(spec.base_radius) || !is_bounded(spec.base_radius)) {
      throw std::invalid_argument("base_radius must be a finite number > 0");
    }
    if (!certainly_nonnegative(spec.platform_radius) || !is_bounded(spec.platform_radius)) {
      throw std::invalid_argument("platform_radius must be a finite number >= 0");
    }
    for (const Interval& s : spec.stroke_max) {
      if (!certainly_positive(s) || !is_bounded(s)) {
        throw std::invalid_argument("every stroke's max must be a finite number > 0");
      }
    }
    std::array<Interval, 3> cu, su;
    if (spec.azimuth) {
      for (std::size_t i = 0; i < 3; ++i) {
        cu[i] = cos_enclosure((*spec.azimuth)[i]);
        su[i] = sin_enclosure((*spec.azimuth)[i]);
      }
    } else {
      const Interval half_sqrt3 = sqrt(Interval(3.0)) / Interval(2.0);
      cu = {Interval(1.0), Interval(-0.5), Interval(-0.5)};
      su = {Interval(0.0), half_sqrt3, -half_sqrt3};
    }
    const Interval rr = spec.platform_radius - spec.base_radius;
    std::apply([&](auto&... k) { (fill(k, cu, su, rr), ...); }, constants_);
    set_family(rr, cu, su);
    // |w_i| <= rho_max_i: p lies in the ball of radius rho_max_i about
    // b_i - a_i = (R - r) u_i; boxed, and intersected over the legs.
    const double big = std::max({spec.stroke_max[0].sup(), spec.stroke_max[1].sup(), spec.stroke_max[2].sup()});
    bounds_ = {Interval(-big, big), Interval(-big, big), Interval(-big, big)};
    for (std::size_t i = 0; i < 3; ++i) {
      const Interval& reach = spec.stroke_max[i];
      const Interval center[3] = {-rr * cu[i], -rr * su[i], Interval(0.0)};
      for (std::size_t k = 0; k < 3; ++k) {
        bounds_[k] = intersect(bounds_[k], Interval((center[k] - reach).inf(), (center[k] + reach).sup()));
      }
    }
  }

  std::string name() const { return name_; }
  int dimension() const { return 3; }
  Box workspace_bounds() const { return bounds_; }
  std::array<Interval, 3> length_squared() const { return {Interval(1.0), Interval(1.0), Interval(1.0)}; }

  template <class S>
  LegGram<S> legs(const Vec3<S>& p) const {
    return eval(std::get<Constants<S>>(constants_), p);
  }

  template <class S>
  Vec3<S> joints(const Vec3<S>& p) const {
    const Constants<S>& k = std::get<Constants<S>>(constants_);
    Vec3<S> rho;
    for (std::size_t i = 0; i < 3; ++i) rho[i] = model_sqrt(leg(k, i, p).rho_sq);
    return rho;
  }

  // cos of the angle between leg i and the downward vertical -z.
  template <class S>
  Vec3<S> passive_cosines(const Vec3<S>& p) const {
    const Constants<S>& k = std::get<Constants<S>>(constants_);
    Vec3<S> c;
    for (std::size_t i = 0; i < 3; ++i) {
      const Leg<S> l = leg(k, i, p);
      c[i] = -l.w[2] / model_sqrt(l.rho_sq);
    }
    return c;
  }

  // The legs in the design parameter theta_0 = r - R (R and r enter only
  // through it; theta_1, theta_2 are unused, with zero deviation), for a
  // family wider than a literal's enclosure (mechanism.hpp); each needs
  // every rho_i^2 certainly positive, so that the legs are smooth in theta.
  std::optional<ParameterSlopes> parameter_slopes(const Vec3<Interval>& p) const {
    if (!family_) return std::nullopt;
    ParameterSlopes s;
    s.legs = eval(family_->slopes, Vec3<DualI>{DualI(p[0]), DualI(p[1]), DualI(p[2])});
    if (!defined(s.legs)) return std::nullopt;
    s.center_legs = eval(family_->center, p);
    for (std::size_t i = 0; i < 3; ++i) {
      s.length_sq[i] = DualI(Interval(1.0));
      s.center_length_sq[i] = Interval(1.0);
    }
    s.deviation = family_->deviation;
    return s;
  }
  std::optional<ParameterTaylor> parameter_taylor(const Vec3<Interval>& p) const {
    if (!family_) return std::nullopt;
    ParameterTaylor t;
    t.over_family = eval(family_->taylor, Vec3<DualDI>{lift<DualDI>(p[0]), lift<DualDI>(p[1]), lift<DualDI>(p[2])});
    if (!defined(t.over_family)) return std::nullopt;
    t.at_center = eval(family_->center_slopes, Vec3<DualI>{DualI(p[0]), DualI(p[1]), DualI(p[2])});
    for (std::size_t i = 0; i < 3; ++i) {
      t.length_sq[i] = Dual<DualI, 3>(DualI(Interval(1.0)));
      t.center_length_sq[i] = DualI(Interval(1.0));
    }
    t.deviation = family_->deviation;
    return t;
  }
  std::optional<ParameterGradientSlopes> parameter_gradient_slopes(const Box& box) const {
    if (!family_) return std::nullopt;
    ParameterGradientSlopes s;
    const auto [p, pc] = box_variables(box);
    s.legs = eval(family_->box_slopes, p);
    if (!defined(s.legs)) return std::nullopt;
    s.center_legs = eval(family_->center_box, pc);
    for (std::size_t i = 0; i < 3; ++i) {
      s.length_sq[i] = DualI(Interval(1.0));
      s.center_length_sq[i] = Interval(1.0);
    }
    s.deviation = family_->deviation;
    return s;
  }

 private:
  template <class S>
  static void fill(Constants<S>& k, const std::array<Interval, 3>& cu, const std::array<Interval, 3>& su,
                   const Interval& rr) {
    for (std::size_t i = 0; i < 3; ++i) {
      k.cu[i] = model_constant<S>(cu[i]);
      k.su[i] = model_constant<S>(su[i]);
    }
    k.r_minus_r = model_constant<S>(rr);
    k.one = model_constant<S>(Interval(1.0));
  }

  template <class S>
  static Constants<S> constants_of(const S& rr, const std::array<Interval, 3>& cu, const std::array<Interval, 3>& su) {
    Constants<S> k;
    for (std::size_t i = 0; i < 3; ++i) {
      k.cu[i] = lift<S>(cu[i]);
      k.su[i] = lift<S>(su[i]);
    }
    k.r_minus_r = rr;
    k.one = lift<S>(Interval(1.0));
    return k;
  }

  // clearance_i = 1 (where defined), gram_ij = n_i . n_j =
  // (w_i . w_j) / (rho_i rho_j).
  template <class S>
  static LegGram<S> eval(const Constants<S>& k, const Vec3<S>& p) {
    LegGram<S> g;
    std::array<Leg<S>, 3> l;
    std::array<S, 3> inv;
    for (std::size_t i = 0; i < 3; ++i) {
      l[i] = leg(k, i, p);
      g.clearance[i] = defined_one(l[i].rho_sq);
      inv[i] = k.one / model_sqrt(l[i].rho_sq);
    }
    const auto dot = [](const Vec3<S>& a, const Vec3<S>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    g.gram = {dot(l[0].w, l[1].w) * (inv[0] * inv[1]), dot(l[0].w, l[2].w) * (inv[0] * inv[2]),
              dot(l[1].w, l[2].w) * (inv[1] * inv[2])};
    return g;
  }

  // Only for a family wider than a literal's enclosure: a single machine's
  // natural enclosure is already a few ulps wide.
  void set_family(const Interval& rr, const std::array<Interval, 3>& cu, const std::array<Interval, 3>& su) {
    if (!(width(rr) > 1e-12 * std::max(1.0, mag(rr)))) return;
    Family f;
    const Interval center(mid(rr));
    f.deviation = {rr - center, Interval(0.0), Interval(0.0)};
    const DualI over = DualI::variable(rr, 0);
    const DualI at_center = DualI::variable(center, 0);
    DualDI second(over);
    second.d[0] = DualI(Interval(1.0));
    f.slopes = constants_of(over, cu, su);
    f.center = constants_of(center, cu, su);
    f.taylor = constants_of(second, cu, su);
    f.center_slopes = constants_of(at_center, cu, su);
    f.box_slopes = constants_of(DualDI(over), cu, su);
    f.center_box = constants_of(DualI(center), cu, su);
    family_ = f;
  }

  struct Family {
    Constants<DualI> slopes;         // theta over the family, d/dtheta_j
    Constants<Interval> center;      // the machine theta_c
    Constants<DualDI> taylor;        // theta with second derivatives
    Constants<DualI> center_slopes;  // theta_c with d/dtheta_j
    Constants<DualDI> box_slopes;    // slopes, for duals in p over them
    Constants<DualI> center_box;     // centre, for duals in p
    std::array<Interval, 3> deviation{Interval(0.0), Interval(0.0), Interval(0.0)};
  };
  std::optional<Family> family_;

  std::string name_;
  std::tuple<Constants<double>, Constants<Interval>, Constants<DualD>, Constants<DualI>, Constants<Ball>,
             Constants<DualB>>
      constants_;
  Box bounds_{};
};

// det A (rows w_i) and det B = rho_0 rho_1 rho_2 of the unscaled velocity
// equation, in double precision; nothing at a leg's singular point.
std::optional<VelocityDeterminants> determinants(const TsaiSpec& spec, const Point& p) {
  const double rr = mid(spec.platform_radius) - mid(spec.base_radius);
  Eigen::Matrix3d a;
  double det_b = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double phi = spec.azimuth ? mid((*spec.azimuth)[static_cast<std::size_t>(i)]) : i * (2.0 * M_PI / 3.0);
    const Eigen::Vector3d w(p[0] + rr * std::cos(phi), p[1] + rr * std::sin(phi), p[2]);
    const double rho = w.norm();
    if (!(rho > 0.0)) return std::nullopt;
    a.row(i) = w.transpose();
    det_b *= rho;
  }
  return VelocityDeterminants{a.determinant(), det_b};
}

}  // namespace

std::unique_ptr<Mechanism> make_tsai_3upu(const TsaiSpec& spec) {
  return std::make_unique<ModelAdapter<Tsai3Upu>>(spec);
}

Machine make_machine(const TsaiSpec& spec) {
  Machine m;
  m.mechanism = make_tsai_3upu(spec);
  m.description.actuation = Actuation::Linear;
  m.description.below_base = true;
  m.description.determinants = [spec](const Point& p) { return determinants(spec, p); };
  return m;
}

}  // namespace dexcube
