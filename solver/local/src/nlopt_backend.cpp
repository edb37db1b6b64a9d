// NLopt's SLSQP (Kraft's sequential quadratic programming): handles bounds
// and inequality constraints with gradients, and is cheap for the few
// variables of the cube problems here.
#include <nlopt.h>

#include <algorithm>
#include <cmath>

#include "nlp.hpp"

namespace dexcube::local {
namespace {

struct Context {
  const NlpProblem* problem = nullptr;
  int evaluations = 0;
  std::vector<double> jac;
};

double objective(unsigned /*n*/, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  ++ctx->evaluations;
  return ctx->problem->objective(x, grad);
}

void constraints(unsigned /*m*/, double* result, unsigned /*n*/, const double* x, double* grad,
                 void* data) {
  auto* ctx = static_cast<Context*>(data);
  // NLopt's mconstraint gradient layout is row-major m x n, like ours.
  ctx->problem->constraints(x, result, grad);
}

}  // namespace

NlpSolution solve_with_nlopt(const NlpProblem& problem, std::vector<double> x0) {
  NlpSolution out;
  Context ctx;
  ctx.problem = &problem;
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(problem.n));
  nlopt_set_lower_bounds(opt, problem.lower.data());
  nlopt_set_upper_bounds(opt, problem.upper.data());
  nlopt_set_min_objective(opt, objective, &ctx);
  if (problem.m > 0) {
    const std::vector<double> tol(static_cast<std::size_t>(problem.m), 1e-13);
    nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(problem.m), constraints, &ctx,
                                     tol.data());
  }
  nlopt_set_xtol_abs1(opt, problem.xtol_abs);
  if (problem.ftol_abs > 0.0) nlopt_set_ftol_abs(opt, problem.ftol_abs);
  nlopt_set_maxeval(opt, problem.max_evaluations);
  for (int i = 0; i < problem.n; ++i) {
    x0[i] = std::clamp(x0[i], problem.lower[i], problem.upper[i]);
  }
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(opt, x0.data(), &f);
  nlopt_destroy(opt);
  out.x = std::move(x0);
  out.f = f;
  out.evaluations = ctx.evaluations;
  out.success = r > 0;
  return out;
}

}  // namespace dexcube::local
