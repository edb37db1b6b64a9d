// The lower-bound certifier of the largest-cube search (largest_cube.cpp,
// docs/method.md §6): a proposed cube, refuted cheaply first (a worst-point
// search, a short bisection), then proven inside W by certify_inside() on
// its pieces in parallel; the only proofs of a lower bound. Witnesses the
// refutations find are proven outside W with the UpperProver's test.
#pragma once

#include <tbb/task_arena.h>

#include <cstddef>
#include <limits>
#include <vector>

#include "cube_upper.hpp"
#include "dexcube/deadline.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/verify.hpp"

namespace dexcube::detail {

struct Candidate {
  Point center{};
  double half_edge = -std::numeric_limits<double>::infinity();  // -inf: nothing certified
  bool tried = false;        // a cube was sent to the certifier
  // With record_evidence: the pieces of cube(center, half_edge) proven
  // Inside, kept from the certificate itself (not proven a second time at
  // the end, which a time limit could cut short).
  std::vector<Box> leaves;
  std::size_t boxes = 0;  // verifications the accepted certificate took
};

class LowerCertifier {
 public:
  // `model`: the criteria of the refutations' worst-point search (psi_max
  // clamped, largest_cube.cpp); every verdict uses `criteria`. `deadline`
  // is read at each step (the search sets it when it starts).
  LowerCertifier(const Mechanism& mech, const Criteria& criteria, const Criteria& model,
                 const LargestCubeOptions& options, int threads, tbb::task_arena& arena, const Deadline& deadline,
                 const UpperProver& upper);

  // certify_inside() on the 2^dim halves-of-halves of a box in parallel: the
  // same proof, and the same verdict and count for any thread count.
  // The pieces rarely cost the same (under passive joint limits one of the
  // Delta's needs twice its eighth of the budget while the others need a
  // third), so the budget is pooled in two rounds: each piece gets an equal
  // share, and when every piece is Inside but those that ran out of it,
  // what the finished pieces left of the budget is shared among those,
  // which start again (so at most twice the budget is spent). Both rounds
  // depend only on counts, never on which thread ran what.
  CertifyResult certify_split(const Box& box, const Criteria& criteria, std::size_t budget,
                              bool record = false) const;

  // Certifies a cube near a guess: the largest of h - tau, h - 4 tau, h -
  // 16 tau that certify_inside() proves, or nothing; tau is accuracy / 16
  // (less for a cube smaller than the accuracy).
  Candidate certify_proposal(const Point& c, double h, double floor, std::size_t budget,
                             std::size_t& verifications, std::vector<Point>& found) const;

 private:
  const Mechanism& mech_;
  const Criteria& criteria_;
  const Criteria& model_;
  const LargestCubeOptions& options_;
  int dim_;
  int threads_;
  tbb::task_arena& arena_;
  const Deadline& deadline_;
  const UpperProver& upper_;
  bool record_ = false;
};

}  // namespace dexcube::detail
