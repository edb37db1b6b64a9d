#include "dexcube/trig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dexcube {
namespace {

// Terms up to x^(2N+1): at |x| <= 4 the remainder 4^(2N+3)/(2N+3)! is
// below 1e-37, far under an ulp of any result that is not itself tiny
// (and a tiny sin is still enclosed, only less tightly).
constexpr int kTerms = 25;
constexpr double kMaxArgument = 4.0;

void check_argument(const Interval& x, const char* what) {
  if (is_empty(x) || !(mag(x) <= kMaxArgument)) {
    throw std::domain_error(std::string(what) + ": argument not within [-4, 4]");
  }
}

// [-r, r] with r >= mag(x)^n / n!: the Lagrange remainder after the
// x^(n-1) term.
Interval remainder(const Interval& x, int n) {
  const Interval m(mag(x));
  Interval r(1.0);
  for (int k = 1; k <= n; ++k) r = r * m / Interval(k);
  return Interval(-r.sup(), r.sup());
}

// sum over k <= kTerms of (-1)^k x^(2k + first) / (2k + first)!, first = 1
// for sin and 0 for cos, in Horner's form (1 - x^2/((n-1) n) (1 - ...)),
// innermost first, so that the rounding of the many small terms is damped
// by the factors outside them; then the Lagrange remainder.
Interval series(const Interval& x, int first) {
  const Interval x2 = sqr(x);
  Interval h(1.0);
  for (int n = 2 * kTerms + first; n >= 2; n -= 2) h = Interval(1.0) - x2 * h / Interval((n - 1) * n);
  if (first == 1) h = x * h;
  return h + remainder(x, 2 * kTerms + first + 2);
}

}  // namespace

Interval pi_enclosure() { return Interval(M_PI, std::nextafter(M_PI, 4.0)); }

Interval sin_enclosure(const Interval& x) {
  check_argument(x, "sin_enclosure");
  return intersect(series(x, 1), Interval(-1.0, 1.0));
}

Interval cos_enclosure(const Interval& x) {
  check_argument(x, "cos_enclosure");
  return intersect(series(x, 0), Interval(-1.0, 1.0));
}

Interval tan_half_enclosure(const Interval& theta) {
  const Interval pi = pi_enclosure();
  if (is_empty(theta) || !(theta.inf() > -pi.inf() && theta.sup() < pi.inf())) {
    throw std::domain_error("tan_half_enclosure: theta not certainly within (-pi, pi)");
  }
  const Interval half = theta / Interval(2.0);
  const Interval c = cos_enclosure(half);
  // cos(theta / 2) > 0 on (-pi, pi); its enclosure may still reach 0 for an
  // angle within rounding of a half turn, where tan is unbounded: refused.
  if (!certainly_positive(c)) throw std::domain_error("tan_half_enclosure: theta too close to +-pi");
  return sin_enclosure(half) / c;
}

Interval theta_from_tan_half(const Interval& t) {
  if (is_empty(t)) throw std::domain_error("theta_from_tan_half: empty argument");
  const Interval pi = pi_enclosure();
  // One end: theta with tan(theta / 2) <= x (lower) or >= x (upper).
  const auto end = [&](double x, bool lower) {
    if (std::isinf(x)) return lower ? -pi.sup() : pi.sup();
    double theta = 2.0 * std::atan(x);
    double step = 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(theta));
    for (int k = 0; k < 64; ++k) {
      if (!(theta > -pi.inf() && theta < pi.inf())) break;
      const Interval tan_half = tan_half_enclosure(Interval(theta));
      if (lower ? tan_half.sup() <= x : tan_half.inf() >= x) return theta;
      theta = lower ? theta - step : theta + step;
      step *= 2.0;
    }
    // Within rounding of a half turn: theta is in (-pi, pi) all the same.
    return lower ? -pi.sup() : pi.sup();
  };
  return Interval(end(t.inf(), true), end(t.sup(), false));
}

Interval radians_from_degrees(const Interval& degrees) { return degrees * pi_enclosure() / Interval(180.0); }

}  // namespace dexcube
