// Ipopt 3.11 through its C interface, with a limited-memory Hessian (the
// cube problems have no second derivatives at hand).
#include <IpStdCInterface.h>

#include <algorithm>
#include <mutex>

#include "nlp.hpp"

namespace dexcube::local {
namespace {

// MUMPS as linked into Ipopt 3.11 keeps global state; two solves at once
// from different threads corrupt each other.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

struct Context {
  const NlpProblem* problem = nullptr;
  int evaluations = 0;
  // Ipopt asks for g and its Jacobian at the same x in two calls; one
  // evaluation of the problem gives both.
  std::vector<double> x, g, jac;
  bool cached = false;

  void evaluate(const Number* at) {
    const std::size_t n = static_cast<std::size_t>(problem->n);
    if (cached && std::equal(x.begin(), x.end(), at)) return;
    x.assign(at, at + n);
    g.resize(static_cast<std::size_t>(problem->m));
    jac.resize(static_cast<std::size_t>(problem->m) * n);
    problem->constraints(at, g.data(), jac.data());
    cached = true;
  }
};

Bool eval_f(Index /*n*/, Number* x, Bool /*new_x*/, Number* obj, UserDataPtr data) {
  auto* ctx = static_cast<Context*>(data);
  ++ctx->evaluations;
  *obj = ctx->problem->objective(x, nullptr);
  return TRUE;
}

Bool eval_grad_f(Index /*n*/, Number* x, Bool /*new_x*/, Number* grad, UserDataPtr data) {
  auto* ctx = static_cast<Context*>(data);
  ctx->problem->objective(x, grad);
  return TRUE;
}

Bool eval_g(Index /*n*/, Number* x, Bool /*new_x*/, Index /*m*/, Number* g, UserDataPtr data) {
  auto* ctx = static_cast<Context*>(data);
  ctx->evaluate(x);
  std::copy(ctx->g.begin(), ctx->g.end(), g);
  return TRUE;
}

Bool eval_jac_g(Index n, Number* x, Bool /*new_x*/, Index m, Index /*nele*/, Index* rows,
                Index* cols, Number* values, UserDataPtr data) {
  auto* ctx = static_cast<Context*>(data);
  if (values == nullptr) {  // dense structure
    for (Index i = 0; i < m; ++i) {
      for (Index j = 0; j < n; ++j) {
        rows[i * n + j] = i;
        cols[i * n + j] = j;
      }
    }
    return TRUE;
  }
  ctx->evaluate(x);
  std::copy(ctx->jac.begin(), ctx->jac.end(), values);
  return TRUE;
}

Bool eval_h(Index, Number*, Bool, Number, Index, Number*, Bool, Index, Index*, Index*, Number*,
            UserDataPtr) {
  return FALSE;  // limited-memory quasi-Newton instead
}

void set_str(IpoptProblem p, const char* key, const char* value) {
  AddIpoptStrOption(p, const_cast<char*>(key), const_cast<char*>(value));
}

}  // namespace

NlpSolution solve_with_ipopt(const NlpProblem& problem, std::vector<double> x0) {
  NlpSolution out;
  Context ctx;
  ctx.problem = &problem;
  std::vector<double> lower = problem.lower, upper = problem.upper;
  std::vector<double> g_lower(static_cast<std::size_t>(problem.m), -1e20);
  std::vector<double> g_upper(static_cast<std::size_t>(problem.m), 0.0);
  for (int i = 0; i < problem.n; ++i) x0[i] = std::clamp(x0[i], lower[i], upper[i]);

  std::lock_guard<std::mutex> lock(ipopt_mutex());
  IpoptProblem p = CreateIpoptProblem(problem.n, lower.data(), upper.data(), problem.m,
                                      g_lower.data(), g_upper.data(), problem.m * problem.n, 0,
                                      0, eval_f, eval_g, eval_grad_f, eval_jac_g, eval_h);
  if (p == nullptr) {
    out.x = std::move(x0);
    return out;
  }
  // No terminal output from inside the solver library.
  AddIpoptIntOption(p, const_cast<char*>("print_level"), 0);
  set_str(p, "sb", "yes");
  set_str(p, "hessian_approximation", "limited-memory");
  set_str(p, "mu_strategy", "adaptive");
  AddIpoptNumOption(p, const_cast<char*>("tol"), 1e-9);
  AddIpoptNumOption(p, const_cast<char*>("constr_viol_tol"), 1e-10);
  AddIpoptNumOption(p, const_cast<char*>("acceptable_tol"), 1e-7);
  AddIpoptIntOption(p, const_cast<char*>("acceptable_iter"), 3);
  // Each exchange step starts at the previous solution, on the constraints'
  // boundary: keep it there instead of pushing it into the interior.
  AddIpoptNumOption(p, const_cast<char*>("bound_push"), 1e-6);
  AddIpoptNumOption(p, const_cast<char*>("bound_frac"), 1e-6);
  AddIpoptNumOption(p, const_cast<char*>("mu_init"), 1e-3);
  set_str(p, "nlp_scaling_method", "none");
  AddIpoptIntOption(p, const_cast<char*>("max_iter"), std::max(10, problem.max_evaluations / 8));
  double f = 0.0;
  std::vector<double> g(static_cast<std::size_t>(problem.m));
  const ApplicationReturnStatus status =
      IpoptSolve(p, x0.data(), problem.m > 0 ? g.data() : nullptr, &f, nullptr, nullptr, nullptr,
                 &ctx);
  FreeIpoptProblem(p);
  out.x = std::move(x0);
  out.f = f;
  out.evaluations = ctx.evaluations;
  out.success = status == Solve_Succeeded || status == Solved_To_Acceptable_Level;
  return out;
}

}  // namespace dexcube::local
