// One adapter from a model to the Mechanism interface, so that a machine is
// written once, templated on the scalar type (as Ceres' AutoDiffCostFunction
// fills its interface from one templated functor).
//
// A Model provides
//   std::string name() const;
//   int dimension() const;
//   Box workspace_bounds() const;
//   std::array<Interval, 3> length_squared() const;
//   template <class S> LegGram<S> legs(const Vec3<S>& p) const;
//   template <class S> Vec3<S> joints(const Vec3<S>& p) const;
//   template <class S> Vec3<S> passive_cosines(const Vec3<S>& p) const;
// with legs<S> for every scalar the solver evaluates in (double, Interval,
// Ball and the duals over double, Interval and Ball) and joints<S> for
// double, Interval and Dual<Interval, 3>, passive_cosines<S> for the
// same, and optionally
//   std::optional<ParameterSlopes> parameter_slopes(const Vec3<Interval>& p) const;
//   std::optional<ParameterTaylor> parameter_taylor(const Vec3<Interval>& p) const;
//   std::optional<ParameterGradientSlopes> parameter_gradient_slopes(const Box& box) const;
// ModelAdapter<Model> is then a Mechanism (mechanism.hpp).
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include "dexcube/mechanism.hpp"

namespace dexcube {

// A constant enclosed as an Interval (a parameter from its literal) in the
// scalar a model is evaluated in: its midpoint for the double-precision
// types (local searches, nothing trusted), the enclosure itself otherwise.
template <class S>
S model_constant(const Interval& x);
template <>
inline double model_constant<double>(const Interval& x) { return mid(x); }
template <>
inline Interval model_constant<Interval>(const Interval& x) { return x; }
template <>
inline DualD model_constant<DualD>(const Interval& x) { return DualD(mid(x)); }
template <>
inline DualI model_constant<DualI>(const Interval& x) { return DualI(x); }
template <>
inline Ball model_constant<Ball>(const Interval& x) { return Ball::enclose(x); }
template <>
inline DualB model_constant<DualB>(const Interval& x) { return DualB(Ball::enclose(x)); }

// sqrt for every scalar: std::sqrt for double, the overloads otherwise.
template <class S>
S model_sqrt(const S& x) {
  using std::sqrt;
  return sqrt(x);
}

// The scalar of a dual number, for models that pick a fast path by type.
template <class S>
struct DualScalar;
template <class T, int N>
struct DualScalar<Dual<T, N>> {
  using type = T;
};

template <class Model>
class ModelAdapter final : public Mechanism {
 public:
  template <class... Args>
  explicit ModelAdapter(Args&&... args) : model_(std::forward<Args>(args)...) {}

  std::string name() const override { return model_.name(); }
  int dimension() const override { return model_.dimension(); }
  Box workspace_bounds() const override { return model_.workspace_bounds(); }
  std::array<Interval, 3> length_squared() const override { return model_.length_squared(); }

  LegGram<double> legs(const Vec3<double>& p) const override { return model_.template legs<double>(p); }
  LegGram<Interval> legs(const Vec3<Interval>& p) const override { return model_.template legs<Interval>(p); }
  LegGram<DualD> legs(const Vec3<DualD>& p) const override { return model_.template legs<DualD>(p); }
  LegGram<DualI> legs(const Vec3<DualI>& p) const override { return model_.template legs<DualI>(p); }
  LegGram<Ball> legs(const Vec3<Ball>& p) const override { return model_.template legs<Ball>(p); }
  LegGram<DualB> legs(const Vec3<DualB>& p) const override { return model_.template legs<DualB>(p); }

  Vec3<double> joints(const Vec3<double>& p) const override { return model_.template joints<double>(p); }
  Vec3<Interval> joints(const Vec3<Interval>& p) const override { return model_.template joints<Interval>(p); }
  Vec3<DualI> joints(const Vec3<DualI>& p) const override { return model_.template joints<DualI>(p); }

  Vec3<double> passive_cosines(const Vec3<double>& p) const override {
    return model_.template passive_cosines<double>(p);
  }
  Vec3<Interval> passive_cosines(const Vec3<Interval>& p) const override {
    return model_.template passive_cosines<Interval>(p);
  }
  Vec3<DualI> passive_cosines(const Vec3<DualI>& p) const override {
    return model_.template passive_cosines<DualI>(p);
  }

  // Models that describe how their legs depend on design parameters.
  std::optional<ParameterSlopes> parameter_slopes(const Vec3<Interval>& p) const override {
    if constexpr (requires { model_.parameter_slopes(p); }) {
      return model_.parameter_slopes(p);
    } else {
      (void)p;
      return std::nullopt;
    }
  }

  std::optional<ParameterTaylor> parameter_taylor(const Vec3<Interval>& p) const override {
    if constexpr (requires { model_.parameter_taylor(p); }) {
      return model_.parameter_taylor(p);
    } else {
      (void)p;
      return std::nullopt;
    }
  }
  std::optional<ParameterGradientSlopes> parameter_gradient_slopes(const Box& box) const override {
    if constexpr (requires { model_.parameter_gradient_slopes(box); }) {
      return model_.parameter_gradient_slopes(box);
    } else {
      (void)box;
      return std::nullopt;
    }
  }

  const Model& model() const { return model_; }

 private:
  Model model_;
};

}  // namespace dexcube
