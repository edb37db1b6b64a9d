#include "dexcube/models/linear_pkm.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dexcube/model_adapter.hpp"

namespace dexcube {
namespace {

// Constants of one leg, held at each scalar type the solver evaluates with.
template <class S>
struct LegConstants {
  Vec3<S> e;       // actuator direction
  Vec3<S> f1, f2;  // orthonormal complement of e
  Vec3<S> offset;  // o_i - a0_i
  S length_sq;     // L_i^2
  int branch = 1;
};

template <class S>
S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// A coordinate axis k with sign, if v is exactly one.
int exact_axis(const Vec3<Interval>& v) {
  for (int k = 0; k < 3; ++k) {
    const bool unit = is_thin(v[k]) && std::fabs(v[k].inf()) == 1.0;
    const bool others_zero = is_thin(v[(k + 1) % 3]) && v[(k + 1) % 3].inf() == 0.0 &&
                             is_thin(v[(k + 2) % 3]) && v[(k + 2) % 3].inf() == 0.0;
    if (unit && others_zero) return k;
  }
  return -1;
}

Vec3<Interval> cross(const Vec3<Interval>& a, const Vec3<Interval>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The scalar types the model is instantiated for, and how a constant
// enclosed as an Interval becomes one of them.
template <class S>
S constant(const Interval& x) {
  return model_constant<S>(x);
}

template <class S>
Vec3<S> constant(const Vec3<Interval>& v) {
  return {constant<S>(v[0]), constant<S>(v[1]), constant<S>(v[2])};
}

template <class S>
S sqrt_of(const S& x) {
  return model_sqrt(x);
}

// The model (model_adapter.hpp): equations written once over the scalar,
// with fast paths chosen by type for axis-aligned actuators.
class LinearPkm {
 public:
  explicit LinearPkm(const PkmSpec& spec) : name_(spec.name) {
    for (int i = 0; i < 3; ++i) {
      const LegSpec& leg = spec.legs[i];
      const std::string where = "leg " + std::to_string(i + 1) + ": ";
      if (!certainly_positive(leg.length) || !is_bounded(leg.length)) {
        throw std::invalid_argument(where + "length must be a finite number > 0");
      }
      if (leg.branch != 1 && leg.branch != -1) {
        throw std::invalid_argument(where + "branch must be +1 or -1");
      }
      const Interval norm_sq = sqr(leg.direction[0]) + sqr(leg.direction[1]) + sqr(leg.direction[2]);
      if (!contains(norm_sq, 1.0) && !(std::fabs(mid(norm_sq) - 1.0) < 1e-12)) {
        throw std::invalid_argument(where + "direction must be a unit vector");
      }
      Vec3<Interval> f1, f2;
      const int k = exact_axis(leg.direction);
      axis_[i] = k;
      if (k >= 0) axis_sign_[i] = leg.direction[k].inf() > 0.0 ? 1 : -1;
      if (k >= 0) {
        f1 = {Interval(0.0), Interval(0.0), Interval(0.0)};
        f2 = f1;
        f1[(k + 1) % 3] = Interval(1.0);
        f2[(k + 2) % 3] = Interval(1.0);
      } else {
        // Complement through the axis least aligned with e, in intervals, so
        // that the exact complement lies in the enclosure.
        int least = 0;
        for (int j = 1; j < 3; ++j) {
          if (mag(leg.direction[j]) < mag(leg.direction[least])) least = j;
        }
        Vec3<Interval> ek{Interval(0.0), Interval(0.0), Interval(0.0)};
        ek[least] = Interval(1.0);
        const Vec3<Interval> c = cross(leg.direction, ek);
        const Interval n = sqrt(sqr(c[0]) + sqr(c[1]) + sqr(c[2]));
        f1 = {c[0] / n, c[1] / n, c[2] / n};
        f2 = cross(leg.direction, f1);
      }
      set_leg(i, leg, f1, f2);
    }
    classify();
    set_parameters(spec.parameters);
  }

  std::string name() const { return name_; }
  int dimension() const { return dimension_; }
  Box workspace_bounds() const { return bounds_; }
  std::array<Interval, 3> length_squared() const {
    return {ci_[0].length_sq, ci_[1].length_sq, ci_[2].length_sq};
  }

  template <class S>
  LegGram<S> legs(const Vec3<S>& p) const {
    if constexpr (std::is_same_v<S, DualI> || std::is_same_v<S, DualB>) {
      // Gradients with coordinate seeding over axis-aligned legs: the sparse form.
      if (all_axes_ && seeded_by_coordinates(p)) return eval_axes_gradient(constants<typename DualScalar<S>::type>(), p);
      return eval(constants<S>(), p);
    } else if constexpr (std::is_same_v<S, double> || std::is_same_v<S, Ball>) {
      return all_axes_ ? eval_axes(constants<S>(), p) : eval(constants<S>(), p);
    } else {
      return eval(constants<S>(), p);
    }
  }
  template <class S>
  Vec3<S> joints(const Vec3<S>& p) const {
    return rho(constants<S>(), p);
  }
  // The angle beta_i between leg i and its actuator axis, oriented by the
  // branch (branch_i e_i): cos beta_i = |eta_i| / L_i = sqrt(clearance_i /
  // L_i^2), in [0, 1].
  template <class S>
  Vec3<S> passive_cosines(const Vec3<S>& p) const {
    const LegGram<S> g = eval(constants<S>(), p);
    const auto& legs = constants<S>();
    Vec3<S> c;
    for (int i = 0; i < 3; ++i) c[i] = sqrt_of(g.clearance[i] / legs[i].length_sq);
    return c;
  }

  // The legs at p over the family, differentiated in the parameters, and at
  // the family's centre machine (mechanism.hpp).
  std::optional<ParameterSlopes> parameter_slopes(const Vec3<Interval>& p) const {
    if (!family_) return std::nullopt;
    ParameterSlopes s;
    s.legs = eval(family_->slopes, Vec3<DualI>{DualI(p[0]), DualI(p[1]), DualI(p[2])});
    for (int i = 0; i < 3; ++i) {
      // the legs are smooth in theta only where eta_i = sqrt(clearance) > 0
      if (!certainly_positive(s.legs.clearance[i].v)) return std::nullopt;
      s.length_sq[i] = family_->slopes[i].length_sq;
      s.center_length_sq[i] = family_->center[i].length_sq;
    }
    s.center_legs = eval(family_->center, p);
    s.deviation = family_->deviation;
    return s;
  }

  // The legs at p over the family with first and second derivatives in
  // theta, and the centre machine's with first derivatives.
  std::optional<ParameterTaylor> parameter_taylor(const Vec3<Interval>& p) const {
    if (!family_) return std::nullopt;
    ParameterTaylor t;
    t.over_family = eval(family_->taylor, Vec3<DualDI>{DualDI(DualI(p[0])), DualDI(DualI(p[1])), DualDI(DualI(p[2]))});
    for (int i = 0; i < 3; ++i) {
      if (!certainly_positive(t.over_family.clearance[i].v.v)) return std::nullopt;
      t.length_sq[i] = family_->taylor[i].length_sq;
      t.center_length_sq[i] = family_->center_slopes[i].length_sq;
    }
    t.at_center = eval(family_->center_slopes, Vec3<DualI>{DualI(p[0]), DualI(p[1]), DualI(p[2])});
    t.deviation = family_->deviation;
    return t;
  }

  // The legs over a box and the family, differentiated in p and, inside
  // that, in the parameters; and the centre machine's over the box.
  std::optional<ParameterGradientSlopes> parameter_gradient_slopes(const Box& box) const {
    if (!family_) return std::nullopt;
    ParameterGradientSlopes s;
    const auto [p, pc] = box_variables(box);
    s.legs = eval(family_->box_slopes, p);
    for (int i = 0; i < 3; ++i) {
      // smooth in p and theta only where eta_i = sqrt(clearance) > 0
      if (!certainly_positive(s.legs.clearance[i].v.v)) return std::nullopt;
      s.length_sq[i] = family_->slopes[i].length_sq;
      s.center_length_sq[i] = family_->center[i].length_sq;
    }
    s.center_legs = eval(family_->center_box, pc);
    s.deviation = family_->deviation;
    return s;
  }

 private:
  template <class S>
  static void fill(LegConstants<S>& c, const LegSpec& leg, const Vec3<Interval>& f1,
                   const Vec3<Interval>& f2) {
    c.e = constant<S>(leg.direction);
    c.f1 = constant<S>(f1);
    c.f2 = constant<S>(f2);
    c.offset = constant<S>(leg.offset);
    c.length_sq = constant<S>(sqr(leg.length));
    c.branch = leg.branch;
  }

  void set_leg(int i, const LegSpec& leg, const Vec3<Interval>& f1, const Vec3<Interval>& f2) {
    fill(cd_[i], leg, f1, f2);
    fill(ci_[i], leg, f1, f2);
    fill(cdd_[i], leg, f1, f2);
    fill(cdi_[i], leg, f1, f2);
    fill(cb_[i], leg, f1, f2);
    fill(cdb_[i], leg, f1, f2);
    legs_[i] = leg;
  }

  // Perpendicular components of q_i = p + offset_i in the basis (f1, f2).
  // For an axis-aligned actuator these are plain coordinates, with no
  // cancellation in interval arithmetic.
  template <class S>
  static std::array<S, 2> perp(const LegConstants<S>& c, const Vec3<S>& q, int axis) {
    if (axis >= 0) return {q[(axis + 1) % 3], q[(axis + 2) % 3]};
    return {dot(c.f1, q), dot(c.f2, q)};
  }

  template <class S>
  LegGram<S> eval(const std::array<LegConstants<S>, 3>& legs, const Vec3<S>& p) const {
    LegGram<S> g;
    std::array<Vec3<S>, 3> u;
    for (int i = 0; i < 3; ++i) {
      const LegConstants<S>& c = legs[i];
      const Vec3<S> q{p[0] + c.offset[0], p[1] + c.offset[1], p[2] + c.offset[2]};
      const auto [s1, s2] = perp(c, q, axis_[i]);
      g.clearance[i] = c.length_sq - (sqr_of(s1) + sqr_of(s2));
      // eta_i = branch sqrt(L^2 - |q perp|^2); over a box straddling the
      // cylinder the Interval sqrt keeps the part where it is defined.
      S eta = sqrt_of(g.clearance[i]);
      if (c.branch < 0) eta = -eta;
      // u_i = q_i perp + eta_i e_i  (paper eq. (2): u_i = b_i - a_i)
      const int axis = axis_[i];
      if (axis >= 0) {
        u[i][axis] = c.e[axis_[i]] * eta;
        u[i][(axis + 1) % 3] = s1;
        u[i][(axis + 2) % 3] = s2;
      } else {
        for (int k = 0; k < 3; ++k) u[i][k] = s1 * c.f1[k] + s2 * c.f2[k] + eta * c.e[k];
      }
    }
    g.gram = {dot(u[0], u[1]), dot(u[0], u[2]), dot(u[1], u[2])};
    return g;
  }

  template <class S>
  Vec3<S> rho(const std::array<LegConstants<S>, 3>& legs, const Vec3<S>& p) const {
    Vec3<S> r;
    for (int i = 0; i < 3; ++i) {
      const LegConstants<S>& c = legs[i];
      const Vec3<S> q{p[0] + c.offset[0], p[1] + c.offset[1], p[2] + c.offset[2]};
      const auto [s1, s2] = perp(c, q, axis_[i]);
      S eta = sqrt_of(c.length_sq - (sqr_of(s1) + sqr_of(s2)));
      if (c.branch < 0) eta = -eta;
      // rho_i = q_i . e_i - eta_i
      r[i] = (axis_[i] >= 0 ? (c.e[axis_[i]] * q[axis_[i]]) : dot(c.e, q)) - eta;
    }
    return r;
  }

  // The usual seeding p_k = variable k (what the certifier passes).
  static bool is_exactly(const Interval& x, double v) { return is_thin(x) && x.inf() == v; }
  static bool is_exactly(const Ball& x, double v) { return x.rad() == 0.0 && x.mid() == v; }
  template <class S>
  static bool seeded_by_coordinates(const Vec3<Dual<S, 3>>& p) {
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 3; ++j) {
        if (!is_exactly(p[k].d[j], j == k ? 1.0 : 0.0)) return false;
      }
    }
    return true;
  }

  // eval for axis-aligned actuators (e_i = +-x_a): u_i's other components
  // are plain coordinates and u_i[a] = +-eta_i, written out for the point
  // evaluations the certifier does most (double forecasts, ball centres).
  template <class S>
  LegGram<S> eval_axes(const std::array<LegConstants<S>, 3>& legs, const Vec3<S>& p) const {
    LegGram<S> g;
    std::array<Vec3<S>, 3> u;
    for (int i = 0; i < 3; ++i) {
      const LegConstants<S>& c = legs[i];
      const int a = axis_[i], k1 = (a + 1) % 3, k2 = (a + 2) % 3;
      const S s1 = p[k1] + c.offset[k1];
      const S s2 = p[k2] + c.offset[k2];
      g.clearance[i] = c.length_sq - (sqr_of(s1) + sqr_of(s2));
      const S eta = sqrt_of(g.clearance[i]);
      // e_a eta with e_a = +-1 exactly (exact_axis), times the branch sign
      u[i][a] = (axis_sign_[i] * c.branch > 0) ? eta : -eta;
      u[i][k1] = s1;
      u[i][k2] = s2;
    }
    g.gram = {dot(u[0], u[1]), dot(u[0], u[2]), dot(u[1], u[2])};
    return g;
  }

  // eval<Dual<S, 3>> for axis-aligned actuators with coordinate seeding,
  // with the sparsity written out: u_i's components other than its axis are
  // plain coordinates (gradient a unit vector), and grad eta_i =
  // -q_i perp / eta_i. The same enclosures as the dense dual arithmetic, in
  // a fifth of the work. S is Interval or Ball.
  template <class S>
  LegGram<Dual<S, 3>> eval_axes_gradient(const std::array<LegConstants<S>, 3>& legs,
                                         const Vec3<Dual<S, 3>>& p) const {
    LegGram<Dual<S, 3>> g;
    std::array<Vec3<S>, 3> u;       // u_i
    std::array<Vec3<S>, 3> grad_e;  // grad of u_i[axis_i] (zero on the axis)
    for (int i = 0; i < 3; ++i) {
      const LegConstants<S>& c = legs[i];
      const int a = axis_[i], k1 = (a + 1) % 3, k2 = (a + 2) % 3;
      const S s1 = p[k1].v + c.offset[k1];
      const S s2 = p[k2].v + c.offset[k2];
      Dual<S, 3>& cl = g.clearance[i];
      cl.v = c.length_sq - (sqr(s1) + sqr(s2));
      cl.d[a] = S(0.0);
      cl.d[k1] = -(s1 + s1);
      cl.d[k2] = -(s2 + s2);
      S eta = sqrt(cl.v);
      if (c.branch < 0) eta = -eta;
      const S ea = c.e[a];  // +-1
      u[i][a] = ea * eta;
      u[i][k1] = s1;
      u[i][k2] = s2;
      // grad (e_a eta) = e_a grad c / (2 eta) = -e_a q_perp / eta
      grad_e[i][a] = S(0.0);
      grad_e[i][k1] = -(ea * s1) / eta;
      grad_e[i][k2] = -(ea * s2) / eta;
    }
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (int n = 0; n < 3; ++n) {
      const int i = pairs[n][0], j = pairs[n][1];
      Dual<S, 3>& gij = g.gram[n];
      gij.v = u[i][0] * u[j][0] + u[i][1] * u[j][1] + u[i][2] * u[j][2];
      // grad (u_i . u_j) = J_i^T u_j + J_j^T u_i, J_i = d u_i / d p
      for (int k = 0; k < 3; ++k) {
        gij.d[k] = u[j][axis_[i]] * grad_e[i][k] + u[i][axis_[j]] * grad_e[j][k];
        if (k != axis_[i]) gij.d[k] = gij.d[k] + u[j][k];
        if (k != axis_[j]) gij.d[k] = gij.d[k] + u[i][k];
      }
    }
    return g;
  }

  template <class S>
  const std::array<LegConstants<S>, 3>& constants() const {
    if constexpr (std::is_same_v<S, double>) return cd_;
    else if constexpr (std::is_same_v<S, Interval>) return ci_;
    else if constexpr (std::is_same_v<S, DualD>) return cdd_;
    else if constexpr (std::is_same_v<S, DualI>) return cdi_;
    else if constexpr (std::is_same_v<S, Ball>) return cb_;
    else return cdb_;
  }

  // The constants differentiated in the parameters (the leg enclosures as
  // values), and those of the machine at the box's midpoint theta_c. Only
  // for a family wider than a literal's enclosure: on a single machine the
  // natural enclosure is already a few ulps wide.
  void set_parameters(const PkmParameters& par) {
    if (par.count < 1 || par.count > 3) return;
    bool wide = false;
    for (int j = 0; j < par.count; ++j) {
      if (!is_bounded(par.box[j]) || is_empty(par.box[j])) return;
      wide = wide || width(par.box[j]) > 1e-12 * std::max(1.0, mag(par.box[j]));
    }
    if (!wide) return;
    Family f;
    std::array<double, 3> center{};
    for (int j = 0; j < par.count; ++j) {
      center[j] = mid(par.box[j]);
      f.deviation[j] = par.box[j] - Interval(center[j]);
    }
    for (int i = 0; i < 3; ++i) {
      // theta -> (offset, length) is linear: offset = sum_j theta_j slope_j
      DualI length(legs_[i].length);
      Interval length_c(0.0);
      Vec3<DualI> offset{DualI(legs_[i].offset[0]), DualI(legs_[i].offset[1]), DualI(legs_[i].offset[2])};
      Vec3<Interval> offset_c{Interval(0.0), Interval(0.0), Interval(0.0)};
      for (int j = 0; j < par.count; ++j) {
        length.d[j] = par.length_slope[i][j];
        length_c += Interval(center[j]) * par.length_slope[i][j];
        for (int k = 0; k < 3; ++k) {
          offset[k].d[j] = par.offset_slope[i][j][k];
          offset_c[k] += Interval(center[j]) * par.offset_slope[i][j][k];
        }
      }
      // The legs must be the ones the parameters describe (a spec whose legs
      // were edited afterwards keeps the natural enclosure): each enclosure
      // within the one the slopes give over the box.
      Interval length_box(0.0);
      Vec3<Interval> offset_box{Interval(0.0), Interval(0.0), Interval(0.0)};
      for (int j = 0; j < par.count; ++j) {
        length_box += par.box[j] * par.length_slope[i][j];
        for (int k = 0; k < 3; ++k) offset_box[k] += par.box[j] * par.offset_slope[i][j][k];
      }
      if (!is_subset(legs_[i].length, length_box)) return;
      for (int k = 0; k < 3; ++k) {
        if (!is_subset(legs_[i].offset[k], offset_box[k])) return;
      }
      LegConstants<DualI>& d = f.slopes[i];
      d = cdi_[i];
      d.offset = offset;
      d.length_sq = sqr(length);
      // theta as a dual over a dual (second derivatives: Taylor), and at theta_c
      DualDI length2(length);
      DualI length_cd(length_c);
      Vec3<DualDI> offset2;
      Vec3<DualI> offset_cd;
      for (int k = 0; k < 3; ++k) {
        offset2[k] = DualDI(offset[k]);
        offset_cd[k] = DualI(offset_c[k]);
      }
      for (int j = 0; j < par.count; ++j) {
        length2.d[j] = DualI(par.length_slope[i][j]);
        length_cd.d[j] = par.length_slope[i][j];
        for (int k = 0; k < 3; ++k) {
          offset2[k].d[j] = DualI(par.offset_slope[i][j][k]);
          offset_cd[k].d[j] = par.offset_slope[i][j][k];
        }
      }
      LegConstants<DualDI>& t = f.taylor[i];
      t = lifted<DualDI>(d);
      t.offset = offset2;
      t.length_sq = sqr(length2);
      LegConstants<DualI>& cs = f.center_slopes[i];
      cs = cdi_[i];
      cs.offset = offset_cd;
      cs.length_sq = sqr(length_cd);
      LegConstants<Interval>& c = f.center[i];
      c = ci_[i];
      c.offset = offset_c;
      c.length_sq = sqr(length_c);
    }
    for (int i = 0; i < 3; ++i) {
      f.box_slopes[i] = lifted<DualDI>(f.slopes[i]);
      f.center_box[i] = lifted<DualI>(f.center[i]);
    }
    family_ = f;
  }

  // Planar when all actuators are along z (the criterion then ignores z);
  // bounds from the axis-aligned cylinders, else from their radii.
  void classify() {
    const bool all_z = axis_[0] == 2 && axis_[1] == 2 && axis_[2] == 2;
    bool parallel = true;
    for (int i = 1; i < 3; ++i) {
      const Interval d = abs(ci_[i].e[0] * ci_[0].e[0] + ci_[i].e[1] * ci_[0].e[1] +
                             ci_[i].e[2] * ci_[0].e[2]);
      if (!(d.inf() >= 1.0)) parallel = false;
    }
    if (parallel && !all_z) {
      throw std::invalid_argument("parallel actuators must all be along z (planar analysis in x-y)");
    }
    dimension_ = all_z ? 2 : 3;
    all_axes_ = axis_[0] >= 0 && axis_[1] >= 0 && axis_[2] >= 0;
    const double inf = rounding::kInf;
    Box b{Interval(-inf, inf), Interval(-inf, inf), Interval(-inf, inf)};
    double reach = 0.0;
    for (int i = 0; i < 3; ++i) {
      const Interval L = sqrt(ci_[i].length_sq);
      reach = std::max(reach, L.sup() + mag(ci_[i].offset[0]) + mag(ci_[i].offset[1]) +
                                  mag(ci_[i].offset[2]));
      if (axis_[i] < 0) continue;
      // cylinder i bounds the two coordinates other than its axis:
      // |q_k| <= L, q = p + offset
      for (int k = 0; k < 3; ++k) {
        if (k == axis_[i]) continue;
        const Interval range = Interval(-L.sup(), L.sup()) - ci_[i].offset[k];
        b[k] = intersect(b[k], range);
      }
    }
    for (int i = 0; i < 3; ++i) {
      if (!is_bounded(ci_[i].length_sq)) {
        throw std::invalid_argument("leg " + std::to_string(i + 1) +
                                    ": length too large (its square overflows a double)");
      }
    }
    if (dimension_ == 3) b = intersect(b, dual_basis_bounds());
    for (int k = 0; k < 3; ++k) {
      if (is_bounded(b[k]) || dimension_ == 2) continue;
      throw std::invalid_argument("the three cylinders do not bound coordinate " + std::string(1, "xyz"[k]) +
                                  ": the rails are too close to coplanar to enclose the workspace");
    }
    (void)reach;
    if (dimension_ == 2) b[2] = Interval(0.0);
    bounds_ = b;
  }

  // A box that provably holds the intersection of the cylinders, whatever
  // the rails' directions. For any vector f perpendicular to e_i, a point p
  // of cylinder i has |f . (p + offset_i)| <= |f| L_i. Take a basis b_m
  // (the three directions, or two of them and their cross product) and its
  // dual basis f_m (f_m . b_n = delta_mn): each f_m is perpendicular to the
  // directions among the b_n, n != m, so its range over the workspace is
  // bounded by those cylinders, and coordinate k is p_k = sum_m (b_m)_k
  // (f_m . p). Every step is interval arithmetic on the enclosed
  // directions, so the box encloses the workspace of the true machine; the
  // bases are intersected. For the Orthoglide this is the axis-aligned
  // bound |p_k + offset_i,k| <= L_i exactly.
  Box dual_basis_bounds() const {
    const double inf = rounding::kInf;
    Box out{Interval(-inf, inf), Interval(-inf, inf), Interval(-inf, inf)};
    struct Basis {
      std::array<Vec3<Interval>, 3> b;
      // the legs whose direction b_m is (-1 for the cross product)
      std::array<int, 3> leg;
    };
    std::vector<Basis> bases;
    bases.push_back({{ci_[0].e, ci_[1].e, ci_[2].e}, {0, 1, 2}});
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) bases.push_back({{ci_[i].e, ci_[j].e, cross(ci_[i].e, ci_[j].e)}, {i, j, -1}});
    }
    for (const Basis& basis : bases) {
      const auto& b = basis.b;
      // Rows of the inverse of the matrix with columns b_m are the f_m.
      const Vec3<Interval> c0 = cross(b[1], b[2]), c1 = cross(b[2], b[0]), c2 = cross(b[0], b[1]);
      const Interval det = dot(b[0], c0);
      if (!(det.inf() > 0.0 || det.sup() < 0.0)) continue;  // not certainly a basis
      const std::array<Vec3<Interval>, 3> f{{{c0[0] / det, c0[1] / det, c0[2] / det},
                                             {c1[0] / det, c1[1] / det, c1[2] / det},
                                             {c2[0] / det, c2[1] / det, c2[2] / det}}};
      std::array<Interval, 3> range{Interval(-inf, inf), Interval(-inf, inf), Interval(-inf, inf)};
      for (int m = 0; m < 3; ++m) {
        const Interval norm = sqrt(dot(f[m], f[m]));
        for (int n = 0; n < 3; ++n) {
          const int leg = basis.leg[static_cast<std::size_t>(n)];
          if (n == m || leg < 0) continue;  // f_m is perpendicular to b_n, n != m
          const Interval L = sqrt(ci_[leg].length_sq);
          const Interval reach = Interval(norm.sup()) * Interval(L.sup());
          const Interval r = Interval(-reach.sup(), reach.sup()) - dot(f[m], ci_[leg].offset);
          range[m] = intersect(range[m], r);
        }
      }
      for (int k = 0; k < 3; ++k) {
        const Interval coordinate = b[0][k] * range[0] + b[1][k] * range[1] + b[2][k] * range[2];
        out[k] = intersect(out[k], coordinate);
      }
    }
    return out;
  }

  // Constants as constants of a dual number over their own type (no
  // derivative in p).
  template <class D, class S>
  static LegConstants<D> lifted(const LegConstants<S>& c) {
    LegConstants<D> d;
    for (int k = 0; k < 3; ++k) {
      d.e[k] = D(c.e[k]);
      d.f1[k] = D(c.f1[k]);
      d.f2[k] = D(c.f2[k]);
      d.offset[k] = D(c.offset[k]);
    }
    d.length_sq = D(c.length_sq);
    d.branch = c.branch;
    return d;
  }

  struct Family {
    std::array<LegConstants<DualI>, 3> slopes;   // derivatives in theta
    std::array<LegConstants<Interval>, 3> center;  // the machine theta_c
    std::array<LegConstants<DualDI>, 3> taylor;        // theta with second derivatives
    std::array<LegConstants<DualI>, 3> center_slopes;  // theta_c with first derivatives
    std::array<LegConstants<DualDI>, 3> box_slopes;  // slopes, for duals in p over them
    std::array<LegConstants<DualI>, 3> center_box;   // centre, for duals in p
    std::array<Interval, 3> deviation{Interval(0.0), Interval(0.0), Interval(0.0)};
  };
  std::optional<Family> family_;

  std::string name_;
  std::array<LegSpec, 3> legs_;
  std::array<int, 3> axis_{-1, -1, -1};
  std::array<int, 3> axis_sign_{1, 1, 1};  // the sign of e_i[axis_i]
  int dimension_ = 3;
  bool all_axes_ = false;
  Box bounds_{};
  std::array<LegConstants<double>, 3> cd_;
  std::array<LegConstants<Interval>, 3> ci_;
  std::array<LegConstants<DualD>, 3> cdd_;
  std::array<LegConstants<DualI>, 3> cdi_;
  std::array<LegConstants<Ball>, 3> cb_;
  std::array<LegConstants<DualB>, 3> cdb_;
};

Vec3<Interval> thin_vec(double x, double y, double z) { return {Interval(x), Interval(y), Interval(z)}; }

}  // namespace

PkmSpec orthoglide_spec(const Interval& leg_length) {
  PkmSpec spec;
  spec.name = "orthoglide";
  for (int i = 0; i < 3; ++i) {
    Vec3<Interval> e = thin_vec(0, 0, 0);
    e[i] = Interval(1.0);
    // Actuator i along axis i through the origin; the platform point is the
    // tool centre point, so o_i - a0_i = 0. At p = 0 each leg lies along its
    // actuator (rho_i = -L): the isotropic configuration of §2.
    spec.legs[i] = LegSpec{e, thin_vec(0, 0, 0), leg_length, +1};
    spec.parameters.offset_slope[i][0] = thin_vec(0, 0, 0);
    spec.parameters.length_slope[i][0] = Interval(1.0);
  }
  spec.parameters.count = 1;  // theta = (L)
  spec.parameters.box[0] = leg_length;
  return spec;
}

PkmSpec orthoglide_spec(const std::string& leg_length) {
  PkmSpec spec = orthoglide_spec(Interval::enclose(leg_length));
  for (int i = 0; i < 3; ++i) {
    spec.exact[i].axis = i;
    spec.exact[i].length = leg_length;
  }
  spec.has_exact = true;
  return spec;
}

PkmSpec uranesx_spec(const Interval& leg_length, const Interval& big_r, const Interval& small_r) {
  PkmSpec spec;
  spec.name = "uranesx";
  const Interval d = big_r - small_r;  // R - r
  const Interval half_sqrt3 = sqrt(Interval(3.0)) / Interval(2.0);
  // Base point A_i at radius R and platform point B_i at radius r, both at
  // angle 0, 120, 240 degrees: o_i - a0_i = (r - R)(cos, sin, 0).
  const std::array<Interval, 3> cos_t{Interval(1.0), Interval(-0.5), Interval(-0.5)};
  const std::array<Interval, 3> sin_t{Interval(0.0), half_sqrt3, -half_sqrt3};
  for (int i = 0; i < 3; ++i) {
    spec.legs[i] = LegSpec{thin_vec(0, 0, 1), {-d * cos_t[i], -d * sin_t[i], Interval(0.0)}, leg_length, +1};
    // theta = (L, R, r): offset_i = -R (cos, sin, 0) + r (cos, sin, 0)
    spec.parameters.length_slope[i] = {Interval(1.0), Interval(0.0), Interval(0.0)};
    spec.parameters.offset_slope[i][0] = thin_vec(0, 0, 0);
    spec.parameters.offset_slope[i][1] = {-cos_t[i], -sin_t[i], Interval(0.0)};
    spec.parameters.offset_slope[i][2] = {cos_t[i], sin_t[i], Interval(0.0)};
  }
  spec.parameters.count = 3;
  spec.parameters.box = {leg_length, big_r, small_r};
  return spec;
}

PkmSpec uranesx_spec(const std::string& leg_length, const std::string& big_r,
                     const std::string& small_r) {
  PkmSpec spec =
      uranesx_spec(Interval::enclose(leg_length), Interval::enclose(big_r), Interval::enclose(small_r));
  // The cylinder centres (R - r)(cos, sin): rational part and sqrt(3) part.
  const std::array<const char*, 3> cos_q{"1", "-1/2", "-1/2"};
  const std::array<const char*, 3> sin_s{"0", "1/2", "-1/2"};
  for (int i = 0; i < 3; ++i) {
    ExactCylinder& ex = spec.exact[i];
    ex.axis = 2;
    ex.factor = {{+1, big_r}, {-1, small_r}};
    ex.rational = {std::string(cos_q[i]), "0", "0"};
    ex.sqrt3 = {"0", std::string(sin_s[i]), "0"};
    ex.length = leg_length;
  }
  spec.has_exact = true;
  return spec;
}

std::unique_ptr<Mechanism> make_mechanism(const PkmSpec& spec) {
  return std::make_unique<ModelAdapter<LinearPkm>>(spec);
}

}  // namespace dexcube
