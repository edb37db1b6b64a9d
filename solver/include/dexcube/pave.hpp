// Paving of the dextrous workspace (paper §4.2): a set inversion that splits
// a region into boxes proven inside, proven outside, and boundary boxes
// narrower than the accuracy.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/termination.hpp"

namespace dexcube {

struct PaveProgress {
  std::size_t boxes_done = 0;     // verifications so far
  std::size_t boxes_pending = 0;  // frontier boxes whose subtree is not paved yet
  double inner_volume = 0.0;      // of the finished subtrees, rounded to nearest
  double boundary_volume = 0.0;
  double seconds = 0.0;
};

struct PaveOptions {
  double accuracy = 0.01;       // boundary boxes are no wider than this (task.accuracy)
  Box region{};                 // where to pave
  int threads = 0;              // 0: all cores
  // Verifications. A paving stopped by it is deterministic: the frontier
  // parts (see pave.cpp) are kept whole in their fixed order while their
  // running total fits, and each later one is left as one unfinished box,
  // whatever the thread count.
  std::size_t max_boxes = 50'000'000;
  // Bytes for the boxes kept (kBytesPerBox each, the journals and the
  // result's copy), stopped like max_boxes with Termination::MemoryLimit;
  // 0: none. It bounds the boxes, not the caller's later use of them.
  std::size_t max_memory = 0;
  double time_limit = 0.0;      // seconds; 0: none
  // A box that is still undecided at width accuracy is halved up to this
  // many times, keeping only the undecided half as the boundary box; the
  // decided halves join the inner or outer boxes. 0: plain bisection paving.
  int peel = 2;
  // When both halves of a peeling step are undecided, peel each of them
  // (the steps left; with none left the box stays whole) instead of
  // stopping: the Orthoglide's boundary volume at accuracy 0.01 falls from
  // 0.0743 to 0.0651 for 36% more verifications, point evaluations with
  // inherited gradients, which cost 8 to 20% more wall time in the runs of
  // docs/performance.md. false: peel one half only, as before issue 21.
  bool peel_both = true;
  // A box about to end as a boundary box gets fresh gradient enclosures
  // (automatic differentiation over it) before it is given up on: about 6%
  // less boundary volume for about 20% more time. false: inherited ones only.
  bool refresh_final = true;
  // Skip rigorous evaluations that a double-precision forecast shows could
  // not decide (BoxVerifier::set_forecasting): the same boxes up to a few
  // hundredths of a percent, in about half the time. false: for comparison.
  bool forecast = true;
  // Called from one thread about every 0.2 s; must be cheap.
  std::function<void(const PaveProgress&)> progress;
  // When it becomes true the paving stops as at the time limit, with
  // Termination::Interrupted (a signal handler may set it).
  const std::atomic<bool>* stop = nullptr;
};

// What one kept box costs against PaveOptions::max_memory: the box in its
// thread's journal and again in the result.
inline constexpr std::size_t kPaveBytesPerBox = 2 * sizeof(Box);

struct PaveResult {
  std::vector<Box> inner;
  std::vector<Box> boundary;
  std::vector<Box> outer;
  // Boxes a time or box limit left unpaved (empty when Converged): any
  // width, undecided, so neither boundary boxes (no wider than the accuracy)
  // nor decided. The dextrous set lies in inner + boundary + unfinished.
  std::vector<Box> unfinished;
  Interval inner_volume;       // sum of inner boxes, outward rounded
  Interval boundary_volume;    // sum of boundary boxes, outward rounded
  Interval unfinished_volume;  // sum of unfinished boxes, outward rounded
  std::size_t verifications = 0;         // boxes verified
  std::size_t center_evaluations = 0;    // of which: rigorous centre values
  std::size_t gradient_evaluations = 0;  //   and gradient enclosures over the box
  double seconds = 0.0;
  int threads = 1;
  int dimension = 3;
  Termination termination = Termination::Converged;
};

// Deterministic: the same boxes in the same order for any thread count.
PaveResult pave(const Mechanism& mech, const Criteria& criteria, const PaveOptions& options);

}  // namespace dexcube
