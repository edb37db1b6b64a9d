// The largest axis-aligned cube (dimension 3) or square (dimension 2)
// enclosed in the dextrous workspace W, with certified two-sided bounds
// (paper §4.3; docs/method.md and docs/results.md say how this relates).
//
// For a centre c let h*(c) be the largest half-edge h with cube(c, h) in W.
// largest_cube() bounds H = max of h*(c) over the centres c in a region:
//   edge       = 2 h_lower: the cube of this edge at `center` is proven
//                inside W by certify_inside() (a constructive proof);
//   edge_upper = 2 h_upper: no cube of a larger edge centred in the region
//                lies in W. Each centre box C of a best-first branch and
//                bound is bounded, on its own, by what is proven outside W
//                near the cube about its midpoint: a point w (a cube
//                centred in C holding no such point has half-edge below max
//                over c in C of |w - c|_inf), a box C + h s that moves with
//                the centre, or two such places at once (a pair
//                certificate); docs/method.md §6.
// and stops when edge_upper - edge <= accuracy or at a limit. Candidates
// for the lower bound come from the same boxes (the cube grown about a
// midpoint, refined by a local max-min solve), never from an outside point.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/interval.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/termination.hpp"

namespace dexcube {

// The local optimiser behind the proposals (lower bound) and the witness
// searches (upper bound). It changes speed, never soundness.
enum class LocalSolver { Nlopt, Ipopt };

const char* to_string(LocalSolver s);

struct CubeProgress {
  double seconds = 0.0;
  std::size_t boxes = 0;       // centre boxes processed
  std::size_t open_boxes = 0;  // still to process
  double edge = 0.0;           // current certified edge (0 before any)
  double edge_upper = 0.0;     // current proven upper bound
};

struct LargestCubeOptions {
  // Stop when edge_upper - edge <= accuracy (edge units, the paper's alpha).
  double accuracy = 1e-3;
  // Where the centre may lie; mech.workspace_bounds() when absent. For a
  // planar mechanism only x and y are used (z is taken as [0, 0]).
  std::optional<Box> region{};
  int threads = 0;             // 0: all cores; the result does not depend on it
  double time_limit = 0.0;     // seconds; 0: none
  // Centre boxes processed before giving up (checked between batches of 16).
  std::size_t max_boxes = 5'000'000;
  LocalSolver local = LocalSolver::Nlopt;
  // Verifications one certify_inside() call of a proposal may spend.
  std::size_t certify_budget = 400'000;
  // Off: no cube is proposed or certified, and only the upper bound is
  // searched for (edge 0 and no centre; the run ends at a limit). For
  // a family of machines whose cubes another search certifies
  // (optimize_design.hpp).
  bool propose = true;
  // An upper bound on this search's edge proven by another search (in
  // edge units; +inf: none): robust_cube.hpp bounds the robust cube by
  // the searches of machines within tolerance, which this search cannot
  // prove from the interval model. The search then also stops, Converged,
  // once its certified edge is within `accuracy` of it, and weighs
  // proposals against it. Its own edge_upper stays what it proves itself.
  double known_edge_upper = std::numeric_limits<double>::infinity();
  // A proposal's certificate tries h - tau, h - 4 tau, h - 16 tau (tau =
  // accuracy / 16) and keeps the first that is proven. With this many
  // bisections more it also tries between the proven one and the one that
  // failed before it: for the robust search (robust_cube.hpp), whose
  // widened accuracy makes that ladder coarse, and whose proposals come
  // from the midpoint machine, too large for the worst one. 0: none.
  int certificate_bisections = 0;
  // For a family of machines (propose off): a machine whose double-
  // precision model a box's witness is sought on when the one found on the
  // family's midpoint machine cannot be proven outside W for every machine
  // of the family; null: none. When the parameter scales the workspace,
  // the machine that reaches farthest has boundary points outside every
  // other machine's W, where the midpoint's lie inside the larger
  // machines'. That witness is pushed outward, by accuracy / 64 up to the
  // accuracy (or |w - m| / 16), until proven (its bound looser by as much).
  // Every proof uses the searched mechanism.
  const Mechanism* witness_model = nullptr;
  // Called from the calling thread about every 0.2 s; must be cheap.
  std::function<void(const CubeProgress&)> progress{};
  // Keep the proof behind both bounds in LargestCubeResult::evidence (for a
  // certificate that an independent checker replays). The search, its order
  // and its result are the same either way; off, nothing is recorded.
  bool record_evidence = false;
  // When it becomes true the search stops between batches, as at the time
  // limit, with Termination::Interrupted (a signal handler may set it).
  const std::atomic<bool>* stop = nullptr;
};

// Why h*(c) <= bound for every centre c of a centre box (docs/method.md §6).
enum class BoundProof {
  None,              // no bound yet (+inf): a box still open at a limit
  Bounds,            // the workspace bounds: cube(c, h) in W lies in them
  Witness,           // `point` is proven outside W: bound max |point - c|_inf
  MovingBox,         // box + h s is proven outside W: bound h |s|_inf
  Pair,              // a f_1 + b f_2 < 0 over the box: bound h (|s_j|_inf = 1)
  NoDextrousCenter,  // verify(box) == Outside: no cube is centred in it
};

const char* to_string(BoundProof p);  // "none", "bounds", "witness", ...

struct BoundEvidence {
  BoundProof kind = BoundProof::None;
  Point point{};  // Witness
  Point s{};      // MovingBox: the relative place; Pair: s_1
  Point s2{};     // Pair: s_2
  double h = 0.0;  // MovingBox, Pair
  // Pair: f_j(c) = det P(c + h s_j) of P_lo (0) or P_hi (1), weights a, b.
  std::array<int, 2> pencils{0, 0};
  std::array<double, 2> weights{0.0, 0.0};
};

// A leaf of the branch and bound's final partition of the region.
struct CenterLeaf {
  Box box;
  double bound = 0.0;      // the search's proven bound on h* over box (-inf: no dextrous centre)
  std::uint32_t proof = 0;  // index into LargestCubeEvidence::proofs
};

struct LargestCubeEvidence {
  // Upper bound: the partition of `region` (the root box; every split at
  // mid() of the widest coordinate) into leaves, each bounded by a proof.
  Box region{};
  Box bounds{};  // mech.workspace_bounds(), which Bounds proofs use
  std::vector<BoundEvidence> proofs;
  std::vector<CenterLeaf> leaves;
  // Lower bound: cube_box(center, edge / 2) tiled by pieces proven Inside
  // (empty when nothing was certified).
  Box cube{};
  std::vector<Box> cube_leaves;
};

struct LargestCubeStats {
  double seconds = 0.0;
  std::size_t boxes = 0;              // centre boxes processed
  std::size_t verifications = 0;      // verify() calls, certify_inside() pieces included
  std::size_t local_solves = 0;       // local max-min solves (proposals)
  std::size_t proposals_tried = 0;    // local solves whose cube was sent to the certifier
  std::size_t proposals_accepted = 0; // ... that raised the lower bound
  std::size_t witnesses = 0;          // points proven outside W
  int threads = 1;
};

struct LargestCubeResult {
  int dimension = 3;
  // Centre of the certified cube (absent when none was certified: Empty, or
  // a limit struck before the first certificate); z = 0 for dimension 2.
  std::optional<Point> center;
  // Certified: cube(*center, edge / 2) lies in W (0 without a centre when
  // nothing was certified).
  double edge = 0.0;
  // Proven: no cube centred in the region with a larger edge lies in W
  // (0 for Empty: no centre in the region is even dextrous).
  double edge_upper = 0.0;
  Termination termination = Termination::Converged;
  // Enclosures of the actuator coordinates rho_i over the certified cube
  // (for dimension 2: over the square at z = 0).
  Vec3<Interval> joint_ranges{};
  // Actuator strokes the cube needs, rounded up from joint_ranges: the
  // width of rho_i's range; for dimension 2 the edge plus that width, the
  // travel to sweep the square at every height of a cube (paper §4.4).
  Vec3<double> strokes{};
  // psi_range[i] encloses psi_i (ascending: psi_1 <= psi_2 <= psi_3) over
  // the certified cube, proven by certify_inside() (or a full cover by
  // Outside boxes) with narrowed criteria: each end of psi_1's and psi_3's
  // range is the extreme found by compass searches from the centre and the
  // best 4 points of a 7^dim sample grid, widened by 1e-4 (up to 1.6e-3 when the narrower claim
  // cannot be proven), else the scenario's
  // bound (psi_1's upper end falls back to sup psi_3, psi_3's lower end to
  // inf psi_1); psi_2 gets [inf psi_1, sup psi_3].
  std::array<Interval, 3> psi_range{};
  // What limits the cube: the witness (a point proven outside W) nearest to
  // `center` in the max norm, and that distance, rounded up: no cube of
  // half-edge >= binding_distance about `center` lies in W. Absent without a
  // certified cube or a witness.
  std::optional<Point> binding_point;
  double binding_distance = 0.0;
  LargestCubeStats stats;
  // With LargestCubeOptions::record_evidence.
  std::optional<LargestCubeEvidence> evidence;
};

LargestCubeResult largest_cube(const Mechanism& mech, const Criteria& criteria,
                               const LargestCubeOptions& options = {});

}  // namespace dexcube
