#include "dexcube/local/local_search.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "nlp.hpp"

namespace dexcube::local {
namespace {

constexpr double kOutside = -50.0;
// Constraint violation accepted from the subproblem solver (Ipopt stops a
// few 1e-9 outside); certification starts well below the local optimum.
constexpr double kFeasible = 1e-8;

NlpSolution solve(const NlpProblem& problem, std::vector<double> x0, Backend backend) {
  return backend == Backend::Ipopt ? solve_with_ipopt(problem, std::move(x0))
                                   : solve_with_nlopt(problem, std::move(x0));
}

// The relative points {-1, 0, 1}^dim (or {-1, -1/2, 0, 1/2, 1}^dim).
std::vector<Point> grid(int dim, int per_axis) {
  std::vector<Point> out;
  int total = 1;
  for (int k = 0; k < dim; ++k) total *= per_axis;
  for (int i = 0; i < total; ++i) {
    Point s{0.0, 0.0, 0.0};
    int r = i;
    for (int k = 0; k < dim; ++k) {
      s[k] = -1.0 + 2.0 * (r % per_axis) / (per_axis - 1);
      r /= per_axis;
    }
    out.push_back(s);
  }
  return out;
}

// psi_max / psi_min above which the searches look for the thin wall of
// points beyond psi_max along a parallel singularity (about 1/psi_max
// thick, relative to the workspace): a descent of g_lo alone in
// worst_point(), and a worst-point search besides the grid in the local
// solve's test of a cube. Below it (the shipped scenarios have 4) the grid
// and the usual descents see the wall, and the extra descents would only
// cost time (3x for the Delta under a 40 degree passive limit).
constexpr double kThinWallRatio = 100.0;

bool thin_walls(const Criteria& criteria) {
  return mid(criteria.psi_max) > kThinWallRatio * mid(criteria.psi_min);
}

}  // namespace

Criteria model_criteria(const Criteria& criteria) {
  Criteria out = criteria;
  // Well above psi_min, whatever its scale.
  const double cap = std::max(kModelPsiMax, 16.0 * mid(criteria.psi_min));
  if (mid(criteria.psi_max) > cap) out.psi_max = Interval(cap);
  return out;
}

SmoothMargins smooth_margins(const Mechanism& mech, const Criteria& criteria, const Point& p) {
  SmoothMargins out;
  const Vec3<DualD> x{DualD::variable(p[0], 0), DualD::variable(p[1], 1), DualD::variable(p[2], 2)};
  const LegGram<DualD> legs = mech.legs(x);
  int worst = 0;
  for (int i = 1; i < 3; ++i) {
    if (legs.clearance[i].v < legs.clearance[worst].v) worst = i;
  }
  const int dim = mech.dimension();
  if (!(legs.clearance[worst].v > 0.0)) {
    for (int j = 0; j < 2; ++j) {
      out.g[j] = kOutside + legs.clearance[worst].v;
      for (int k = 0; k < dim; ++k) out.gradient[j][k] = legs.clearance[worst].d[k];
    }
    return out;
  }
  const auto lsq = mech.length_squared();
  // M = |B|^{-1} A A^T |B|^{-1}, eigenvalues 1/psi_i^2 (criterion.hpp).
  std::array<DualD, 3> inv_eta;
  for (int i = 0; i < 3; ++i) inv_eta[i] = DualD(1) / sqrt(legs.clearance[i]);
  DualD m[3][3];
  for (int i = 0; i < 3; ++i) m[i][i] = DualD(mid(lsq[i])) * inv_eta[i] * inv_eta[i];
  const int pair[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int q = 0; q < 3; ++q) {
    const int i = pair[q][0], j = pair[q][1];
    m[i][j] = m[j][i] = legs.gram[q] * inv_eta[i] * inv_eta[j];
  }
  Eigen::Matrix3d mv;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) mv(i, j) = m[i][j].v;
  }
  // Closed form for 3x3: several times faster than the iterative solver,
  // and accurate enough for a local search.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(mv);
  const double psi_min = mid(criteria.psi_min), psi_max = mid(criteria.psi_max);
  const double log_lo = -2.0 * std::log(psi_max), log_hi = -2.0 * std::log(psi_min);
  const int which[2] = {0, 2};  // lambda_min for g_lo, lambda_max for g_hi
  for (int j = 0; j < 2; ++j) {
    const double lambda = eig.eigenvalues()[which[j]];
    const Eigen::Vector3d v = eig.eigenvectors().col(which[j]);
    if (!(lambda > 0.0)) {  // singular A: treat like leaving the workspace
      out.g[j] = kOutside;
      continue;
    }
    // Simple eigenvalue with unit eigenvector v: d lambda = v^T dM v.
    Point d{0.0, 0.0, 0.0};
    for (int k = 0; k < dim; ++k) {
      double s = 0.0;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) s += v[a] * v[b] * m[a][b].d[k];
      }
      d[k] = s / lambda;
    }
    if (j == 0) {
      out.g[0] = std::log(lambda) - log_lo;
      out.gradient[0] = d;
    } else {
      out.g[1] = log_hi - std::log(lambda);
      out.gradient[1] = {-d[0], -d[1], -d[2]};
    }
  }
  return out;
}

MarginRows constraint_rows(const Mechanism& mech, const Criteria& criteria, const Point& p) {
  MarginRows out;
  for_each_constraint(criteria, [&](const Constraint& c) { c.rows(mech, criteria, p, out); });
  return out;
}

namespace {

// margin_value() and, apart, the psi_max log-margin alone (g_lo of
// smooth_margins, or the outside value): where it dips, a parallel
// singularity may be near.
struct Margins {
  double all = 0.0;
  double lower = 0.0;
};

Margins margins(const Mechanism& mech, const Criteria& criteria, const Point& p) {
  const LegGram<double> legs = mech.legs(p);
  const double c_min = std::min({legs.clearance[0], legs.clearance[1], legs.clearance[2]});
  if (!(c_min > 0.0)) return {kOutside + c_min, kOutside + c_min};
  const auto lsq = mech.length_squared();
  Eigen::Matrix3d m;
  const Eigen::Vector3d inv_eta(1.0 / std::sqrt(legs.clearance[0]), 1.0 / std::sqrt(legs.clearance[1]),
                                1.0 / std::sqrt(legs.clearance[2]));
  m << mid(lsq[0]), legs.gram[0], legs.gram[1],  //
      legs.gram[0], mid(lsq[1]), legs.gram[2],   //
      legs.gram[1], legs.gram[2], mid(lsq[2]);
  m = inv_eta.asDiagonal() * m * inv_eta.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(m, Eigen::EigenvaluesOnly);
  const double l0 = eig.eigenvalues()[0], l2 = eig.eigenvalues()[2];
  if (!(l0 > 0.0)) return {kOutside, kOutside};
  const double log_lo = -2.0 * std::log(mid(criteria.psi_max));
  const double log_hi = -2.0 * std::log(mid(criteria.psi_min));
  const double lower = std::log(l0) - log_lo;
  const double psi_margin = std::min(lower, log_hi - std::log(l2));
  // Joint limits, relative to the first leg's length (only the sign and a
  // rough scale matter to the worst-point searches).
  const double joints = constraint_margin(mech, criteria, p);
  return {std::isfinite(joints) ? std::min(psi_margin, joints / std::sqrt(mid(lsq[0]))) : psi_margin, lower};
}

}  // namespace

double margin_value(const Mechanism& mech, const Criteria& criteria, const Point& p) {
  return margins(mech, criteria, p).all;
}

PencilInvariants pencil_invariants(const Mechanism& mech, const Criteria& criteria, const Point& p) {
  PencilInvariants out;
  const Vec3<DualD> x{DualD::variable(p[0], 0), DualD::variable(p[1], 1), DualD::variable(p[2], 2)};
  const LegGram<DualD> legs = mech.legs(x);
  const auto lsq = mech.length_squared();
  const int dim = mech.dimension();
  int worst = 0;
  for (int i = 1; i < 3; ++i) {
    if (legs.clearance[i].v / mid(lsq[i]) < legs.clearance[worst].v / mid(lsq[worst])) worst = i;
  }
  if (!(legs.clearance[worst].v > 0.0)) {
    // Outside a cylinder nothing is defined: a value below every feasible
    // one that falls towards the cylinder.
    for (int q = 0; q < 6; ++q) {
      out.e[q] = -1.0 + legs.clearance[worst].v / mid(lsq[worst]);
      for (int k = 0; k < dim; ++k) out.gradient[q][k] = legs.clearance[worst].d[k] / mid(lsq[worst]);
    }
    return out;
  }
  const double lo = 1.0 / (mid(criteria.psi_max) * mid(criteria.psi_max));
  const double hi = 1.0 / (mid(criteria.psi_min) * mid(criteria.psi_min));
  std::array<double, 3> lsq_d{mid(lsq[0]), mid(lsq[1]), mid(lsq[2])};
  // D P D with D = diag(1 / L_i): entries of order one whatever the scale.
  std::array<double, 3> scale{};
  for (int i = 0; i < 3; ++i) scale[i] = 1.0 / std::sqrt(lsq_d[i]);
  const Sym3<DualD> pencils[2] = {lower_pencil(legs, lsq_d, lo), upper_pencil(legs, lsq_d, hi)};
  for (int j = 0; j < 2; ++j) {
    const Sym3<DualD>& m = pencils[j];
    const DualD s01(scale[0] * scale[1]), s02(scale[0] * scale[2]), s12(scale[1] * scale[2]);
    const Sym3<DualD> n{m.a00 * DualD(scale[0] * scale[0]), m.a01 * s01, m.a02 * s02,
                        m.a11 * DualD(scale[1] * scale[1]), m.a12 * s12, m.a22 * DualD(scale[2] * scale[2])};
    // The coefficients of det(t I + P): all >= 0 iff P is semidefinite.
    const DualD e1 = n.a00 + n.a11 + n.a22;
    const DualD e2 = n.a00 * n.a11 - n.a01 * n.a01 + n.a00 * n.a22 - n.a02 * n.a02 + n.a11 * n.a22 - n.a12 * n.a12;
    const DualD e3 = det(n);
    const DualD* e[3] = {&e1, &e2, &e3};
    for (int q = 0; q < 3; ++q) {
      out.e[3 * j + q] = e[q]->v;
      for (int k = 0; k < dim; ++k) out.gradient[3 * j + q][k] = e[q]->d[k];
    }
  }
  return out;
}

WorstPoint worst_point(const Mechanism& mech, const Criteria& criteria, const Box& box,
                       Backend backend, bool fine, double good_enough, int descents) {
  const int dim = mech.dimension();
  WorstPoint best;
  best.margin = rounding::kInf;
  const Point c = mid(box);
  Point r{0.0, 0.0, 0.0};
  for (int k = 0; k < dim; ++k) r[k] = 0.5 * (box[k].sup() - box[k].inf());

  struct Start {
    double value;
    Point p;
    double lower;  // the psi_max log-margin alone
  };
  std::vector<Start> starts;
  for (const Point& s : grid(dim, fine ? 5 : 3)) {
    Point p = c;
    for (int k = 0; k < dim; ++k) {
      // the faces exactly, so that corners are the box's own corners
      p[k] = s[k] == -1.0 ? box[k].inf() : (s[k] == 1.0 ? box[k].sup() : c[k] + s[k] * r[k]);
    }
    const Margins v = margins(mech, criteria, p);
    ++best.evaluations;
    starts.push_back({v.all, p, v.lower});
    if (v.all < best.margin) best = {p, v.all, best.evaluations};
  }
  bool flat = true;
  for (int k = 0; k < dim; ++k) flat = flat && r[k] > 0.0;
  // A thin box, or a start already good enough, or already outside.
  if (!flat || best.margin < good_enough || best.margin <= kOutside + 1.0) return best;

  // One local descent of the margin that fails first at `start` (pencil j,
  // or the joint limit closest to failing), or of g_lo when `lower_only`.
  auto descend = [&](const Point& start, bool lower_only) {
    const SmoothMargins at = smooth_margins(mech, criteria, start);
    ++best.evaluations;
    const int j = lower_only || at.g[0] < at.g[1] ? 0 : 1;
    // A joint limit that is closer to failing than the pencils is descended
    // instead (joint index >= 0).
    int joint = -1;
    if (!lower_only) {
      const MarginRows jm = constraint_rows(mech, criteria, start);
      for (int n = 0; n < jm.count; ++n) {
        if (jm.g[n] < (joint < 0 ? at.g[j] : jm.g[joint])) joint = n;
      }
    }
    NlpProblem nlp;
    nlp.n = dim;
    for (int k = 0; k < dim; ++k) {
      nlp.lower.push_back(box[k].inf());
      nlp.upper.push_back(box[k].sup());
    }
    nlp.max_evaluations = 60;
    nlp.xtol_abs = 1e-13;
    Point base = c;
    std::size_t evals = 0;
    nlp.objective = [&](const double* x, double* grad) {
      Point p = base;
      for (int k = 0; k < dim; ++k) p[k] = x[k];
      ++evals;
      if (joint >= 0) {
        const MarginRows g = constraint_rows(mech, criteria, p);
        if (grad != nullptr) {
          for (int k = 0; k < dim; ++k) grad[k] = g.gradient[joint][k];
        }
        return g.g[joint];
      }
      const SmoothMargins g = smooth_margins(mech, criteria, p);
      if (grad != nullptr) {
        for (int k = 0; k < dim; ++k) grad[k] = g.gradient[j][k];
      }
      return g.g[j];
    };
    std::vector<double> x0(start.begin(), start.begin() + dim);
    const NlpSolution sol = solve(nlp, x0, backend);
    best.evaluations += evals;
    Point p = base;
    for (int k = 0; k < dim; ++k) p[k] = std::clamp(sol.x[k], box[k].inf(), box[k].sup());
    const double value = margin_value(mech, criteria, p);
    ++best.evaluations;
    if (value < best.margin) {
      best.point = p;
      best.margin = value;
    }
    return j == 0 && joint < 0;
  };

  // The start where psi_max is closest to failing, before the sort.
  std::size_t lowest = 0;
  for (std::size_t i = 1; i < starts.size(); ++i) {
    if (starts[i].lower < starts[lowest].lower) lowest = i;
  }
  const Point lowest_point = starts[lowest].p;
  std::stable_sort(starts.begin(), starts.end(),
                   [](const Start& a, const Start& b) { return a.value < b.value; });
  const int count = std::min<int>(descents, static_cast<int>(starts.size()));
  bool lowest_done = count == 0;  // the grid alone was asked for
  for (int t = 0; t < count; ++t) {
    const bool lower = descend(starts[t].p, false);
    lowest_done = lowest_done || (lower && starts[t].p == lowest_point);
  }
  // A cube across a parallel singularity (det A = 0) holds a wall of
  // points beyond psi_max, thin when psi_max is large, that the grid steps
  // over and that the descents from the lowest starts (often where psi_min
  // is nearly active) never reach. log lambda_min falls into the singular
  // surface from afar, so one descent of g_lo alone from the start where it
  // is lowest finds the wall when the cube crosses it.
  if (thin_walls(criteria) && !lowest_done && !(best.margin < good_enough)) descend(lowest_point, true);
  return best;
}

namespace {

// Membership constraints of the exchange subproblem, written two ways: the
// two log-eigenvalue margins (smooth where the extreme eigenvalues are
// simple) or the six pencil invariants (smooth everywhere).
enum class Formulation { Eigenvalues, Invariants };

// The exchange method from (c, h) with the relative points `relative`;
// returns the last cube and whether its worst point is dextrous.
LocalCube exchange_from(const Mechanism& mech, const Criteria& criteria, Point c, double h,
                        std::vector<Point> relative, double h_max, const LocalCubeOptions& options,
                        Formulation form) {
  const int dim = mech.dimension();
  const int pencil_rows = form == Formulation::Eigenvalues ? 2 : 6;
  const int joint_rows = constraint_rows(mech, criteria, c).count;
  const int per_point = pencil_rows + joint_rows;
  LocalCube out;
  for (int exchange = 0; exchange < options.max_exchanges; ++exchange) {
    if (options.deadline.passed()) break;
    NlpProblem nlp;
    nlp.n = dim + 1;
    nlp.m = per_point * static_cast<int>(relative.size());
    for (int k = 0; k < dim; ++k) {
      nlp.lower.push_back(options.region[k].inf());
      nlp.upper.push_back(options.region[k].sup());
    }
    nlp.lower.push_back(0.0);
    nlp.upper.push_back(h_max);
    nlp.max_evaluations = 200;
    nlp.xtol_abs = 1e-13;
    std::size_t evals = 0;
    nlp.objective = [dim](const double* x, double* grad) {
      if (grad != nullptr) {
        for (int k = 0; k < dim; ++k) grad[k] = 0.0;
        grad[dim] = -1.0;
      }
      return -x[dim];
    };
    nlp.constraints = [&](const double* x, double* g, double* jac) {
      const int n = dim + 1;
      std::array<double, 12> value{};
      std::array<Point, 12> gradient{};
      for (std::size_t q = 0; q < relative.size(); ++q) {
        const Point& s = relative[q];
        Point p = c;
        for (int k = 0; k < dim; ++k) p[k] = x[k] + x[dim] * s[k];
        if (form == Formulation::Eigenvalues) {
          const SmoothMargins sm = smooth_margins(mech, criteria, p);
          for (int j = 0; j < 2; ++j) {
            value[j] = sm.g[j];
            gradient[j] = sm.gradient[j];
          }
        } else {
          const PencilInvariants pi = pencil_invariants(mech, criteria, p);
          for (int j = 0; j < 6; ++j) {
            value[j] = pi.e[j];
            gradient[j] = pi.gradient[j];
          }
        }
        if (joint_rows > 0) {
          const MarginRows jm = constraint_rows(mech, criteria, p);
          for (int j = 0; j < joint_rows; ++j) {
            value[pencil_rows + j] = jm.g[j];
            gradient[pencil_rows + j] = jm.gradient[j];
          }
        }
        ++evals;
        for (int j = 0; j < per_point; ++j) {
          const std::size_t row = static_cast<std::size_t>(per_point) * q + static_cast<std::size_t>(j);
          g[row] = -value[j];
          if (jac != nullptr) {
            double dh = 0.0;
            for (int k = 0; k < dim; ++k) {
              jac[row * n + k] = -gradient[j][k];
              dh -= gradient[j][k] * s[k];
            }
            jac[row * n + dim] = dh;
          }
        }
      }
    };
    std::vector<double> x0(c.begin(), c.begin() + dim);
    x0.push_back(h);
    const NlpSolution sol = solve(nlp, x0, options.backend);
    out.evaluations += evals;
    Point cn = c;
    for (int k = 0; k < dim; ++k) cn[k] = sol.x[k];
    const double hn = sol.x[dim];
    // The inner problem is many tiny bound-constrained descents, where
    // Ipopt's set-up cost per solve dominates: always SLSQP.
    const WorstPoint worst =
        worst_point(mech, criteria, cube_box(cn, hn, dim), Backend::Nlopt, exchange > 0);
    out.evaluations += worst.evaluations;
    if (worst.margin >= -kFeasible || hn <= 0.0) {
      out.center = cn;
      out.half_edge = hn;
      out.converged = worst.margin >= -kFeasible;
      return out;
    }
    c = cn;
    h = hn;
    Point s{0.0, 0.0, 0.0};
    for (int k = 0; k < dim; ++k) s[k] = std::clamp((worst.point[k] - cn[k]) / hn, -1.0, 1.0);
    relative.push_back(s);
  }
  out.center = c;
  out.half_edge = h;
  return out;
}

}  // namespace

LocalCube local_largest_cube(const Mechanism& mech, const Criteria& criteria, const Point& start,
                             const LocalCubeOptions& options) {
  const int dim = mech.dimension();
  LocalCube out;
  Point c = start;
  for (int k = 0; k < 3; ++k) {
    c[k] = k < dim ? std::clamp(c[k], options.region[k].inf(), options.region[k].sup()) : 0.0;
  }
  out.center = c;
  ++out.evaluations;
  if (margin_value(mech, criteria, c) < 0.0) return out;

  const Box bounds = mech.workspace_bounds();
  double h_max = 0.0;
  for (int k = 0; k < dim; ++k) h_max = std::max(h_max, 0.5 * width(bounds[k]));

  std::vector<Point> relative;
  for (const Point& s : grid(dim, 3)) {
    bool zero = true;
    for (int k = 0; k < dim; ++k) zero = zero && s[k] == 0.0;
    if (!zero) relative.push_back(s);
  }

  // A cube is taken as dextrous when its grid points are and a worst-point
  // search finds nothing: the grid alone steps over the thin wall of
  // points beyond psi_max along a parallel singularity, and a start or a
  // result across it is a cube that the certifier can neither prove nor
  // refute (beyond the singularity psi is in range again).
  const bool thin = thin_walls(criteria);
  auto dextrous = [&](const Point& center, double h) {
    for (const Point& s : relative) {
      Point p = center;
      for (int k = 0; k < dim; ++k) p[k] = center[k] + h * s[k];
      ++out.evaluations;
      if (margin_value(mech, criteria, p) < 0.0) return false;
    }
    if (!thin) return true;
    const WorstPoint worst = worst_point(mech, criteria, cube_box(center, h, dim), Backend::Nlopt, false, 0.0, 1);
    out.evaluations += worst.evaluations;
    return worst.margin >= -kFeasible;
  };
  // The largest dextrous h <= h_bad about `centre`, by bisection.
  auto largest_dextrous = [&](const Point& center, double h_bad, int steps) {
    double h_ok = 0.0;
    for (int it = 0; it < steps && !options.deadline.passed(); ++it) {
      const double h = 0.5 * (h_ok + h_bad);
      (dextrous(center, h) ? h_ok : h_bad) = h;
    }
    return h_ok;
  };
  // An exchange that ended with its worst point outside W proposes the
  // largest cube about its centre that looks dextrous, not the cube itself.
  auto settle = [&](LocalCube cube) {
    if (!thin || cube.converged || !(cube.half_edge > 0.0)) return cube;
    cube.half_edge = largest_dextrous(cube.center, cube.half_edge, 16);
    cube.converged = cube.half_edge > 0.0;
    return cube;
  };

  // A feasible start for h.
  const double h_ok = largest_dextrous(c, h_max, 12);

  // The eigenvalue margins first (fast where the optimum is smooth), then
  // the invariants from where they stopped: at a non-smooth optimum, where
  // SLSQP's linearisation of an eigenvalue at a multiple one is wrong and
  // the first solve stalls, the polynomial form moves on.
  LocalCube first = settle(exchange_from(mech, criteria, c, h_ok, relative, h_max, options, Formulation::Eigenvalues));
  if (!(first.half_edge > 0.0) || options.deadline.passed()) {
    first.evaluations += out.evaluations;
    return first;
  }
  LocalCube second = settle(
      exchange_from(mech, criteria, first.center, first.half_edge, relative, h_max, options, Formulation::Invariants));
  const std::size_t evaluations = first.evaluations + second.evaluations + out.evaluations;
  // The larger cube.
  LocalCube& better = second.half_edge > first.half_edge ? second : first;
  better.evaluations = evaluations;
  return better;
}

}  // namespace dexcube::local
