// Paving soundness by sampling (STYLE.md kind 3), for the paver's own
// splitting rules (the normal axis at ties, peel_both): points sampled in
// inner boxes are dextrous, points in outer boxes are not, by a model of
// the Orthoglide written here in double precision from the velocity
// transmission factors themselves (the eigenvalues of B^-1 A A^T B^-1,
// docs/method.md §2), not from the pencils' minors that the solver and the
// checker test.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"

using namespace dexcube;

namespace {

using M3 = std::array<std::array<double, 3>, 3>;

// Eigenvalues of a symmetric 3x3 matrix by cyclic Jacobi rotations.
std::array<double, 3> eigenvalues(M3 a) {
  for (int sweep = 0; sweep < 50; ++sweep) {
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (std::fabs(a[p][q]) < 1e-300) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
    }
  }
  return {a[0][0], a[1][1], a[2][2]};
}

// The Orthoglide (L = 1, actuators along the axes): leg i's direction u_i
// from the actuated joint to p, with |u_i| = 1 and its axial part
// sqrt(1 - |p_perp|^2); rho' = B^-1 A p' with A's rows u_i and B =
// diag(u_i . e_i), so the squared transmission factors 1 / psi^2 are the
// eigenvalues of (B^-1 A)(B^-1 A)^T. `margin` > 0 when p is dextrous
// (psi in [0.5, 2], i.e. eigenvalues in [1/4, 4]), < 0 when not; small
// values cannot be judged in double precision.
double margin(const Point& p) {
  M3 a{};
  for (int i = 0; i < 3; ++i) {
    double perp2 = 0.0;
    for (int k = 0; k < 3; ++k) perp2 += k == i ? 0.0 : p[k] * p[k];
    const double clearance = 1.0 - perp2;
    if (clearance <= 0.0) return clearance - 1.0;  // outside cylinder i: no leg reaches p
    const double axial = std::sqrt(clearance);
    for (int k = 0; k < 3; ++k) a[i][k] = (k == i ? axial : p[k]) / axial;  // row i of B^-1 A
  }
  M3 g{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) g[i][j] += a[i][k] * a[j][k];
    }
  }
  double m = 1e300;
  for (const double lambda : eigenvalues(g)) m = std::min({m, lambda - 0.25, 4.0 - lambda});
  return m;
}

std::size_t sample(const std::vector<Box>& boxes, bool inside, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t judged = 0;
  const std::size_t step = std::max<std::size_t>(1, boxes.size() / 4000);
  for (std::size_t i = 0; i < boxes.size(); i += step) {
    const Box& b = boxes[i];
    for (int s = 0; s < 4; ++s) {
      Point p{};
      for (int k = 0; k < 3; ++k) p[k] = b[k].inf() + (b[k].sup() - b[k].inf()) * unit(rng);
      const double m = margin(p);
      if (std::fabs(m) < 1e-9) continue;  // too close to call in double precision
      ++judged;
      if (inside) {
        INFO("inner box " << i << " point " << p[0] << ", " << p[1] << ", " << p[2]);
        CHECK(m > 0.0);
      } else {
        INFO("outer box " << i << " point " << p[0] << ", " << p[1] << ", " << p[2]);
        CHECK(m < 0.0);
      }
    }
  }
  return judged;
}

}  // namespace

TEST_CASE("inner boxes of a paving are dextrous and outer ones are not, at sampled points", "[pave]") {
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  const Criteria paper{Interval::enclose("0.5"), Interval::enclose("2")};
  std::mt19937_64 rng(21);
  for (const bool both : {false, true}) {
    PaveOptions opt;
    opt.accuracy = 0.04;
    opt.region = {Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
    opt.threads = 2;
    opt.peel = 3;
    opt.peel_both = both;
    const PaveResult r = pave(*ortho, paper, opt);
    REQUIRE(r.termination == Termination::Converged);
    CHECK(sample(r.inner, true, rng) > 8000);
    CHECK(sample(r.outer, false, rng) > 8000);
    // The model above agrees with the paving's volumes: the inner boxes
    // hold about the Monte Carlo volume 1.636 less the boundary.
    CHECK(r.inner_volume.inf() > 1.4);
    CHECK((r.inner_volume + r.boundary_volume).sup() > 1.636);
  }
}

TEST_CASE("peel_both (the default) leaves a thinner boundary than peeling one half", "[pave]") {
  CHECK(PaveOptions{}.peel_both);
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  const Criteria paper{Interval::enclose("0.5"), Interval::enclose("2")};
  PaveOptions opt;
  opt.accuracy = 0.04;
  opt.region = {Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
  opt.peel_both = false;
  const PaveResult one = pave(*ortho, paper, opt);
  opt.peel_both = true;
  const PaveResult both = pave(*ortho, paper, opt);
  CHECK(both.boundary_volume.sup() < 0.95 * one.boundary_volume.inf());
  CHECK(both.inner_volume.inf() > one.inner_volume.sup());
  for (const Box& b : both.boundary) CHECK(max_width(b, 3) <= opt.accuracy);
}
