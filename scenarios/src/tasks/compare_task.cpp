// dexcube solve of task.kind = "compare": the machines of [[compare.machines]]
// side by side, as the paper compares the Orthoglide and the UraneSX
// (§4.3-4.4). Every number is a certified bracket [lo, hi] on a real
// quantity, and a row names a winner only when one machine's bracket lies
// beyond every other's.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/pave.hpp"
#include "dexcube/rounding.hpp"
#include "dexcube/trig.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/verify.hpp"
#include "../figures/figure_files.hpp"
#include "../figures/figures.hpp"
#include "certificate.hpp"
#include "figures_task.hpp"
#include "sweep_csv.hpp"
#include "progress.hpp"
#include "solve_parts.hpp"
#include "task.hpp"

namespace dexcube::scenarios {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A certified enclosure [lo, hi] of one real number (absent: not known for
// this machine, such as a revolute machine's determinants).
struct Bracket {
  double lo = -kInf;
  double hi = kInf;
};

nlohmann::json bracket_json(const std::optional<Bracket>& b) {
  if (!b) return nullptr;
  return nlohmann::json::array({bound_json(b->lo), bound_json(b->hi)});
}

std::string bracket_text(const std::optional<Bracket>& b, int digits = 4) {
  if (!b) return "-";
  return "[" + fixed_down(b->lo, digits) + ", " + fixed_up(b->hi, digits) + "]";
}

// [x / y] for x, y enclosures: the quotient's ends rounded outward.
Bracket divided(const Bracket& x, const Interval& y) {
  const Interval lo = Interval(x.lo) / y, hi = Interval(x.hi) / y;
  // + 0.0: an upward-rounded 0 / y may be -0, printed so.
  return {std::min(lo.inf(), hi.inf()) + 0.0, std::max(lo.sup(), hi.sup()) + 0.0};
}

// Bounds on min over `box` of a function f, from an enclosure of f over a
// box (`enclose`), best first: a piece with the lowest lower bound is
// split along its widest coordinate. The lower end is the smallest lower
// bound of the pieces that cover the box; the upper end the smallest upper
// bound of f at one point (the piece's midpoint, within `inner`, the
// points certainly in the real cube), so both ends are proven. Stops when
// they are `accuracy` apart or after `budget` enclosures.
template <class Enclose>
Bracket minimum_over(const Box& box, const Box& inner, int dim, Enclose enclose, double accuracy,
                     std::size_t budget = 100'000) {
  struct Piece {
    double lower;
    Box box;
  };
  const auto later = [](const Piece& a, const Piece& b) { return a.lower > b.lower; };
  std::priority_queue<Piece, std::vector<Piece>, decltype(later)> open(later);
  const auto lower_of = [&](const Box& b) {
    const Interval v = enclose(b);
    return is_empty(v) ? kInf : v.inf();
  };
  double upper = kInf;
  const auto sample = [&](const Box& b) {
    Point p = mid(b);
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<std::size_t>(k);
      p[i] = std::clamp(p[i], inner[i].inf(), inner[i].sup());
    }
    const Interval v = enclose(thin_box(p));
    if (!is_empty(v)) upper = std::min(upper, v.sup());
  };
  open.push({lower_of(box), box});
  sample(box);
  std::size_t spent = 2;
  // The corners too: the extremes of these functions are often there.
  for (int corner = 0; corner < (1 << dim); ++corner) {
    Box at = inner;
    for (int k = 0; k < dim; ++k) {
      const auto i = static_cast<std::size_t>(k);
      at[i] = Interval(((corner >> k) & 1) != 0 ? inner[i].sup() : inner[i].inf());
    }
    sample(at);
    ++spent;
  }
  while (spent + 4 <= budget && !(upper - open.top().lower <= accuracy)) {
    const Piece top = open.top();
    open.pop();
    for (const Box& half : bisect(top.box, widest_coordinate(top.box, dim))) {
      open.push({std::max(top.lower, lower_of(half)), half});
      sample(half);
    }
    spent += 4;
  }
  return {open.top().lower, upper};
}

// What one machine of the comparison proved.
struct MachineResult {
  const Scenario* scenario = nullptr;
  std::string name;
  SolvedCube solved;
  PaveResult paving;
  // What every ratio is taken to: L under normalise = "leg_length", the
  // overall size S under "overall_size", 1 under "none".
  Interval scale;
  std::optional<Interval> own_length;  // the machine's one leg length, when it has one
  std::optional<Bracket> overall_size;  // S, under normalise = "overall_size"
  std::array<std::array<Bracket, 2>, 3> reach_box{};  // the bounding box of the reach, [min, max] per coordinate
  Box cube{};                          // the compared cube (a planar square extruded over z in [0, edge])
  std::optional<Bracket> edge, edge_over_l, measure, measure_over_l, psi_margin, det_a, det_b, max_stroke_over_edge;
  std::array<std::optional<Bracket>, 3> strokes{}, square_strokes{};
  bool revolute = false;  // strokes are arm angles theta_i in rad (the Delta), else lengths
};

// The machine's one leg length L_i (all three equal), enclosed; none for a
// revolute machine or legs of different lengths.
std::optional<Interval> one_leg_length(const Scenario& s) {
  if (s.machine.actuation != Actuation::Linear) return std::nullopt;
  const std::array<Interval, 3> l2 = s.model->length_squared();
  if (!is_equal(l2[0], l2[1]) || !is_equal(l2[0], l2[2])) return std::nullopt;
  return sqrt(l2[0]);
}

// psi_i at a point, in double precision: where to look for the extremes
// that verify() then certifies.
struct Extremes {
  Point psi1_min{}, psi3_max{};
};

Extremes psi_extremes(const Scenario& s, const Box& inner, int dim) {
  constexpr int kPerAxis = 9;
  Extremes out;
  double lo = kInf, hi = -kInf;
  const Criteria criteria = solver_criteria(s);
  const int nz = dim == 3 ? kPerAxis : 1;
  for (int i = 0; i < kPerAxis; ++i) {
    for (int j = 0; j < kPerAxis; ++j) {
      for (int l = 0; l < nz; ++l) {
        const std::array<int, 3> at{i, j, l};
        Point p = mid(inner);
        for (int k = 0; k < dim; ++k) {
          const Interval& x = inner[static_cast<std::size_t>(k)];
          p[static_cast<std::size_t>(k)] = x.inf() + (x.sup() - x.inf()) * at[static_cast<std::size_t>(k)] / (kPerAxis - 1);
        }
        const PointMargins m = point_margins(*s.model, p, criteria);
        if (!m.in_cylinders) continue;
        if (m.psi[0] < lo) lo = m.psi[0], out.psi1_min = p;
        if (m.psi[2] > hi) hi = m.psi[2], out.psi3_max = p;
      }
    }
  }
  return out;
}

// The smallest psi margin min(psi_1 - psi_min, psi_max - psi_3) over the
// cube: at least what the solve's psi_range proves over the whole cube,
// at most its value at the points where psi_1 is least and psi_3 largest,
// there certified by verify() of the thin box (psi_1 < u: the point is
// outside the pencils of [u, 1e6]).
Bracket psi_margin(const Scenario& s, const MachineResult& m, const Box& inner, int dim) {
  const LargestCubeResult& r = m.solved.search;
  const Interval& pmin = s.criteria.psi_min.value;
  const Interval& pmax = s.criteria.psi_max.value;
  // The cube is certified inside W, where psi_min <= psi_1 <= psi_3 <= psi_max: the margin is >= 0.
  const double lo = std::max(0.0, std::min((Interval(r.psi_range[0].inf()) - pmin).inf(),
                                           (pmax - Interval(r.psi_range[2].sup())).inf()));
  // psi_1 <= psi_3 on the cube: the margin is at most half the range.
  double hi = ((pmax - pmin) / Interval(2.0)).sup();
  const Extremes e = psi_extremes(s, inner, dim);
  const Criteria none = solver_criteria(s);
  for (const bool first : {true, false}) {
    const Point& p = first ? e.psi1_min : e.psi3_max;
    const double v = point_margins(*s.model, p, none).psi[first ? 0 : 2];
    if (!std::isfinite(v)) continue;
    for (const double slack : {1e-12, 1e-9, 1e-6}) {
      const double t = first ? v + slack * std::max(1.0, v) : v - slack * std::max(1.0, v);
      const Criteria c = first ? Criteria{Interval(t), Interval(1e6)} : Criteria{Interval(1e-6), Interval(t)};
      if (verify(*s.model, thin_box(p), c) != Verdict::Outside) continue;
      // psi_1(p) < t, or psi_3(p) > t (p is in the certified cube, where
      // psi_1 >= psi_min > 1e-6 and psi_3 <= psi_max < 1e6).
      hi = std::min(hi, first ? (Interval(t) - pmin).sup() : (pmax - Interval(t)).sup());
      break;
    }
  }
  return {lo, std::max(lo, hi)};
}

// eq. (2)-(3): A has rows u_i, B = diag(eta_i), with eta_i^2 the leg's
// clearance and u_i . u_j its Gram entries (mechanism.hpp), so over a box
//   |det B| / (L_1 L_2 L_3) = prod sqrt(clearance_i / L_i^2),
//   |det A| / (L_1 L_2 L_3) = sqrt(det G / prod L_i^2),  G_ij = u_i . u_j,
// both in [0, 1] (Hadamard), enclosed by interval arithmetic. The Delta's
// A p' = B theta' has rows u_i = c_i - e_i (|u_i| = f, its length_squared)
// and B_ii^2 = its clearance, with |B_ii| = |u_i . de_i/dtheta| <= f a
// (models/delta.hpp): `b_bound_sq` is each B_ii's bound squared, L_i^2 or
// (f a)^2, so both rows are the determinant over its Hadamard bound.
Interval det_b_over(const Mechanism& mech, const std::array<Interval, 3>& b_bound_sq, const Box& box) {
  const LegGram<Interval> g = mech.legs(Vec3<Interval>{box[0], box[1], box[2]});
  Interval out(1.0);
  for (std::size_t i = 0; i < 3; ++i) out = out * sqrt(g.clearance[i] / b_bound_sq[i]);
  return out;
}

// det G = d0 d1 d2 - d0 c^2 - d1 b^2 - d2 a^2 + 2 a b c, with d_i = L_i^2,
// a = G_01, b = G_02, c = G_12: over a box with its gradient (dual
// numbers in p), and at a point.
DualI gram_det(const LegGram<DualI>& g, const std::array<Interval, 3>& d) {
  const DualI &a = g.gram[0], &b = g.gram[1], &c = g.gram[2];
  return DualI(d[0] * d[1] * d[2]) - d[0] * (c * c) - d[1] * (b * b) - d[2] * (a * a) + Interval(2.0) * (a * (b * c));
}

Interval gram_det(const LegGram<Interval>& g, const std::array<Interval, 3>& d) {
  const Interval &a = g.gram[0], &b = g.gram[1], &c = g.gram[2];
  return d[0] * d[1] * d[2] - d[0] * sqr(c) - d[1] * sqr(b) - d[2] * sqr(a) + Interval(2.0) * a * b * c;
}

// Over a box by the mean-value form det G(m) + grad det G(X) . (X - m),
// m its midpoint, intersected with the natural enclosure: the natural one
// alone narrows only linearly with the box and left a bracket 2% wide.
Interval det_a_over(const Mechanism& mech, const Box& box) {
  const std::array<Interval, 3> d = mech.length_squared();
  Vec3<DualI> x;
  for (int k = 0; k < 3; ++k) x[k] = DualI::variable(box[static_cast<std::size_t>(k)], k);
  const DualI over = gram_det(mech.legs(x), d);
  const Point m = mid(box);
  Interval det = gram_det(mech.legs(Vec3<Interval>{Interval(m[0]), Interval(m[1]), Interval(m[2])}), d);
  for (std::size_t k = 0; k < 3; ++k) det = det + over.d[k] * (box[k] - Interval(m[k]));
  det = intersect(det, over.v);
  return sqrt(det / (d[0] * d[1] * d[2]));
}

// The cube the comparison is about: the certified cube, or the certified
// square extruded over z in [0, edge] (nothing depends on z, so every
// point of it is dextrous). `inner`: rounded inward, its points in it.
std::pair<Box, Box> compared_cube(const LargestCubeResult& r) {
  const Point& c = *r.center;
  const double h = r.edge / 2;
  Box outer = cube_box(c, h, r.dimension), inner = outer;
  for (int k = 0; k < r.dimension; ++k) {
    const auto i = static_cast<std::size_t>(k);
    inner[i] = Interval(rounding::sub_up(c[i], h), rounding::add_down(c[i], h));
  }
  if (r.dimension == 2) outer[2] = inner[2] = Interval(0.0, r.edge);
  return {outer, inner};
}

// The stroke actuator i needs over a box: max - min of its joint
// coordinate, each bracketed by minimum_over(). A revolute machine's
// joints() are t_i = tan(theta_i / 2) (models/delta.hpp), increasing in
// theta_i: its stroke is in theta = 2 atan t, each end's bracket mapped
// by theta_from_tan_half (outward, proven by tan_half_enclosure).
Bracket stroke_over(const Mechanism& mech, const Box& box, const Box& inner, int dim, int i, double accuracy,
                    bool revolute) {
  const auto joint = [&](const Box& b) { return mech.joints(Vec3<Interval>{b[0], b[1], b[2]})[static_cast<std::size_t>(i)]; };
  const Bracket low = minimum_over(box, inner, dim, joint, accuracy);
  const Bracket high = minimum_over(box, inner, dim, [&](const Box& b) { return -joint(b); }, accuracy);
  // min in [low.lo, low.hi]; max = -min(-q): in [-high.hi, -high.lo]
  Interval least(low.lo, low.hi), most(-high.hi, -high.lo);
  if (revolute) {
    least = theta_from_tan_half(least);
    most = theta_from_tan_half(most);
  }
  const double lo = rounding::sub_down(most.inf(), least.sup()), hi = rounding::sub_up(most.sup(), least.inf());
  return {std::max(0.0, lo), hi};
}

// Bounds on max of sign * p_k over the reach: the points of `region` where
// every leg's clearance is >= 0 (mechanism.hpp: inside every leg cylinder,
// each Delta leg within reach). Best first by the piece's own bound; a
// piece proven in the reach attains its bound (its face is in it), one
// proven outside is dropped; the lower end is the best point proven in the
// reach (a face centre). Stops `accuracy` apart or after `budget` pieces.
Bracket reach_extent(const Mechanism& mech, const Box& region, int dim, int k, bool upward, double accuracy,
                     std::size_t budget = 40'000) {
  enum class Reach { Inside, Outside, Unknown };
  const auto reach = [&](const Box& b) {
    // Each clearance by its mean-value form c(m) + grad c(X) . (X - m),
    // intersected with the natural enclosure: the natural one alone
    // overestimates so much near the Delta's extremes that the search
    // stalled 1% short.
    Vec3<DualI> x;
    for (int d = 0; d < 3; ++d) x[d] = DualI::variable(b[static_cast<std::size_t>(d)], d);
    const LegGram<DualI> over = mech.legs(x);
    const Point m = mid(b);
    const LegGram<Interval> at = mech.legs(Vec3<Interval>{Interval(m[0]), Interval(m[1]), Interval(m[2])});
    std::array<Interval, 3> clearance;
    for (std::size_t q = 0; q < 3; ++q) {
      Interval c = at.clearance[q];
      for (std::size_t d = 0; d < 3; ++d) c = c + over.clearance[q].d[d] * (b[d] - Interval(m[d]));
      clearance[q] = intersect(c, over.clearance[q].v);
    }
    bool inside = true;
    for (const Interval& c : clearance) {
      if (is_empty(c) || c.sup() < 0.0) return Reach::Outside;
      if (!(c.inf() >= 0.0)) inside = false;
    }
    return inside ? Reach::Inside : Reach::Unknown;
  };
  const auto i = static_cast<std::size_t>(k);
  const auto bound = [&](const Box& b) { return upward ? b[i].sup() : -b[i].inf(); };
  struct Piece {
    double upper;
    Box box;
    bool inside;
  };
  const auto lower_first = [](const Piece& a, const Piece& b) { return a.upper < b.upper; };
  std::priority_queue<Piece, std::vector<Piece>, decltype(lower_first)> open(lower_first);
  double lower = -kInf;
  const auto consider = [&](const Box& b) {
    const Reach v = reach(b);
    if (v == Reach::Outside) return;
    open.push({bound(b), b, v == Reach::Inside});
    Point face = mid(b);
    face[i] = upward ? b[i].sup() : b[i].inf();
    if (reach(thin_box(face)) == Reach::Inside) lower = std::max(lower, upward ? face[i] : -face[i]);
  };
  consider(region);
  std::size_t spent = 1;
  while (!open.empty() && spent < budget && !(open.top().upper - lower <= accuracy)) {
    const Piece top = open.top();
    if (top.inside) {
      lower = std::max(lower, top.upper);
      break;
    }
    open.pop();
    for (const Box& half : bisect(top.box, widest_coordinate(top.box, dim))) consider(half);
    spent += 2;
  }
  const double upper = open.empty() ? lower : std::max(lower, open.top().upper);
  return upward ? Bracket{lower, upper} : Bracket{-upper, -lower};
}

// The overall size S: the longest side of the bounding box of the reach
// within the task's region (x and y for a planar machine), bracketed from
// each coordinate's extents.
Bracket overall_size(const Scenario& s, std::array<std::array<Bracket, 2>, 3>& box) {
  const Box region = task_region(s);
  double scale = 0.0;
  for (int k = 0; k < s.dimension; ++k) scale = std::max(scale, width(region[static_cast<std::size_t>(k)]));
  const double accuracy = 1e-6 * scale;
  Bracket size{0.0, 0.0};
  for (int k = 0; k < s.dimension; ++k) {
    const auto i = static_cast<std::size_t>(k);
    box[i][0] = reach_extent(*s.model, region, s.dimension, k, false, accuracy);
    box[i][1] = reach_extent(*s.model, region, s.dimension, k, true, accuracy);
    // side = max - min
    size.lo = std::max(size.lo, rounding::sub_down(box[i][1].lo, box[i][0].hi));
    size.hi = std::max(size.hi, rounding::sub_up(box[i][1].hi, box[i][0].lo));
  }
  return size;
}

PaveResult pave_machine(const Scenario& s, const CompareParams& c) {
  PaveOptions options;
  options.accuracy = c.pave_accuracy.value.inf();
  options.region = task_region(s);
  options.threads = s.task.threads;
  options.time_limit = s.task.time_limit;
  options.max_memory = max_memory_of(s);
  if (s.task.peel) options.peel = *s.task.peel;
  if (s.task.refresh_final) options.refresh_final = *s.task.refresh_final;
  if (s.task.forecast) options.forecast = *s.task.forecast;
  options.stop = &interrupt_flag();
  return pave(*s.model, solver_criteria(s), options);
}

MachineResult run_machine(const TaskContext& ctx, const Scenario& s, const CompareParams& c, std::size_t n,
                          std::size_t count) {
  MachineResult m;
  m.scenario = &s;
  m.name = s.model->name();
  const std::string label = fmt::format("compare {}/{} ({}): ", n + 1, count, m.name);
  m.solved = finish_solve(s, solve_certified(ctx, s, label));
  m.paving = pave_machine(s, c);
  m.own_length = one_leg_length(s);
  m.revolute = s.machine.actuation == Actuation::Revolute;
  m.scale = Interval(1.0);
  if (c.normalise == "leg_length") m.scale = *m.own_length;
  if (c.normalise == "overall_size") {
    m.overall_size = overall_size(s, m.reach_box);
    m.scale = Interval(m.overall_size->lo, m.overall_size->hi);
  }
  const LargestCubeResult& r = m.solved.search;
  const int dim = s.dimension;
  m.edge = Bracket{r.edge, r.edge_upper};
  m.edge_over_l = divided(*m.edge, m.scale);
  const Interval measure = m.paving.inner_volume;
  const Interval outer = m.paving.inner_volume + m.paving.boundary_volume + m.paving.unfinished_volume;
  m.measure = Bracket{measure.inf(), outer.sup()};
  Interval scale = m.scale * m.scale;
  if (dim == 3) scale = scale * m.scale;
  m.measure_over_l = divided(*m.measure, scale);
  if (!r.center) return m;
  const std::pair<Box, Box> boxes = compared_cube(r);
  const Box& cube = boxes.first;
  const Box& inner = boxes.second;
  m.cube = cube;
  m.psi_margin = psi_margin(s, m, inner, dim);
  // Over the square for a planar machine: they do not depend on z.
  const auto box_dim = dim;
  constexpr double kDetAccuracy = 1e-4;
  // The Gram form is A's and B's own rows for parallelogram legs on rails
  // (the machines with leg cylinders) and for the Delta (its forearms
  // c_i - e_i, models/delta.hpp); the 3-UPU's model scales row i by
  // 1 / rho_i (models/tsai_3upu.hpp), so its determinants would not be the
  // velocity equation's: left out.
  std::optional<std::array<Interval, 3>> b_bound_sq;
  if (!s.machine.cylinders.empty()) b_bound_sq = s.model->length_squared();
  if (s.mechanism.preset == "delta") {
    const Interval fa = s.mechanism.forearm_length->value * s.mechanism.arm_length->value;
    b_bound_sq = std::array<Interval, 3>{sqr(fa), sqr(fa), sqr(fa)};
  }
  if (b_bound_sq) {
    m.det_a = minimum_over(cube, inner, box_dim, [&](const Box& b) { return det_a_over(*s.model, b); }, kDetAccuracy);
    m.det_b = minimum_over(cube, inner, box_dim, [&](const Box& b) { return det_b_over(*s.model, *b_bound_sq, b); },
                           kDetAccuracy);
  }
  // A tan(theta / 2) or a length: the accuracy of its ends.
  const double stroke_accuracy = m.revolute ? 1e-6 : 1e-5 * (c.normalise == "leg_length" ? mid(m.scale) : 1.0);
  Bracket most{0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    // A planar machine's cube adds z, which its actuators follow: over
    // the cube, not the square, so its z stroke is in the bracket.
    const auto k = static_cast<std::size_t>(i);
    m.strokes[k] = stroke_over(*s.model, cube, inner, 3, i, stroke_accuracy, m.revolute);
    if (dim == 2) {
      Box square = cube, square_inner = inner;
      square[2] = square_inner[2] = Interval(0.0);
      m.square_strokes[k] = stroke_over(*s.model, square, square_inner, 2, i, stroke_accuracy, m.revolute);
    }
    most.lo = std::max(most.lo, m.strokes[k]->lo);
    most.hi = std::max(most.hi, m.strokes[k]->hi);
  }
  m.max_stroke_over_edge = divided(most, Interval(r.edge));
  return m;
}

// One row of the table: each machine's bracket, and the winner when one
// bracket lies beyond every other's.
struct Row {
  std::string key;    // the JSON and CSV name
  std::string title;  // in the summary
  bool larger_better = true;
  std::vector<std::optional<Bracket>> values;
  std::string verdict;                // a machine's name, "not separated" or "not comparable (...)"
  std::optional<std::size_t> winner;
};

void judge(Row& row, const std::vector<MachineResult>& machines, const std::string& incomparable = "") {
  if (!incomparable.empty()) {
    row.verdict = "not comparable (" + incomparable + ")";
    return;
  }
  for (const auto& v : row.values) {
    if (!v) {
      row.verdict = "not comparable (not known for every machine)";
      return;
    }
  }
  for (std::size_t i = 0; i < row.values.size(); ++i) {
    bool beyond = true;
    for (std::size_t j = 0; j < row.values.size() && beyond; ++j) {
      if (i == j) continue;
      beyond = row.larger_better ? row.values[i]->lo > row.values[j]->hi : row.values[i]->hi < row.values[j]->lo;
    }
    if (beyond) {
      row.winner = i;
      row.verdict = machines[i].name;
      return;
    }
  }
  row.verdict = "not separated";
}

std::vector<Row> table_rows(const std::vector<MachineResult>& machines, const CompareParams& c) {
  const bool normalised = c.normalise == "leg_length";
  const bool sized = c.normalise == "overall_size";
  bool same_dimension = true, same_actuation = true;
  for (const MachineResult& m : machines) {
    same_dimension = same_dimension && m.scenario->dimension == machines[0].scenario->dimension;
    same_actuation = same_actuation && m.revolute == machines[0].revolute;
  }
  const auto pick = [&](auto member) {
    std::vector<std::optional<Bracket>> out;
    for (const MachineResult& m : machines) out.push_back(m.*member);
    return out;
  };
  std::vector<Row> rows;
  rows.push_back({"edge", "cube edge (a planar machine's square, extruded)", true, pick(&MachineResult::edge), "", {}});
  rows.push_back({sized ? "edge_over_S" : "edge_over_L",
                  normalised ? "edge / L" : sized ? "edge / S (overall size)" : "edge (normalise = none)", true,
                  pick(&MachineResult::edge_over_l), "", {}});
  rows.push_back({"dextrous_measure", normalised ? "dextrous volume / L^3 (area / L^2 if planar)"
                                      : sized    ? "dextrous volume / S^3 (area / S^2 if planar)"
                                                 : "dextrous volume (area if planar)",
                  true, pick(&MachineResult::measure_over_l), "", {}});
  rows.push_back({"max_stroke_over_edge", "largest stroke / edge", false, pick(&MachineResult::max_stroke_over_edge),
                  "", {}});
  rows.push_back({"det_a_min", "min |det A| / L^3 over the cube", true, pick(&MachineResult::det_a), "", {}});
  rows.push_back({"det_b_min", "min |det B| / L^3 over the cube", true, pick(&MachineResult::det_b), "", {}});
  rows.push_back({"psi_margin_min", "min psi margin over the cube", true, pick(&MachineResult::psi_margin), "", {}});
  for (Row& row : rows) {
    std::string incomparable;
    if (row.key == "dextrous_measure" && !same_dimension) incomparable = "a volume against an area";
    // A Delta's stroke is an angle and its psi a length per radian.
    if (row.key == "max_stroke_over_edge" && !same_actuation) incomparable = "an angle against a length";
    if (row.key == "psi_margin_min" && !same_actuation) incomparable = "psi in length per radian against a ratio";
    judge(row, machines, incomparable);
  }
  return rows;
}

nlohmann::json machine_json(const MachineResult& m, const CompareParams& c, LocalSolver local) {
  const Scenario& s = *m.scenario;
  const LargestCubeResult& r = m.solved.search;
  nlohmann::json out;
  out["name"] = m.name;
  out["preset"] = s.mechanism.preset;
  out["dimension"] = s.dimension;
  out["edge"] = r.edge;
  out["edge_upper"] = bound_json(r.edge_upper);
  out["center"] = point_json(r.center, s.dimension);
  out["termination"] = to_string(r.termination);
  out["leg_length"] = m.own_length ? to_json(*m.own_length) : nlohmann::json(nullptr);
  out["normalised_by"] = to_json(m.scale);
  if (m.overall_size) {
    nlohmann::json box = nlohmann::json::array();
    for (int k = 0; k < s.dimension; ++k) {
      const auto& e = m.reach_box[static_cast<std::size_t>(k)];
      box.push_back({{"min", bracket_json(e[0])}, {"max", bracket_json(e[1])}});
    }
    out["overall_size"] = bracket_json(m.overall_size);
    out["reach_box"] = box;
  }
  out[c.normalise == "overall_size" ? "edge_over_S" : "edge_over_L"] = bracket_json(m.edge_over_l);
  const char* measure = s.dimension == 2 ? "dextrous_area" : "dextrous_volume";
  out[measure] = bracket_json(m.measure);
  const char* per = c.normalise == "overall_size" ? "_over_S" : "_over_L";
  out[std::string(measure) + per + (s.dimension == 2 ? "2" : "3")] = bracket_json(m.measure_over_l);
  out["paving"] = {{"accuracy", nearest_double(c.pave_accuracy)},
                   {"termination", to_string(m.paving.termination)},
                   {"inner", to_json(m.paving.inner_volume)},
                   {"boundary", to_json(m.paving.boundary_volume)},
                   {"unfinished", to_json(m.paving.unfinished_volume)}};
  nlohmann::json strokes = nlohmann::json::array(), per_edge = nlohmann::json::array();
  for (const auto& b : m.strokes) {
    strokes.push_back(bracket_json(b));
    per_edge.push_back(b ? bracket_json(divided(*b, Interval(r.edge))) : nlohmann::json(nullptr));
  }
  out["strokes"] = strokes;
  // The Delta's actuators turn: theta_i's range over the cube, in rad.
  out["stroke_unit"] = m.revolute ? "rad" : "length";
  out["stroke_over_edge"] = per_edge;
  out["max_stroke_over_edge"] = bracket_json(m.max_stroke_over_edge);
  if (s.dimension == 2) {
    nlohmann::json square = nlohmann::json::array();
    for (const auto& b : m.square_strokes) square.push_back(bracket_json(b));
    out["square_strokes"] = square;
    out["cube"] = {{"certified", "the certified square extruded over z in [0, edge]: the criterion does not "
                                 "depend on z, so every point of it is dextrous"},
                   {"z", {0.0, r.edge}},
                   {"z_stroke_added", r.edge}};
  } else {
    out["cube"] = {{"certified", "the certified cube"}};
  }
  out["binding"] = m.solved.binding ? nlohmann::json(m.solved.binding->constraint) : nlohmann::json(nullptr);
  if (m.det_a) {
    // What each determinant is divided by: the product of its rows' largest norms (Hadamard).
    out["det_normalised_by"] = m.revolute ? nlohmann::json({{"det_a", "f^3"}, {"det_b", "(f a)^3"}})
                                          : nlohmann::json({{"det_a", "L_1 L_2 L_3"}, {"det_b", "L_1 L_2 L_3"}});
  }
  out["det_a_min"] = bracket_json(m.det_a);
  out["det_b_min"] = bracket_json(m.det_b);
  out["psi_margin_min"] = bracket_json(m.psi_margin);
  out["largest_cube"] = cube_json(s, m.solved, local);
  return out;
}

std::string csv_cell(const std::optional<Bracket>& b, bool upper) {
  if (!b) return "";
  return fmt::format("{:.17g}", upper ? b->hi : b->lo);
}

std::string csv_text(const std::vector<MachineResult>& machines, const std::vector<Row>& rows) {
  std::string out = "name,preset,dimension,edge,edge_upper";
  for (const Row& row : rows) {
    if (row.key == "edge") continue;
    out += "," + row.key + "_lo," + row.key + "_hi";
  }
  out += ",binding,termination\n";
  for (std::size_t i = 0; i < machines.size(); ++i) {
    const MachineResult& m = machines[i];
    const LargestCubeResult& r = m.solved.search;
    // A name is a label (read_label): no comma or quote to escape, but
    // quoted all the same so that any CSV reader keeps it one field.
    out += fmt::format("\"{}\",{},{},{:.17g},{:.17g}", m.name, m.scenario->mechanism.preset, m.scenario->dimension,
                       r.edge, r.edge_upper);
    for (const Row& row : rows) {
      if (row.key == "edge") continue;
      // fmt, not "," + std::string: GCC 12 at -O3 warns (-Wrestrict, a false positive) on that here.
      out += fmt::format(",{},{}", csv_cell(row.values[i], false), csv_cell(row.values[i], true));
    }
    out += fmt::format(",{},{}\n", m.solved.binding ? m.solved.binding->constraint : "", to_string(r.termination));
  }
  return out;
}

void draw_compare_figure(const TaskContext& ctx, const std::vector<MachineResult>& machines) {
  if (ctx.figures == nullptr || !ctx.figures->wants(figures::FigureFormat::Svg)) return;
  std::vector<figures::ComparePanel> panels;
  for (const MachineResult& m : machines) {
    figures::ComparePanel p;
    const figures::FigureInfo info = figures::figure_info(*m.scenario);
    p.title = m.name + (m.scenario->dimension == 2 ? " (x-y, planar)" : "");
    p.paving = &m.paving;
    p.dimension = m.scenario->dimension;
    p.cube = cube_figure(m.solved.search);
    p.cylinders = info.cylinders;
    p.unit = info.unit;
    panels.push_back(std::move(p));
  }
  const Scenario& s = *machines[0].scenario;
  ctx.figures->set(figures::FigureFormat::Svg,
                   figures::compare_svg(panels, fmt::format("dextrous workspaces at the same scale, \u03c8 \u2208 [{}, {}]; "
                                                            "paving accuracy {}",
                                                            s.criteria.psi_min.literal, s.criteria.psi_max.literal,
                                                            ctx.scenario.compare->pave_accuracy.literal)));
}

bool limited(Termination t) {
  return t == Termination::TimeLimit || t == Termination::BoxLimit || t == Termination::MemoryLimit ||
         t == Termination::Interrupted;
}

// What a comparison refuses before it runs: tolerances, a leg length to
// normalise by that a machine lacks, a region no machine reaches.
void check_machines(const Scenario& s, const CompareParams& c, const std::vector<Scenario>& scenarios,
                    const std::string& where) {
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& m = scenarios[i];
    const std::string key = c.machines[i].key;
    if (const auto params = toleranced_parameters(m); !params.empty()) {
      throw ScenarioError(s.file, key, "a comparison does not take tolerances yet (" + params.front().first + " = " +
                                           params.front().second.literal + ")");
    }
    if (c.normalise == "leg_length" && !one_leg_length(m)) {
      throw ScenarioError(s.file, "compare.normalise",
                          "\"leg_length\" needs one leg length per machine, and " + key + " (" + m.model->name() +
                              ") has " +
                              (m.machine.actuation == Actuation::Revolute ? "arms and forearms"
                                                                          : "legs of different lengths") +
                              where + "; use compare.normalise = \"overall_size\" or \"none\"");
    }
    if (unreachable_region(m)) {
      throw ScenarioError(s.file, key, m.model->name() + ": " + unreachable_region(m)->why + where);
    }
  }
}

std::vector<MachineResult> run_machines(const TaskContext& ctx, const std::vector<Scenario>& scenarios,
                                        const CompareParams& c) {
  std::vector<MachineResult> machines;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    machines.push_back(run_machine(ctx, scenarios[i], c, i, scenarios.size()));
  }
  return machines;
}

void print_comparison(const TaskContext& ctx, const CompareParams& c, const std::vector<MachineResult>& machines,
                      const std::vector<Row>& rows) {
  for (std::size_t i = 0; i < machines.size(); ++i) {
    const MachineResult& m = machines[i];
    const LargestCubeResult& r = m.solved.search;
    const int dim = m.scenario->dimension;
    fmt::print(ctx.report, "  {} ({}): {}, edge {} (none above {}), centre {}, {}; limited by {}\n",
               c.machines[i].key, m.name, dim == 2 ? "certified square, extruded over z in [0, edge]" : "certified cube",
               fixed_down(r.edge, 6), fixed_up(r.edge_upper, 6),
               point_text(r.center, dim), to_string(r.termination),
               m.solved.binding ? m.solved.binding->constraint : std::string("-"));
    if (m.overall_size) {
      fmt::print(ctx.report, "    overall size S {} (the longest side of the box bounding the points its legs "
                             "reach)\n", bracket_text(m.overall_size, 6));
    }
    const char* unit = m.revolute ? " (theta_i, rad)" : "";
    if (dim == 2 && m.strokes[0]) {
      fmt::print(ctx.report, "    strokes over the square {}, {}, {}; over the cube {}, {}, {} (z adds the edge){}\n",
                 bracket_text(m.square_strokes[0]), bracket_text(m.square_strokes[1]), bracket_text(m.square_strokes[2]),
                 bracket_text(m.strokes[0]), bracket_text(m.strokes[1]), bracket_text(m.strokes[2]), unit);
    } else if (m.strokes[0]) {
      fmt::print(ctx.report, "    strokes over the cube {}, {}, {}{}\n", bracket_text(m.strokes[0]),
                 bracket_text(m.strokes[1]), bracket_text(m.strokes[2]), unit);
    }
  }
  std::size_t title_width = 0, cell_width = 0;
  for (const Row& row : rows) {
    title_width = std::max(title_width, row.title.size());
    for (const auto& v : row.values) cell_width = std::max(cell_width, bracket_text(v).size());
  }
  for (const MachineResult& m : machines) cell_width = std::max(cell_width, m.name.size());
  std::string head = fmt::format("  {:<{}}", "", title_width);
  for (const MachineResult& m : machines) head += fmt::format("  {:<{}}", m.name, cell_width);
  fmt::print(ctx.report, "{}  winner\n", head);
  for (const Row& row : rows) {
    std::string line = fmt::format("  {:<{}}", row.title, title_width);
    for (const auto& v : row.values) line += fmt::format("  {:<{}}", bracket_text(v), cell_width);
    fmt::print(ctx.report, "{}  {}\n", line, row.verdict);
  }
  std::string bindings;
  for (const MachineResult& m : machines) {
    bindings += (bindings.empty() ? "" : ", ") + m.name + ": " +
                (m.solved.binding ? m.solved.binding->constraint : std::string("-"));
  }
  fmt::print(ctx.report, "  binding constraint (double precision, at a point proven outside W): {}\n", bindings);
}

// One comparison's results: the machines, the rows and how it ended.
nlohmann::json comparison_json(const TaskContext& ctx, const CompareParams& c,
                               const std::vector<MachineResult>& machines, const std::vector<Row>& rows,
                               Termination& worst) {
  nlohmann::json out;
  nlohmann::json list = nlohmann::json::array(), mechanisms = nlohmann::json::array();
  worst = Termination::Converged;
  for (const MachineResult& m : machines) {
    nlohmann::json j = machine_json(m, c, ctx.flags.local);
    mechanisms.push_back(result_header(*m.scenario, "largest_cube")["mechanism"]);
    list.push_back(std::move(j));
    if (limited(m.solved.search.termination)) worst = m.solved.search.termination;
    if (limited(m.paving.termination) && !limited(worst)) worst = m.paving.termination;
  }
  out["mechanism"] = mechanisms;
  out["machines"] = list;
  nlohmann::json table = nlohmann::json::array();
  for (const Row& row : rows) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& v : row.values) values.push_back(bracket_json(v));
    table.push_back({{"row", row.key},
                     {"title", row.title},
                     {"better", row.larger_better ? "larger" : "smaller"},
                     {"values", values},
                     {"winner", row.winner ? nlohmann::json(machines[*row.winner].name) : nlohmann::json(nullptr)},
                     {"verdict", row.verdict}});
  }
  out["rows"] = table;
  out["termination"] = to_string(worst);
  return out;
}

// ---- a comparison over a parameter ([compare] with [sweep]) ----

// The swept parameters as the table, the CSV and the figure name them.
std::vector<SweepAxis> sweep_axes(const SweepParams& sweep) {
  if (sweep.is_map()) return sweep.axes;
  return {SweepAxis{sweep.parameter, sweep.key, sweep.offsets, sweep.given, sweep.values}};
}

// Point n's position on each axis, the last axis fastest (sweep_point()).
std::vector<std::size_t> grid_position(const std::vector<SweepAxis>& axes, std::size_t n) {
  std::vector<std::size_t> at(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    at[k] = n % axes[k].values.size();
    n /= axes[k].values.size();
  }
  return at;
}

// "compare.machines[1].mechanism.base_radius (uranesx)": which machine a
// parameter is, for the summary and the figure; a shared one as it is.
std::string axis_label(const std::string& parameter, const std::vector<Scenario>& machines) {
  const std::string prefix = "compare.machines[";
  if (parameter.rfind(prefix, 0) != 0) return parameter + " (every machine)";
  const std::size_t i = std::stoul(parameter.substr(prefix.size()));
  return parameter + " (" + (i < machines.size() ? machines[i].model->name() : std::string("?")) + ")";
}

void draw_compare_sweep_figure(const TaskContext& ctx, const std::vector<SweepAxis>& axes,
                               const std::vector<std::vector<MachineResult>>& points, const std::string& ylabel,
                               const std::string& xlabel) {
  if (ctx.figures == nullptr || !ctx.figures->wants(figures::FigureFormat::Svg)) return;
  std::vector<figures::CompareSweepSeries> series(points.front().size());
  std::vector<double> xs;
  for (std::size_t n = 0; n < points.size(); ++n) {
    xs.push_back(nearest_double(axes[0].given[n]));
    for (std::size_t i = 0; i < points[n].size(); ++i) {
      const MachineResult& m = points[n][i];
      series[i].name = m.name;
      const std::optional<Bracket>& b = m.edge_over_l;
      series[i].brackets.push_back(b ? std::optional<std::array<double, 2>>({b->lo, b->hi}) : std::nullopt);
    }
  }
  const Scenario& s = ctx.scenario;
  ctx.figures->set(figures::FigureFormat::Svg,
                   figures::compare_sweep_svg(xs, series,
                                              fmt::format("{} of each machine (certified brackets), \u03c8 \u2208 "
                                                          "[{}, {}]",
                                                          ylabel, s.criteria.psi_min.literal,
                                                          s.criteria.psi_max.literal),
                                              xlabel, ylabel));
}

nlohmann::json run_compare_sweep(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  const CompareParams& c = *s.compare;
  const SweepParams& sweep = *s.sweep;
  if (ctx.figures != nullptr && ctx.figures->wants(figures::FigureFormat::Svg) && sweep.is_map()) {
    throw ScenarioError(s.file, "--svg", "a comparison over a design map ([[sweep.axes]]) draws no figure yet; "
                                         "compare over one parameter (sweep.parameter) for its figure");
  }
  const std::vector<std::vector<Scenario>> scenarios = compare_sweep_points(s);
  const std::vector<SweepAxis> axes = sweep_axes(sweep);
  for (std::size_t n = 0; n < scenarios.size(); ++n) {
    std::string where;
    const std::vector<std::size_t> at = grid_position(axes, n);
    for (std::size_t k = 0; k < axes.size(); ++k) {
      where += (where.empty() ? " (at " : ", ") + axes[k].parameter + " = " + axes[k].values[at[k]].literal;
    }
    check_machines(s, c, scenarios[n], where + ")");
  }
  const auto start = std::chrono::steady_clock::now();
  std::string axis_names;
  std::vector<std::string> swept;
  for (const SweepAxis& a : axes) swept.push_back(a.parameter);
  for (const SweepAxis& a : axes) axis_names += (axis_names.empty() ? "" : ", ") + axis_label(a.parameter, scenarios[0]);
  fmt::print(ctx.report, "dexcube compare over {} ({} points): {} machines, {}, accuracy {}, paving accuracy {}, "
                         "normalise = {}\n",
             axis_names, scenarios.size(), c.machines.size(), psi_range_text(s, swept), s.task.accuracy->literal,
             c.pave_accuracy.literal, c.normalise);
  std::vector<std::vector<MachineResult>> results;
  std::vector<std::vector<Row>> tables;
  nlohmann::json points = nlohmann::json::array();
  std::vector<CsvAxis> csv_axes;
  for (const SweepAxis& a : axes) csv_axes.push_back({a.parameter, a.offsets});
  std::string csv;
  Termination worst = Termination::Converged;
  for (std::size_t n = 0; n < scenarios.size(); ++n) {
    if (interrupt_flag().load()) break;
    const std::vector<std::size_t> at = grid_position(axes, n);
    std::string heading;
    nlohmann::json parameters = nlohmann::json::array();
    std::vector<const Real*> values, given;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const Real& v = axes[k].values[at[k]];
      heading += (heading.empty() ? "" : ", ") + axes[k].parameter + " = " + v.literal;
      if (axes[k].offsets) heading += " (offset " + axes[k].given[at[k]].literal + ")";
      nlohmann::json p = {{"parameter", axes[k].parameter}, {"value", nearest_double(v)}, {"literal", v.literal}};
      if (axes[k].offsets) {
        p["offset"] = nearest_double(axes[k].given[at[k]]);
        p["offset_literal"] = axes[k].given[at[k]].literal;
      }
      parameters.push_back(std::move(p));
      values.push_back(&v);
      given.push_back(&axes[k].given[at[k]]);
    }
    fmt::print(ctx.report, " point {}/{}: {}\n", n + 1, scenarios.size(), heading);
    results.push_back(run_machines(ctx, scenarios[n], c));
    tables.push_back(table_rows(results.back(), c));
    print_comparison(ctx, c, results.back(), tables.back());
    Termination t = Termination::Converged;
    nlohmann::json point = comparison_json(ctx, c, results.back(), tables.back(), t);
    if (limited(t)) worst = t;
    point["parameters"] = parameters;
    points.push_back(std::move(point));
    // One CSV row per machine, after the point's parameter columns.
    const std::string cells = csv_axis_cells(csv_axes, values, given);
    const std::string table = csv_text(results.back(), tables.back());
    std::size_t line = table.find('\n') + 1;
    if (csv.empty()) csv = csv_axis_header(csv_axes) + table.substr(0, line);
    while (line < table.size()) {
      const std::size_t next = table.find('\n', line) + 1;
      csv += cells + table.substr(line, next - line);
      line = next;
    }
  }
  // The summary table: each row's winner at each point.
  if (!tables.empty()) {
    const std::vector<Row>& first = tables.front();
    fmt::print(ctx.report, " winners over the sweep (a machine only where its bracket lies beyond every other's):\n");
    for (std::size_t row = 0; row < first.size(); ++row) {
      std::string line = fmt::format("  {}:", first[row].title);
      for (std::size_t n = 0; n < tables.size(); ++n) line += (n ? "; " : " ") + tables[n][row].verdict;
      fmt::print(ctx.report, "{}\n", line);
    }
  }
  if (results.size() < scenarios.size()) {
    fmt::print(ctx.report, "  interrupted: {} of {} points run\n", results.size(), scenarios.size());
    worst = Termination::Interrupted;
  }
  fmt::print(ctx.report, "  every bracket is certified; a winner is named only when its bracket lies beyond "
                         "every other's\n");
  nlohmann::json out = result_header(s, "compare");
  nlohmann::json parameters = nlohmann::json::array();
  for (const SweepAxis& a : axes) parameters.push_back(a.parameter);
  out["sweep"] = {{"parameters", parameters}, {"points", scenarios.size()}};
  out["points"] = points;
  out["normalise"] = c.normalise;
  out["termination"] = to_string(worst);
  out["stats"] = {{"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  if (ctx.csv != nullptr) *ctx.csv = csv;
  if (!results.empty()) {
    const std::string ylabel = c.normalise == "leg_length"     ? "edge / L"
                               : c.normalise == "overall_size" ? "edge / S"
                                                               : "edge";
    const SweepAxis& a = axes[0];
    draw_compare_sweep_figure(ctx, axes, results, ylabel,
                              (a.offsets ? "offset of " : "") + axis_label(a.parameter, scenarios[0]));
  }
  // One bundle: every point's machines' largest-cube certificates, point
  // by point, each a row of its own (docs/certificate.md).
  if (ctx.certificate != nullptr) {
    // Every machine at every point (claims.points), the rows those run
    // (fewer after an interrupt).
    std::vector<Scenario> rows;
    std::vector<LargestCubeResult> cubes;
    for (std::size_t n = 0; n < scenarios.size(); ++n) {
      for (std::size_t i = 0; i < scenarios[n].size(); ++i) {
        rows.push_back(scenarios[n][i]);
        if (n < results.size()) cubes.push_back(results[n][i].solved.search);
      }
    }
    *ctx.certificate = bundle_certificate(s, "compare_sweep", rows, cubes);
  }
  return out;
}

}  // namespace

nlohmann::json run_compare(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  const CompareParams& c = *s.compare;
  if (ctx.flags.sampling) {
    throw ScenarioError(s.file, "task.kind", "a comparison runs the certified solver only; drop --method sampling");
  }
  if (s.sweep) return run_compare_sweep(ctx);
  const std::vector<Scenario> scenarios = compare_machines(s);
  check_machines(s, c, scenarios, "");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<MachineResult> machines = run_machines(ctx, scenarios, c);
  const std::vector<Row> rows = table_rows(machines, c);

  fmt::print(ctx.report, "dexcube compare: {} machines, {}, accuracy {}, paving accuracy {}, normalise = {}\n",
             machines.size(), psi_range_text(s, {}), s.task.accuracy->literal,
             c.pave_accuracy.literal, c.normalise);
  print_comparison(ctx, c, machines, rows);
  fmt::print(ctx.report, "  every bracket is certified; a winner is named only when its bracket lies beyond "
                         "every other's\n");

  nlohmann::json out = result_header(s, "compare");
  Termination worst = Termination::Converged;
  const nlohmann::json fields = comparison_json(ctx, c, machines, rows, worst);
  for (const auto& [k, v] : fields.items()) out[k] = v;
  out["normalise"] = c.normalise;
  out["stats"] = {{"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  if (ctx.csv != nullptr) *ctx.csv = csv_text(machines, rows);
  draw_compare_figure(ctx, machines);
  // One bundle: each machine's largest-cube certificate, a row of its own
  // (the cube rows of the table: edge and edge_upper; the other rows'
  // brackets are not in it, docs/certificate.md).
  if (ctx.certificate != nullptr) {
    std::vector<LargestCubeResult> results;
    for (const MachineResult& m : machines) results.push_back(m.solved.search);
    *ctx.certificate = bundle_certificate(s, "compare", scenarios, results);
  }
  return out;
}

}  // namespace dexcube::scenarios
