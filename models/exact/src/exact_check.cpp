#include "dexcube/models/exact_check.hpp"

#include <CGAL/Gmpq.h>
#include <CGAL/Sqrt_extension.h>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/rational.hpp"

namespace dexcube {
namespace {

using CGAL::Gmpq;
// a + b sqrt(3) with a, b rational: the cylinder centres of the UraneSX lie
// in Q(sqrt 3). ACDE_TAG false: every number shares the root 3. FP_TAG false:
// the sign is decided by rational arithmetic alone (sign(a), sign(b) and
// a^2 - 3 b^2), without an interval filter that would switch the FPU
// rounding mode; at 24 signs per box the filter would buy nothing.
using Root3Number = CGAL::Sqrt_extension<Gmpq, Gmpq, CGAL::Tag_false, CGAL::Tag_false>;

// A decimal or "p/q" literal, exactly: the project's one grammar
// (dexcube/literal.hpp) and its exact value (dexcube/rational.hpp).
Gmpq parse_literal(std::string_view text, const std::string& what) {
  try {
    return Gmpq(Rational(parse_number(text)).get());
  } catch (const LiteralError& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
}

// One cylinder with its literals read: the points p with
// sum over k != axis of (p_k - centre_k)^2 <= length_sq.
struct Cylinder {
  int axis = 2;
  std::array<Root3Number, 3> center;
  Gmpq length_sq;
};

Cylinder read_cylinder(const ExactCylinder& ex, int leg) {
  const std::string where = "exact cylinder of leg " + std::to_string(leg + 1);
  if (ex.axis < 0 || ex.axis > 2) throw std::invalid_argument(where + ": axis must be 0, 1 or 2");
  Cylinder c;
  c.axis = ex.axis;
  Gmpq factor(0);  // the UraneSX's R - r
  for (const auto& [sign, literal] : ex.factor) {
    if (sign != 1 && sign != -1) throw std::invalid_argument(where + ": factor sign must be +1 or -1");
    const Gmpq term = parse_literal(literal, where + ": factor");
    factor += sign > 0 ? term : -term;
  }
  for (int k = 0; k < 3; ++k) {
    const Gmpq a = parse_literal(ex.rational[k], where + ": rational[" + std::to_string(k) + "]");
    const Gmpq b = parse_literal(ex.sqrt3[k], where + ": sqrt3[" + std::to_string(k) + "]");
    // centre_k = factor (a + b sqrt 3)
    c.center[k] = Root3Number(factor * a, factor * b, Gmpq(3));
  }
  const Gmpq length = parse_literal(ex.length, where + ": length");
  if (CGAL::sign(length) != CGAL::POSITIVE) throw std::invalid_argument(where + ": length must be > 0");
  c.length_sq = length * length;
  return c;
}

// length^2 - sum over k != axis of (p_k - centre_k)^2, exactly.
Root3Number clearance(const Cylinder& c, const std::array<Gmpq, 3>& p) {
  Root3Number s(c.length_sq);
  for (int k = 0; k < 3; ++k) {
    if (k == c.axis) continue;
    const Root3Number d = Root3Number(p[k]) - c.center[k];
    s -= d * d;
  }
  return s;
}

// a + b sqrt 3 to a double without cancellation: when a and b sqrt 3 have
// opposite signs, a + b sqrt 3 = (a^2 - 3 b^2) / (a - b sqrt 3), whose
// numerator is exact and whose denominator adds terms of one sign.
double approximate(const Root3Number& x) {
  const Gmpq& a = x.a0();
  const Gmpq b = x.is_extended() ? x.a1() : Gmpq(0);
  const double sqrt3 = std::sqrt(3.0);
  const CGAL::Sign sa = CGAL::sign(a);
  const CGAL::Sign sb = CGAL::sign(b);
  if (sa == CGAL::ZERO || sb == CGAL::ZERO || sa == sb) {
    return CGAL::to_double(a) + CGAL::to_double(b) * sqrt3;
  }
  const Gmpq num = a * a - Gmpq(3) * b * b;
  return CGAL::to_double(num) / (CGAL::to_double(a) - CGAL::to_double(b) * sqrt3);
}

}  // namespace

ExactCheckResult exact_box_in_cylinders(const PkmSpec& spec, const Box& box, int dimension) {
  if (!spec.has_exact) {
    throw std::invalid_argument("exact check: '" + spec.name +
                                "' has no exact description (PkmSpec::has_exact)");
  }
  return exact_box_in_cylinders(spec.exact, box, dimension);
}

ExactCheckResult exact_box_in_cylinders(const std::array<ExactCylinder, 3>& exact, const Box& box, int dimension) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("exact check: dimension must be 2 or 3");
  std::array<Cylinder, 3> cylinders;
  for (int i = 0; i < 3; ++i) {
    cylinders[i] = read_cylinder(exact[i], i);
    for (int k = dimension; k < 3; ++k) {
      if (k != cylinders[i].axis) {
        throw std::invalid_argument("exact check: the cylinder of leg " + std::to_string(i + 1) +
                                    " depends on coordinate " + std::to_string(k) + ", which a " +
                                    std::to_string(dimension) + "-dimensional check ignores");
      }
    }
  }
  std::array<std::array<Gmpq, 2>, 3> ends;  // a double is an exact rational
  for (int k = 0; k < dimension; ++k) {
    const double lo = box[k].inf(), hi = box[k].sup();
    if (is_empty(box[k]) || !std::isfinite(lo) || !std::isfinite(hi)) {
      throw std::invalid_argument("exact check: the box must be nonempty and bounded in coordinate " +
                                  std::to_string(k));
    }
    ends[k] = {Gmpq(lo), Gmpq(hi)};
  }

  ExactCheckResult result;
  result.corners_checked = std::size_t{1} << dimension;
  Root3Number worst;
  bool have_worst = false;
  for (std::size_t mask = 0; mask < result.corners_checked; ++mask) {
    std::array<double, 3> corner{box[0].inf(), box[1].inf(), box[2].inf()};
    std::array<Gmpq, 3> p;  // coordinates >= dimension stay 0, unused
    for (int k = 0; k < dimension; ++k) {
      const int end = static_cast<int>((mask >> k) & 1U);
      corner[k] = end ? box[k].sup() : box[k].inf();
      p[k] = ends[k][end];
    }
    for (int i = 0; i < 3; ++i) {
      const Root3Number c = clearance(cylinders[i], p);
      if (!have_worst || CGAL::compare(c, worst) == CGAL::SMALLER) {
        worst = c;
        have_worst = true;
        result.failing_cylinder = i;
        result.failing_corner = corner;
      }
    }
  }
  // The closed cylinder: a corner on the boundary (clearance 0) is inside.
  result.inside = CGAL::sign(worst) != CGAL::NEGATIVE;
  result.min_clearance = approximate(worst);
  if (result.inside) {
    result.failing_cylinder = -1;
    result.failing_corner = {};
  }
  return result;
}

}  // namespace dexcube
