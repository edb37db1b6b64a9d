#include "dexcube/models/delta.hpp"

#include <array>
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
