// The upper-bound prover of the largest-cube search (largest_cube.cpp,
// docs/method.md §6): every proof that no cube centred in a box of centres
// is larger than some h. The workspace bounds, witnesses proven outside W
// (kept in a grid, so that a box looks only at those near it), moving
// witness boxes, and pair certificates of two contacts. Each proof holds
// for every machine of the mechanism's family at once; none depends on
// the lower bound, which LowerCertifier (cube_lower.hpp) proves.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/verify.hpp"

namespace dexcube::detail {

// Witnesses bucketed by a uniform grid over the workspace bounds, so that a
// box looks only at the witnesses near it. Which witnesses are looked at
// affects how tight a bound is, never whether it is valid.
class WitnessGrid {
 public:
  static constexpr int kCells = 32;

  void reset(const Box& bounds, int dim) {
    dim_ = dim;
    for (int k = 0; k < 3; ++k) {
      lo_[k] = k < dim ? bounds[k].inf() : 0.0;
      scale_[k] = k < dim ? kCells / (bounds[k].sup() - bounds[k].inf()) : 0.0;
    }
    const int n = dim == 3 ? kCells * kCells * kCells : kCells * kCells;
    cells_.assign(static_cast<std::size_t>(n), {});
  }
  // Monotone in x, clamped: every point of [a, b] maps into [index(a), index(b)].
  int index(int k, double x) const {
    if (k >= dim_) return 0;
    const double t = std::floor((x - lo_[k]) * scale_[k]);
    if (!(t >= 0.0)) return 0;
    return t >= kCells - 1 ? kCells - 1 : static_cast<int>(t);
  }
  const std::vector<std::uint32_t>& cell(int i0, int i1, int i2) const {
    return cells_[static_cast<std::size_t>((i2 * kCells + i1) * kCells + i0)];
  }
  void add(const Point& w, std::uint32_t id) {
    const int i0 = index(0, w[0]), i1 = index(1, w[1]), i2 = index(2, w[2]);
    cells_[static_cast<std::size_t>((i2 * kCells + i1) * kCells + i0)].push_back(id);
  }

 private:
  int dim_ = 3;
  std::array<double, 3> lo_{}, scale_{};
  std::vector<std::vector<std::uint32_t>> cells_;
};

// The result of a moving witness box: bound = h |s|_inf (rounded up), +inf
// when none was proven.
struct MovingBound {
  double bound = std::numeric_limits<double>::infinity();
  double h = 0.0;
  Point s{};
};

class UpperProver {
 public:
  // `verifier` decides every box (the search's, built once); `bounds` are
  // the workspace bounds the witness grid covers.
  UpperProver(const Mechanism& mech, const Criteria& criteria, const BoxVerifier& verifier, const Box& bounds);

  // The witnesses: proven outside W, in the order found (a box looks at the
  // first `count`, so a batch sees the same ones on every thread count).
  void add_witness(const Point& w);
  const std::vector<Point>& witnesses() const { return witnesses_; }

  // The proven bound of a centre box from the workspace bounds (the cube
  // lies in W, which lies in bounds_) and the witnesses [0, count).
  double upper_bound(const Box& c, double inherited, std::size_t count, double drop_at) const;

  // Which of the workspace bounds and the witnesses [0, count) gave the bound
  // u < inherited that upper_bound() returned (for the evidence only; the
  // same candidates, so one of them equals u).
  BoundEvidence explain_bound(const Box& c, double u, std::size_t count) const;

  // A cube centred in c that holds the non-dextrous point w is not in W, so
  // h*(c') <= |w - c'|_inf for every c' in c; the max over c, rounded up.
  double witness_bound(const Point& w, const Box& c) const;

  // Proves w outside W (a thin-box verification), nudging it away from m
  // once when the first try cannot decide.
  bool prove_witness(const Point& m, Point& w, std::size_t& verifications) const;

  // (w - m) scaled so that its largest component is exactly +-1.
  Point relative_place(const Point& m, const Point& w) const;

  // A bound that moves with the centre: with s = (w - m) / |w - m|_inf the
  // relative place where cube(m, .) leaves W, the box O(h) = box + h s holds
  // c + h s for every centre c in the box; when O(h) is proven Outside,
  // every cube of half-edge h centred in the box holds a non-dextrous
  // point, so h bounds h* over the whole box. Where the contact slides
  // along the boundary as c moves (flat optima), this is tight to second
  // order in the box's radius, while a fixed point w costs the radius.
  // Returns the least such h found in [hi, hi + r], or +inf.
  MovingBound moving_bound(const Box& box, const Point& m, const Point& w, double hi, double r,
                           std::size_t& verifications) const;

  // det of P_lo (which = 0) or P_hi (1): its value at the point y, and an
  // enclosure of its gradient over the box x, which must hold y and lie
  // inside the cylinders.
  struct Linearised {
    bool ok = false;
    Interval value;
    std::array<Interval, 3> grad{};
  };
  Linearised linearise(const Box& x, const Point& y, int which) const;

  // The contact place s of one face, edge or corner of the cube, relative:
  // f_s(c) = det P(c + h s) for the pencil that fails there, linearised
  // over the centre box.
  struct ContactForm {
    bool ok = false;
    int which = 0;  // det P_lo (0) or det P_hi (1)
    Linearised lin;
    std::array<Interval, 3> offset{};  // (m + h s) - y, enclosed: y is m + h s rounded
  };
  ContactForm contact_form(const Box& box, const Point& m, double h, const Point& s) const;

  // Two contacts at once: when a f_1(c) + b f_2(c) < 0 over the centre box
  // for some weights a, b >= 0, then at every centre c one of the points c +
  // h s_j has a negative determinant, so is not dextrous, and h bounds h*
  // over the box. At an optimum held by opposite contacts (a ridge of h*
  // whose slope no single contact can follow) the weights cancel the
  // gradients, and the enclosure is second order in the box's radius.
  // Returns the weight a that worked (b = 1 - a), or nothing.
  std::optional<double> pair_certificate(const Box& box, const Point& m, const ContactForm& f1,
                                         const ContactForm& f2) const;

 private:
  const Mechanism& mech_;
  const Criteria& criteria_;
  const BoxVerifier& verifier_;
  int dim_;
  Box bounds_;
  std::array<Interval, 3> lsq_;
  Interval lambda_lo_, lambda_hi_;
  std::vector<Point> witnesses_;
  WitnessGrid grid_;
};

}  // namespace dexcube::detail
