// The largest cube by sampling: what most PKM engineers do today, and the
// baseline the certifier is measured against (docs/certifier_vs_sampling.md).
//
// The criterion is evaluated in double precision (point_margins(), the same
// model code as the certifier) at N points of a region, on a grid or a
// low-discrepancy (Sobol) sequence. For a centre c let
//   h_N(c) = min( min over failing samples w of |w - c|_inf,
//                 the L-inf distance from c to the region's boundary ),
// the half-edge of the largest cube centred at c that holds no failing
// sample in its interior and stays in the sampled region. The estimate is
// max h_N over the dextrous samples, refined by a pattern search.
//
// Nothing here is proven. The failing samples are a subset of the points
// outside W, so h_N(c) >= h*(c) for every centre: the estimate tends to be
// an OVER-estimate of the largest enclosed cube, and the reported cube has
// a failing sample on its boundary. It converges to the true value as the
// sampling gets denser, at a rate nobody controls. `certified` is false.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/termination.hpp"

namespace dexcube {

enum class SamplePattern {
  Grid,   // n points per axis including the region's ends, n^dim ~ samples
  Sobol,  // the first `samples` points of the Sobol sequence (Joe-Kuo numbers)
};

const char* to_string(SamplePattern p);  // "grid", "sobol"

struct SamplingOptions {
  std::size_t samples = 100'000;  // requested; a grid rounds to n^dim
  SamplePattern pattern = SamplePattern::Sobol;
  // Where points are sampled and the cube must lie; mech.workspace_bounds()
  // when absent. For a planar mechanism only x and y are used.
  std::optional<Box> region{};
  int threads = 0;            // 0: all cores; the result does not depend on it
  std::size_t refine = 16;    // best candidate centres refined by pattern search
  // Seconds; 0: none. The clock is read between chunks of samples (after
  // the first); when it strikes, the estimate uses the samples evaluated
  // so far (a prefix of the pattern) and says Termination::TimeLimit. The
  // points themselves are generated before, all at once.
  double time_limit = 0.0;
};

// About the bytes largest_cube_sampling() needs per requested sample (the
// point, its verdict, and its place among the failing or dextrous ones).
inline constexpr std::size_t kSamplingBytesPerSample = 2 * sizeof(Point) + 3 * sizeof(double);

struct SamplingResult {
  int dimension = 3;
  std::optional<Point> center;  // absent when no sample is dextrous (Empty)
  double edge = 0.0;     // an ESTIMATE: 2 h_N(center), nothing is proven
  bool certified = false;
  Termination termination = Termination::Converged;  // or Empty, TimeLimit
  std::size_t samples_evaluated = 0;
  std::size_t dextrous_samples = 0;
  double spacing = 0.0;  // grid step, or (measure / samples)^(1/dim) for Sobol
  double seconds = 0.0;
  int threads = 1;
};

// The sample points of a pattern in the first dim coordinates of `region`
// (the others at the region's midpoint), in a fixed order.
std::vector<Point> sample_points(const Box& region, int dim, std::size_t samples,
                                 SamplePattern pattern);

SamplingResult largest_cube_sampling(const Mechanism& mech, const Criteria& criteria,
                                     const SamplingOptions& options = {});

}  // namespace dexcube
