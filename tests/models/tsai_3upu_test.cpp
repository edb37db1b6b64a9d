#include "dexcube/models/tsai_3upu.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <random>

#include "dexcube/criterion.hpp"
#include "dexcube/pave.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

// scenarios/tsai-3upu.toml: R = 0.4, r = 0.1, strokes [0.3, 0.45], psi in
// [0.85, 1.2].
constexpr double kR = 0.4, kr = 0.1, kRhoMin = 0.3, kRhoMax = 0.45, kPsiMin = 0.85, kPsiMax = 1.2;

TsaiSpec spec(const char* base = "0.4", const char* stroke_max = "0.45") {
  TsaiSpec s;
  s.base_radius = Interval::enclose(base);
  s.platform_radius = Interval::enclose("0.1");
  s.stroke_max = {Interval::enclose(stroke_max), Interval::enclose(stroke_max), Interval::enclose(stroke_max)};
  return s;
}

Criteria criteria() {
  Criteria c{Interval::enclose("0.85"), Interval::enclose("1.2")};
  const Interval lo = Interval::enclose("0.3"), hi = Interval::enclose("0.45");
  c.joint_lo = std::array<Interval, 3>{lo, lo, lo};
  c.joint_hi = std::array<Interval, 3>{hi, hi, hi};
  return c;
}

// The test's own model, from the statement: rows w_i = p + a_i - b_i
// of A, B = diag(rho_i), J = A^-1 B, psi its singular values (ascending);
// nothing at a singular A.
struct Reference {
  Eigen::Vector3d rho;
  Eigen::Vector3d psi;
  Eigen::Matrix3d w;  // rows w_i
};
std::optional<Reference> reference(const Point& p, double R = kR, double r = kr) {
  Reference out;
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double phi = 2.0 * M_PI * i / 3.0;
    const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0.0);
    const Eigen::Vector3d b = R * u, a = r * u;
    const Eigen::Vector3d w = Eigen::Vector3d(p[0], p[1], p[2]) + a - b;
    out.w.row(i) = w.transpose();
    out.rho[i] = w.norm();
    B(i, i) = out.rho[i];
  }
  if (std::fabs(out.w.determinant()) < 1e-12) return std::nullopt;
  const Eigen::Matrix3d J = out.w.inverse() * B;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(J);
  const Eigen::Vector3d s = svd.singularValues();  // descending
  out.psi = Eigen::Vector3d(s[2], s[1], s[0]);
  return out;
}

bool dextrous(const Reference& ref) {
  return ref.psi[0] >= kPsiMin && ref.psi[2] <= kPsiMax && ref.rho.minCoeff() >= kRhoMin &&
         ref.rho.maxCoeff() <= kRhoMax;
}

Point sample(const Box& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  return {b[0].inf() + unit(rng) * width(b[0]), b[1].inf() + unit(rng) * width(b[1]),
          b[2].inf() + unit(rng) * width(b[2])};
}

}  // namespace

TEST_CASE("3-UPU: psi from the Gram form equals the singular values of A^-1 B", "[model][tsai]") {
  const auto m = make_tsai_3upu(spec());
  const Criteria c{Interval(0.1), Interval(10.0)};
  std::mt19937_64 rng(1);
  const Box region{Interval(-0.2, 0.2), Interval(-0.2, 0.2), Interval(-0.45, -0.05)};
  int checked = 0;
  for (int n = 0; n < 2000; ++n) {
    const Point p = sample(region, rng);
    const auto ref = reference(p);
    if (!ref) continue;
    const PointMargins pm = point_margins(*m, p, c);
    REQUIRE(pm.in_cylinders);
    for (int i = 0; i < 3; ++i) REQUIRE(std::fabs(pm.psi[static_cast<std::size_t>(i)] - ref->psi[i]) < 1e-9 * ref->psi[i]);
    const Vec3<double> rho = m->joints(p);
    const Vec3<double> cosines = m->passive_cosines(p);
    for (std::size_t i = 0; i < 3; ++i) {
      REQUIRE(std::fabs(rho[i] - ref->rho[static_cast<int>(i)]) < 1e-14);
      REQUIRE(std::fabs(cosines[i] + ref->w(static_cast<int>(i), 2) / ref->rho[static_cast<int>(i)]) < 1e-14);
    }
    ++checked;
  }
  CHECK(checked > 1900);
}

TEST_CASE("3-UPU: psi is 1 at the isotropic point, proven", "[model][tsai]") {
  // n_i . n_j = ((R - r)^2 cos 120 + z^2) / rho^2 = 0 at z = -(R - r) / sqrt(2).
  const auto m = make_tsai_3upu(spec());
  const Point p{0.0, 0.0, -0.3 / std::sqrt(2.0)};
  const auto ref = reference(p);
  REQUIRE(ref);
  for (int i = 0; i < 3; ++i) CHECK(std::fabs(ref->psi[i] - 1.0) < 1e-12);
  const Criteria tight{Interval::enclose("0.999"), Interval::enclose("1.001")};
  CHECK(verify(*m, thin_box(p), tight) == Verdict::Inside);
  const Criteria off{Interval::enclose("1.001"), Interval::enclose("1.1")};
  CHECK(verify(*m, thin_box(p), off) == Verdict::Outside);
}

TEST_CASE("3-UPU: enclosures over boxes hold the point values", "[model][tsai]") {
  const auto m = make_tsai_3upu(spec());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Box region{Interval(-0.2, 0.2), Interval(-0.2, 0.2), Interval(-0.45, -0.05)};
  int checked = 0;
  for (int n = 0; n < 200; ++n) {
    const Point c = sample(region, rng);
    const double w = 0.02 * unit(rng);
    const Box box{Interval(c[0] - w, c[0] + w), Interval(c[1] - w, c[1] + w), Interval(c[2] - w, c[2] + w)};
    const LegGram<Interval> gi = m->legs(box);
    const LegGram<DualI> gd = m->legs(Vec3<DualI>{DualI::variable(box[0], 0), DualI::variable(box[1], 1),
                                                  DualI::variable(box[2], 2)});
    const LegGram<Ball> gb = m->legs(Vec3<Ball>{Ball::enclose(box[0]), Ball::enclose(box[1]), Ball::enclose(box[2])});
    const Vec3<Interval> rho = m->joints(box);
    const Vec3<Interval> cosines = m->passive_cosines(box);
    for (int s = 0; s < 20; ++s) {
      const Point p = sample(box, rng);
      const auto ref = reference(p);
      REQUIRE(ref);
      for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double gram = ref->w.row(i == 2 ? 1 : 0).dot(ref->w.row(i == 0 ? 1 : 2)) /
                            (ref->rho[i == 2 ? 1 : 0] * ref->rho[i == 0 ? 1 : 2]);
        // the true value, not the model's doubles: a margin for its rounding
        const Interval near(gram - 1e-14, gram + 1e-14);
        REQUIRE(contains(gi.clearance[k], 1.0));
        REQUIRE(!is_empty(intersect(gi.gram[k], near)));
        REQUIRE(!is_empty(intersect(gd.gram[k].v, near)));
        REQUIRE(!is_empty(intersect(to_interval(gb.gram[k]), near)));
        REQUIRE(!is_empty(intersect(rho[k], Interval(ref->rho[i] - 1e-14, ref->rho[i] + 1e-14))));
        const double cosine = -ref->w(i, 2) / ref->rho[i];
        REQUIRE(!is_empty(intersect(cosines[k], Interval(cosine - 1e-14, cosine + 1e-14))));
      }
      ++checked;
    }
  }
  CHECK(checked == 4000);
}

TEST_CASE("3-UPU: a box where a leg may have length zero is never inside", "[model][tsai]") {
  const auto m = make_tsai_3upu(spec());
  // w_0 = 0 at p = (R - r) u_0 = (0.3, 0, 0): the leg's direction is not
  // defined there. Without limits and with psi bounds that hold nowhere
  // else to fail, only the clearance can keep these boxes from Inside.
  const Criteria wide{Interval::enclose("0.01"), Interval::enclose("1000")};
  const Point singular{0.3, 0.0, 0.0};
  CHECK(verify(*m, thin_box(singular), wide) != Verdict::Inside);
  for (const double h : {1e-9, 1e-4, 1e-2}) {
    const Box box{Interval(0.3 - h, 0.3 + h), Interval(-h, h), Interval(-h, h)};
    CHECK(verify(*m, box, wide) != Verdict::Inside);
    const LegGram<Interval> g = m->legs(box);
    CHECK(!certainly_positive(g.clearance[0]));
    CHECK(certainly_positive(g.clearance[1]));
  }
  // the stroke's min rules such a box out
  const Box near{Interval(0.3 - 1e-3, 0.3 + 1e-3), Interval(-1e-3, 1e-3), Interval(-1e-3, 1e-3)};
  CHECK(verify(*m, near, criteria()) == Verdict::Outside);
}

TEST_CASE("3-UPU: a paving's inner boxes are dextrous and its outer boxes are not", "[model][tsai]") {
  const auto m = make_tsai_3upu(spec());
  const Criteria c = criteria();
  Box region = m->workspace_bounds();
  // the ball of radius rho_max about (R - r) u_i, boxed, for every leg
  CHECK(region[0].inf() <= 0.3 - kRhoMax);
  CHECK(region[0].sup() >= -0.15 + kRhoMax);
  CHECK(region[2].inf() <= -kRhoMax);
  region[2] = Interval(region[2].inf(), 0.0);  // below the base
  PaveOptions options;
  options.accuracy = 0.01;
  options.region = region;
  options.threads = 2;
  const PaveResult r = pave(*m, c, options);
  REQUIRE(r.termination == Termination::Converged);
  REQUIRE(r.inner.size() > 100);
  REQUIRE(r.outer.size() > 100);
  std::mt19937_64 rng(5);
  int inner_points = 0, outer_points = 0;
  for (const Box& b : r.inner) {
    for (int s = 0; s < 4; ++s) {
      const auto ref = reference(sample(b, rng));
      REQUIRE(ref);
      INFO("psi " << ref->psi.transpose() << ", rho " << ref->rho.transpose());
      REQUIRE(dextrous(*ref));
      ++inner_points;
    }
  }
  for (const Box& b : r.outer) {
    for (int s = 0; s < 4; ++s) {
      const auto ref = reference(sample(b, rng));
      if (ref) REQUIRE(!dextrous(*ref));
      ++outer_points;
    }
  }
  CHECK(inner_points > 400);
  CHECK(outer_points > 400);
  // Every point outside the region's boxes is outside the strokes: the
  // workspace bounds hold W.
  const Box all = m->workspace_bounds();
  for (int n = 0; n < 20000; ++n) {
    std::uniform_real_distribution<double> big(-1.0, 1.0);
    const Point p{big(rng), big(rng), big(rng)};
    const auto ref = reference(p);
    const bool in_bounds = contains(all[0], p[0]) && contains(all[1], p[1]) && contains(all[2], p[2]);
    if (ref && !in_bounds) REQUIRE(ref->rho.maxCoeff() > kRhoMax);
  }
}

TEST_CASE("3-UPU: a family over the base radius has parameter slopes that hold its machines", "[model][tsai]") {
  // R in [0.399, 0.401]: the legs depend on it through r - R only.
  TsaiSpec s = spec();
  s.base_radius = Interval(0.399, 0.401);
  const auto m = make_tsai_3upu(s);
  const Vec3<Interval> p{Interval(0.02), Interval(-0.01), Interval(-0.22)};
  const auto slopes = m->parameter_slopes(p);
  REQUIRE(slopes);
  const auto taylor = m->parameter_taylor(p);
  REQUIRE(taylor);
  const auto box_slopes = m->parameter_gradient_slopes(Box{Interval(0.01, 0.03), Interval(-0.02, 0.0), Interval(-0.23, -0.21)});
  REQUIRE(box_slopes);
  // For machines of the family, the gram entries lie in the mean-value form
  // f(theta_c) + f'(Theta) (theta - theta_c), and d gram / d(r - R) holds a
  // difference quotient.
  for (const double R : {0.399, 0.3995, 0.4, 0.4007, 0.401}) {
    const auto ref = reference({0.02, -0.01, -0.22}, R);
    REQUIRE(ref);
    const double theta = kr - R;
    const Interval dev = Interval(theta) - Interval(mid(s.platform_radius - s.base_radius));
    for (int k = 0; k < 3; ++k) {
      const int i = k == 2 ? 1 : 0, j = k == 0 ? 1 : 2;
      const double gram = ref->w.row(i).dot(ref->w.row(j)) / (ref->rho[i] * ref->rho[j]);
      const auto kk = static_cast<std::size_t>(k);
      const Interval form = slopes->center_legs.gram[kk] + slopes->legs.gram[kk].d[0] * dev;
      REQUIRE(!is_empty(intersect(form, Interval(gram - 1e-12, gram + 1e-12))));
      REQUIRE(!is_empty(intersect(slopes->legs.gram[kk].v, Interval(gram - 1e-12, gram + 1e-12))));
    }
  }
  CHECK(contains(slopes->deviation[0], 0.0));
  CHECK(width(slopes->deviation[0]) >= 0.002);
  CHECK(width(slopes->deviation[1]) == 0.0);
}
