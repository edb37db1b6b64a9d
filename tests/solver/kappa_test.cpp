// The conditioning criterion kappa(J) = psi_3 / psi_1 <= kappa_max
// (solver/src/criteria/kappa.cpp, issue 20). Verdicts are checked against
// an independent model of the Orthoglide written here (its legs from the
// paper's geometry, J = A^-1 B and its singular values by a long double
// SVD), not against the solver's own margins.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/prove_cube.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

using MatL = Eigen::Matrix<long double, 3, 3>;

// The Orthoglide with L = 1: actuator i slides along axis i; the leg from
// its carriage to the platform point p has the component
// eta_i = sqrt(1 - |p perp axis i|^2) along the axis (the working branch,
// carriage behind the platform) and p's own other coordinates. A's rows
// are the legs, B = diag(eta_i), J = A^-1 B. Empty outside a cylinder.
std::optional<Eigen::Matrix<long double, 3, 1>> orthoglide_psi(const Point& p) {
  MatL a = MatL::Zero(), b = MatL::Zero();
  for (int i = 0; i < 3; ++i) {
    long double perp = 0.0L;
    for (int k = 0; k < 3; ++k) {
      if (k != i) perp += static_cast<long double>(p[k]) * p[k];
    }
    if (!(perp < 1.0L)) return std::nullopt;
    const long double eta = std::sqrt(1.0L - perp);
    for (int k = 0; k < 3; ++k) a(i, k) = k == i ? eta : static_cast<long double>(p[k]);
    b(i, i) = eta;
  }
  const MatL j = a.inverse() * b;
  Eigen::JacobiSVD<MatL> svd(j);
  return svd.singularValues();  // descending
}

// psi_3 / psi_1 at p (+inf outside the cylinders).
long double orthoglide_kappa(const Point& p) {
  const auto s = orthoglide_psi(p);
  if (!s) return INFINITY;
  return (*s)[0] / (*s)[2];
}

Criteria kappa_criteria(const char* kappa) {
  Criteria c{Interval::enclose("0.5"), Interval::enclose("2")};
  c.kappa_max = Interval::enclose(kappa);
  return c;
}

}  // namespace

TEST_CASE("kappa: the isotropic point of the Orthoglide has kappa = 1", "[verify][kappa]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria c = kappa_criteria("2");
  const Point origin{0.0, 0.0, 0.0};
  CHECK(std::fabs(static_cast<double>(orthoglide_kappa(origin)) - 1.0) < 1e-15);
  // the margin is 2 log(kappa_max / kappa) = 2 log 2 there
  CHECK(point_margins(*mech, origin, c).kappa == Approx(2.0 * std::log(2.0)).epsilon(1e-12));
  CHECK(verify(*mech, cube_box(origin, 0.01, 3), c) == Verdict::Inside);
  // kappa_max barely above 1 still holds a small box about the isotropic point
  CHECK(verify(*mech, cube_box(origin, 1e-4, 3), kappa_criteria("1.01")) == Verdict::Inside);
}

TEST_CASE("kappa: verdicts hold at sampled points (independent SVD)", "[verify][kappa]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  for (const char* kappa : {"1.5", "2", "3"}) {
    const Criteria c = kappa_criteria(kappa);
    const long double kmax = std::stold(kappa);
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
    int inside = 0, outside = 0, kappa_outside = 0;
    for (int n = 0; n < 3000; ++n) {
      const Point m{0.6 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng)};
      const double h = 0.04 * fraction(rng);
      const Box box = cube_box(m, h, 3);
      const Verdict v = verify(*mech, box, c);
      if (v == Verdict::Unknown) continue;
      (v == Verdict::Inside ? inside : outside) += 1;
      bool psi_ok_somewhere = false;
      for (int s = 0; s < 20; ++s) {
        const Point p{m[0] + h * unit(rng), m[1] + h * unit(rng), m[2] + h * unit(rng)};
        const auto psi = orthoglide_psi(p);
        INFO("kappa_max " << kappa << ", box about " << m[0] << " " << m[1] << " " << m[2] << " half " << h);
        const bool psi_ok = psi && (*psi)[2] >= 0.5L && (*psi)[0] <= 2.0L;
        const long double k = orthoglide_kappa(p);
        if (v == Verdict::Inside) {
          REQUIRE(psi_ok);
          REQUIRE(k <= kmax * (1.0L + 1e-12L));
        } else {
          // not dextrous: a psi bound or kappa fails (within rounding)
          REQUIRE((!psi_ok || k >= kmax * (1.0L - 1e-12L) || (*psi)[2] <= 0.5L * (1.0L + 1e-12L) ||
                   (*psi)[0] >= 2.0L * (1.0L - 1e-12L)));
          psi_ok_somewhere = psi_ok_somewhere || psi_ok;
        }
      }
      // an Outside box where psi is in range somewhere: kappa proved it
      if (v == Verdict::Outside && psi_ok_somewhere) ++kappa_outside;
    }
    INFO("kappa_max " << kappa);
    CHECK(inside > 100);
    CHECK(outside > 100);
    CHECK(kappa_outside > 20);
  }
}

TEST_CASE("kappa: the Orthoglide's largest cube with kappa <= 2, certified and refuted", "[largest_cube][kappa]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria c = kappa_criteria("2");
  LargestCubeOptions options;
  options.accuracy = 1e-3;
  options.threads = 2;
  const LargestCubeResult r = largest_cube(*mech, c, options);
  REQUIRE(r.termination == Termination::Converged);
  REQUIRE(r.center.has_value());
  // kappa binds long before psi: without it the cube's edge is 0.6438
  CHECK(r.edge > 0.3);
  CHECK(r.edge < 0.6438 - 0.1);
  CHECK(r.edge_upper - r.edge <= 1e-3 + 1e-12);
  const Box cube = cube_box(*r.center, 0.5 * r.edge, 3);
  CHECK(certify_inside(*mech, cube, c).verdict == Verdict::Inside);
  // every sampled point of the certified cube has kappa <= 2 by the SVD
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < 2000; ++s) {
    Point p;
    for (int k = 0; k < 3; ++k) p[k] = (*r.center)[k] + 0.5 * r.edge * unit(rng);
    REQUIRE(orthoglide_kappa(p) <= 2.0L * (1.0L + 1e-12L));
  }
  // a cube 1e-3 above the proven upper bound about the same centre is
  // refuted, and its witness has kappa > 2 while psi is in range there
  const ProveResult refuted = prove_cube(*mech, cube_box(*r.center, 0.5 * (r.edge_upper + 1e-3), 3), c);
  REQUIRE(refuted.verdict != BoxVerdict::Inside);
  REQUIRE(refuted.witness.has_value());
  const auto psi = orthoglide_psi(*refuted.witness);
  REQUIRE(psi.has_value());
  CHECK((*psi)[2] > 0.5L);
  CHECK((*psi)[0] < 2.0L);
  CHECK(orthoglide_kappa(*refuted.witness) > 2.0L);
}

TEST_CASE("kappa alone (psi kept in [1e-9, 1e9]) gives the cube kappa binds with psi in [0.5, 2]",
          "[largest_cube][kappa]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  Criteria alone{Interval::enclose("1e-9"), Interval::enclose("1e9")};
  alone.kappa_max = Interval::enclose("2");
  LargestCubeOptions options;
  options.accuracy = 1e-3;
  options.threads = 2;
  const LargestCubeResult a = largest_cube(*mech, alone, options);
  const LargestCubeResult b = largest_cube(*mech, kappa_criteria("2"), options);
  REQUIRE(a.termination == Termination::Converged);
  REQUIRE(b.termination == Termination::Converged);
  // both brackets hold the same optimum: they overlap
  CHECK(a.edge <= b.edge_upper);
  CHECK(b.edge <= a.edge_upper);
}
