#include "dexcube/models/delta.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "dexcube/model_adapter.hpp"

namespace dexcube {
namespace {



template <class S>
struct Constants {
  std::array<S, 3> cu, su;  // cos phi_i, sin phi_i
  S r_minus_r;              // r - R
  S a, a_sq, f, f_sq, half;
};

// An enclosed constant as a constant of S (no derivative).
template <class S>
S lift(const Interval& x);
template <>
Interval lift<Interval>(const Interval& x) { return x; }
template <>
DualI lift<DualI>(const Interval& x) { return DualI(x); }
template <>
DualDI lift<DualDI>(const Interval& x) { return DualDI(DualI(x)); }

// The constants from theta = (r - R, a, f) given in S, which may carry
// derivatives in theta (the design parameters of a family, docs/method.md §7).
template <class S>
Constants<S> constants_of(const S& rr, const S& a, const S& f) {
  const Interval half_sqrt3 = sqrt(Interval(3.0)) / Interval(2.0);
  const std::array<Interval, 3> cu{Interval(1.0), Interval(-0.5), Interval(-0.5)};
  const std::array<Interval, 3> su{Interval(0.0), half_sqrt3, -half_sqrt3};
  Constants<S> k;
  for (int i = 0; i < 3; ++i) {
    k.cu[i] = lift<S>(cu[i]);
    k.su[i] = lift<S>(su[i]);
  }
  k.r_minus_r = rr;
  k.a = a;
  k.a_sq = a * a;
  k.f = f;
  k.f_sq = f * f;
  k.half = lift<S>(Interval(0.5));
  return k;
}

// One leg in its own frame: the radial, tangential and vertical parts of
// d_i, and the pieces of the closed-form inverse kinematics.
template <class S>
struct Leg {
  S x, y, z, rho_sq, q, clearance, s;
};

template <class S>
Leg<S> leg(const Constants<S>& k, int i, const Vec3<S>& p) {
  Leg<S> l;
  const S dx = p[0] + k.r_minus_r * k.cu[i];
  const S dy = p[1] + k.r_minus_r * k.su[i];
  l.x = k.cu[i] * dx + k.su[i] * dy;
  l.y = k.cu[i] * dy - k.su[i] * dx;
  l.z = p[2];
  l.rho_sq = sqr_of(l.x) + sqr_of(l.z);
  l.q = (l.rho_sq + sqr_of(l.y) + k.a_sq - k.f_sq) * k.half;
  // B_ii^2 = a^2 rho^2 - Q^2: >= 0 iff the leg reaches p. Over a box that
  // straddles the reachable set the Interval sqrt keeps the part where it
  // is defined, as for the linear machines' eta.
  l.clearance = k.a_sq * l.rho_sq - sqr_of(l.q);
  l.s = model_sqrt(l.clearance);
  return l;
}

// The vertical component of the forearm u_i = c_i - e_i: d_i's minus the
// arm's, -a sin theta = (s x + Q z) / rho^2.
template <class S>
S forearm_z(const Leg<S>& l) {
  return l.z - (l.s * l.x + l.q * l.z) / l.rho_sq;
}

// The model (model_adapter.hpp): equations written once over the scalar.
class Delta {
 public:
  explicit Delta(const DeltaSpec& spec) : name_(spec.name) {
    const Interval* lengths[4] = {&spec.base_radius, &spec.platform_radius, &spec.arm_length,
                                  &spec.forearm_length};
    const char* names[4] = {"base_radius", "platform_radius", "arm_length", "forearm_length"};
    for (int n = 0; n < 4; ++n) {
      if (!certainly_positive(*lengths[n]) || !is_bounded(*lengths[n])) {
        throw std::invalid_argument(std::string(names[n]) + " must be a finite number > 0");
      }
    }
    const Interval half_sqrt3 = sqrt(Interval(3.0)) / Interval(2.0);
    const std::array<Interval, 3> cu{Interval(1.0), Interval(-0.5), Interval(-0.5)};
    const std::array<Interval, 3> su{Interval(0.0), half_sqrt3, -half_sqrt3};
    const Interval rr = spec.platform_radius - spec.base_radius;
    std::apply([&](auto&... k) { (fill(k, cu, su, rr, spec), ...); }, constants_);
    f_sq_ = sqr(spec.forearm_length);
    set_family({rr, spec.arm_length, spec.forearm_length});
    // Leg i reaches only points with |d_i| <= a + f: the intersection of
    // three balls about (R - r) u_i, boxed.
    const Interval reach = spec.arm_length + spec.forearm_length;
    const double big = reach.sup();
    bounds_ = {Interval(-big, big), Interval(-big, big), Interval(-big, big)};
    for (int i = 0; i < 3; ++i) {
      const Interval cx = -rr * cu[i], cy = -rr * su[i];
      bounds_[0] = intersect(bounds_[0], Interval((cx - reach).inf(), (cx + reach).sup()));
      bounds_[1] = intersect(bounds_[1], Interval((cy - reach).inf(), (cy + reach).sup()));
    }
  }

  std::string name() const { return name_; }
  int dimension() const { return 3; }
  Box workspace_bounds() const { return bounds_; }
  std::array<Interval, 3> length_squared() const { return {f_sq_, f_sq_, f_sq_}; }

  template <class S>
  LegGram<S> legs(const Vec3<S>& p) const {
    return eval(std::get<Constants<S>>(constants_), p);
  }

  // The legs in the design parameters theta = (r - R, a, f): R and r enter
  // only through r - R. For a family wider than a literal's enclosure
  // (model_adapter.hpp, mechanism.hpp); each needs every clearance
  // a^2 rho^2 - Q^2 certainly positive, so that s = sqrt of it, and rho^2,
  // by which the legs divide, are positive and the legs smooth in theta.
  std::optional<ParameterSlopes> parameter_slopes(const Vec3<Interval>& p) const {
    if (!family_) return std::nullopt;
    ParameterSlopes s;
    s.legs = eval(family_->slopes, Vec3<DualI>{DualI(p[0]), DualI(p[1]), DualI(p[2])});
    if (!reaches(s.legs)) return std::nullopt;
    s.center_legs = eval(family_->center, p);
    for (int i = 0; i < 3; ++i) {
      s.length_sq[i] = family_->slopes.f_sq;
      s.center_length_sq[i] = family_->center.f_sq;
    }
    s.deviation = family_->deviation;
    return s;
  }
  std::optional<ParameterTaylor> parameter_taylor(const Vec3<Interval>& p) const {
    if (!family_) return std::nullopt;
    ParameterTaylor t;
    t.over_family = eval(family_->taylor, Vec3<DualDI>{lift<DualDI>(p[0]), lift<DualDI>(p[1]), lift<DualDI>(p[2])});
    if (!reaches(t.over_family)) return std::nullopt;
    t.at_center = eval(family_->center_slopes, Vec3<DualI>{DualI(p[0]), DualI(p[1]), DualI(p[2])});
    for (int i = 0; i < 3; ++i) {
      t.length_sq[i] = family_->taylor.f_sq;
      t.center_length_sq[i] = family_->center_slopes.f_sq;
    }
    t.deviation = family_->deviation;
    return t;
  }
  std::optional<ParameterGradientSlopes> parameter_gradient_slopes(const Box& box) const {
    if (!family_) return std::nullopt;
    ParameterGradientSlopes s;
    const auto [p, pc] = box_variables(box);
    s.legs = eval(family_->box_slopes, p);
    if (!reaches(s.legs)) return std::nullopt;
    s.center_legs = eval(family_->center_box, pc);
    for (int i = 0; i < 3; ++i) {
      s.length_sq[i] = family_->slopes.f_sq;
      s.center_length_sq[i] = family_->center.f_sq;
    }
    s.deviation = family_->deviation;
    return s;
  }
  template <class S>
  Vec3<S> joints(const Vec3<S>& p) const {
    return half_angles(std::get<Constants<S>>(constants_), p);
  }
  // The ball joints' cone angle gamma_i at the platform: between the
  // forearm e_i - c_i and the platform normal +z (the platform stays
  // horizontal), cos gamma_i = (e_i - c_i) . z / f = -u_i[2] / f.
  template <class S>
  Vec3<S> passive_cosines(const Vec3<S>& p) const {
    const Constants<S>& k = std::get<Constants<S>>(constants_);
    Vec3<S> c;
    for (int i = 0; i < 3; ++i) {
      const Leg<S> l = leg(k, i, p);
      c[i] = -forearm_z(l) / k.f;
    }
    return c;
  }

 private:
  template <class S>
  static void fill(Constants<S>& k, const std::array<Interval, 3>& cu, const std::array<Interval, 3>& su,
                   const Interval& rr, const DeltaSpec& spec) {
    for (int i = 0; i < 3; ++i) {
      k.cu[i] = model_constant<S>(cu[i]);
      k.su[i] = model_constant<S>(su[i]);
    }
    k.r_minus_r = model_constant<S>(rr);
    k.a = model_constant<S>(spec.arm_length);
    k.a_sq = model_constant<S>(sqr(spec.arm_length));
    k.f = model_constant<S>(spec.forearm_length);
    k.f_sq = model_constant<S>(sqr(spec.forearm_length));
    k.half = model_constant<S>(Interval(0.5));
  }

  // sigma = -1, the elbow-out mode: e_i - b_i has radial part
  // a cos theta = (Q x - s z) / rho^2 and vertical part -a sin theta =
  // (s x + Q z) / rho^2.
  template <class S>
  static LegGram<S> eval(const Constants<S>& k, const Vec3<S>& p) {
    LegGram<S> g;
    std::array<Vec3<S>, 3> u;
    for (int i = 0; i < 3; ++i) {
      const Leg<S> l = leg(k, i, p);
      g.clearance[i] = l.clearance;
      const S radial = l.x - (l.q * l.x - l.s * l.z) / l.rho_sq;
      const S vertical = forearm_z(l);
      // u_i = c_i - e_i = d_i - (e_i - b_i), back in the world frame
      u[i] = {radial * k.cu[i] - l.y * k.su[i], radial * k.su[i] + l.y * k.cu[i], vertical};
    }
    const auto dot = [](const Vec3<S>& a, const Vec3<S>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    g.gram = {dot(u[0], u[1]), dot(u[0], u[2]), dot(u[1], u[2])};
    return g;
  }

  // t_i = tan(theta_i / 2) = a sin theta / (a + a cos theta).
  template <class S>
  static Vec3<S> half_angles(const Constants<S>& k, const Vec3<S>& p) {
    Vec3<S> t;
    for (int i = 0; i < 3; ++i) {
      const Leg<S> l = leg(k, i, p);
      const S a_cos = (l.q * l.x - l.s * l.z) / l.rho_sq;
      const S a_sin = -(l.s * l.x + l.q * l.z) / l.rho_sq;
      t[i] = a_sin / (k.a + a_cos);
    }
    return t;
  }

  // Every leg certainly reaches: the clearance's value part positive.
  static bool certainly_reaches(const Interval& c) { return certainly_positive(c); }
  template <class T, int N>
  static bool certainly_reaches(const Dual<T, N>& c) { return certainly_reaches(c.v); }
  template <class S>
  static bool reaches(const LegGram<S>& g) {
    for (const S& c : g.clearance) {
      if (!certainly_reaches(c)) return false;
    }
    return true;
  }

  // Only for a family wider than a literal's enclosure: a single machine's
  // natural enclosure is already a few ulps wide.
  void set_family(const std::array<Interval, 3>& theta) {
    bool wide = false;
    for (const Interval& x : theta) wide = wide || width(x) > 1e-12 * std::max(1.0, mag(x));
    if (!wide) return;
    Family f;
    std::array<DualI, 3> over, at_center;
    std::array<DualDI, 3> second;
    std::array<Interval, 3> center;
    for (int j = 0; j < 3; ++j) {
      const double c = mid(theta[j]);
      center[j] = Interval(c);
      f.deviation[j] = theta[j] - center[j];
      over[j] = DualI::variable(theta[j], j);
      at_center[j] = DualI::variable(center[j], j);
      second[j] = DualDI(over[j]);
      second[j].d[j] = DualI(Interval(1.0));
    }
    f.slopes = constants_of(over[0], over[1], over[2]);
    f.center = constants_of(center[0], center[1], center[2]);
    f.taylor = constants_of(second[0], second[1], second[2]);
    f.center_slopes = constants_of(at_center[0], at_center[1], at_center[2]);
    f.box_slopes = constants_of(DualDI(over[0]), DualDI(over[1]), DualDI(over[2]));
    f.center_box = constants_of(DualI(center[0]), DualI(center[1]), DualI(center[2]));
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
  Interval f_sq_;
  Box bounds_{};
};

}  // namespace

std::unique_ptr<Mechanism> make_delta(const DeltaSpec& spec) { return std::make_unique<ModelAdapter<Delta>>(spec); }

Machine make_machine(const DeltaSpec& spec) {
  Machine m;
  m.mechanism = make_delta(spec);
  m.description.actuation = Actuation::Revolute;
  m.description.below_base = true;
  return m;
}

}  // namespace dexcube
