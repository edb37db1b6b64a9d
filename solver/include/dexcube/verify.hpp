// Box verification, the paper's module M(B) (§4.1).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/constraint.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/deadline.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

struct CenterValues;

// Proves a box Inside or Outside the dextrous workspace.
//
// Inside: the box lies strictly inside every cylinder, det P_lo and det P_hi
// are certainly nonzero on it (so the inertia of both pencils is constant on
// the connected box), and at the box centre both are positive definite
// (Jacobi: leading minors certainly positive).
// Outside: the box is outside one cylinder, or some diagonal entry of P_hi
// is certainly negative, or det P_lo or det P_hi is certainly negative (an
// odd number of negative eigenvalues), or the inertia is constant and the
// centre has a negative eigenvalue.
// Determinants are enclosed by the natural extension intersected with the
// mean-value form f(c) + grad f(X) (X - c), gradients by forward-mode AD.
Verdict verify(const Mechanism& mech, const Box& box, const Criteria& criteria);

// Applies the criteria of `criteria` besides the psi pencils
// (constraint.hpp: actuator limits, passive limits, kappa) to a verdict of
// the pencil test over `box`: Outside when one of them is proven violated
// on the whole box, Unknown instead of Inside when one is not proven met
// on the whole box. Without such criteria: `pencils` as is.
Verdict apply_constraints(const Mechanism& mech, const Box& box, const Criteria& criteria, Verdict pencils);

// What a verification learnt about a box that stays true on its sub-boxes:
// that it lies inside the cylinders, and enclosures of the gradients of
// det P_lo and det P_hi over it. A sub-box can be verified with these
// inherited enclosures by one point evaluation at its centre instead of a
// fresh automatic differentiation over the box.
struct BoxKnowledge {
  bool has_gradient = false;
  bool in_cylinders = false;
  std::array<Interval, 3> grad_lo{};
  std::array<Interval, 3> grad_hi{};
  int age = 0;  // bisections since the gradients were computed
  // For an undecided box: the coordinate along which the undecided
  // determinant varies most (about the boundary's normal).
  int normal_axis = 0;
  // What the last verification evaluated rigorously (for statistics): the
  // pencils at the box centre, and gradient enclosures over the box.
  struct Work {
    bool center = false;
    bool gradients = false;
  } work;
};

// verify() with its constants computed once, and the inherited variant.
class BoxVerifier {
 public:
  BoxVerifier(const Mechanism& mech, const Criteria& criteria);

  // Same verdict rules as verify().
  Verdict operator()(const Box& box) const;

  // Verifies `box` using what is known of an enclosing box and updates
  // `known` for the box's children. When the inherited gradients are older
  // than `max_age` bisections and do not decide, fresh ones are computed.
  // `final`: the caller will not bisect the box, so fresh gradients are
  // only worth computing if they may decide it.
  //
  // A double-precision forecast of the centre values skips rigorous work
  // whose answer would be Unknown (which is always a sound answer): the
  // inherited test when its enclosure will contain zero, and the decision
  // with fresh gradients when a determinant's zero set crosses the box
  // (then only the gradients are refreshed, for the sub-boxes). See
  // set_forecasting.
  Verdict operator()(const Box& box, BoxKnowledge& known, int max_age = 3, bool final = false) const;

  // On by default. Off: every call does the rigorous evaluation (for
  // measuring what the forecast saves; verdicts are sound either way).
  void set_forecasting(bool on) { forecasting_ = on; }

 private:
  struct Forecast {
    double det_lo, det_hi;
    Sym3<double> plo, phi;
  };
  // The share of a box's linear half range within which a forecast zero
  // counts as crossing the box.
  static constexpr double kCore = 0.9;

  // Boxes at most this wide get their gradients in ball arithmetic.
  static constexpr double kBallWidth = 0.125;

  // The pencil test alone; operator() adds the joint limits.
  Verdict pencils(const Box& box, BoxKnowledge& known, int max_age, bool final) const;

  enum class Mode { Decide, GradientsOnly };
  Verdict full(const Box& box, BoxKnowledge& known, const CenterValues* center, Mode mode) const;
  template <class S>
  Verdict full_in(const Box& box, BoxKnowledge& known, const CenterValues* center, Mode mode) const;
  Forecast forecast(const Point& c) const;

  template <class S>
  struct Constants {
    const std::array<S, 3>& lsq;
    const S& lo;
    const S& hi;
  };
  template <class S>
  Constants<S> constants() const;

  const Mechanism& mech_;
  Criteria criteria_;
  Interval lo_, hi_;
  std::array<Interval, 3> lsq_;
  double lo_d_, hi_d_;
  std::array<double, 3> lsq_d_;
  Ball lo_b_, hi_b_;
  std::array<Ball, 3> lsq_b_;
  bool forecasting_ = true;
};

// Each criterion of W on its own over a box, to say which one keeps a
// boundary box of a paving undecided (the figures colour it so). In the
// order psi_min, psi_max, reach, then the active constraints
// (registered_constraints()), named as the solver reports a binding
// constraint ("joint_limit" for either kind of actuator).
//   psi_min: the pencil test with psi_max relaxed to kRelax times itself;
//   psi_max: the pencil test with psi_min relaxed to 1/kRelax times itself
//            (so an Inside from one proves its own bound on the whole box,
//            the reach too, since either pencil needs the clearances);
//   reach:   every leg's clearance over the box, by interval arithmetic;
//   each constraint: its own verdict().
// Every verdict is rigorous for the criterion it names; a box undecided
// for W may have every one Inside (only their conjunction undecided).
struct CriterionVerdict {
  std::string_view name;
  Verdict verdict;
};

class CriterionVerifier {
 public:
  static constexpr double kRelax = 1e3;
  CriterionVerifier(const Mechanism& mech, const Criteria& criteria);
  std::vector<CriterionVerdict> operator()(const Box& box) const;

 private:
  static Criteria relaxed(const Criteria& criteria, bool keep_min);
  const Mechanism& mech_;
  Criteria criteria_;
  BoxVerifier psi_min_, psi_max_;
};

struct CertifyOptions {
  std::size_t max_boxes = 200000;  // verifications before giving up
  double min_width = 1e-9;         // pieces narrower than this are not split
  // Keep the pieces proven Inside in CertifyResult::leaves (a proof that an
  // independent checker can replay); off, nothing is stored.
  bool record_leaves = false;
  // Checked every few verifications: once passed, the bisection gives up
  // (Unknown, with `stopped`), so that a caller's time limit holds.
  Deadline deadline{};
};

struct CertifyResult {
  Verdict verdict = Verdict::Unknown;  // Inside: every piece proven Inside
  std::size_t boxes = 0;               // verifications spent
  bool stopped = false;                // Unknown because the deadline passed
  // With record_leaves: the pieces proven Inside, in the order proven (a
  // depth-first walk of the bisection: each box split at mid() of its
  // widest coordinate). For an Inside verdict they tile the box exactly.
  std::vector<Box> leaves;
};

// Proves a whole box Inside by bisecting it until every piece is Inside;
// returns Outside as soon as a piece is proven Outside, Unknown when the
// budget is spent or the deadline passed. Depth-first, so memory stays proportional to the depth.
CertifyResult certify_inside(const Mechanism& mech, const Box& box, const Criteria& criteria,
                             const CertifyOptions& options = {});

}  // namespace dexcube
