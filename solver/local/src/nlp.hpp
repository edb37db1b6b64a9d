// A small dense nonlinear program and the two backends that solve it.
// Private to dexcube::local: nothing outside this folder sees NLopt or Ipopt.
#pragma once

#include <functional>
#include <vector>

namespace dexcube::local {

// minimise f(x) subject to g(x) <= 0 (m rows) and lower <= x <= upper.
struct NlpProblem {
  int n = 0;
  int m = 0;
  std::vector<double> lower, upper;
  // f(x); writes the gradient (n values) when grad is not null.
  std::function<double(const double* x, double* grad)> objective;
  // g(x) into g (m values); the Jacobian row-major (m x n) when jac is not null.
  std::function<void(const double* x, double* g, double* jac)> constraints;
  double xtol_abs = 1e-12;
  double ftol_abs = 0.0;  // SLSQP may take a null first step: no f-based stop
  int max_evaluations = 400;
};

struct NlpSolution {
  std::vector<double> x;
  double f = 0.0;
  int evaluations = 0;
  bool success = false;  // the backend reported convergence
};

NlpSolution solve_with_nlopt(const NlpProblem& problem, std::vector<double> x0);
// Ipopt 3.11 with MUMPS is not reentrant: calls are serialised by a mutex.
NlpSolution solve_with_ipopt(const NlpProblem& problem, std::vector<double> x0);

}  // namespace dexcube::local
