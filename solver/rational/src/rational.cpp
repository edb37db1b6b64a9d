#include "dexcube/rational.hpp"

#include <cmath>
#include <limits>

namespace dexcube {
namespace {

// An mpz_t that frees itself, for the intermediate integers.
class Integer {
 public:
  Integer() { mpz_init(z_); }
  ~Integer() { mpz_clear(z_); }
  Integer(const Integer&) = delete;
  Integer& operator=(const Integer&) = delete;
  mpz_ptr get() { return z_; }

 private:
  mpz_t z_;
};

}  // namespace

Rational::Rational(const Decimal& decimal) : Rational() {
  if (decimal.is_zero()) return;
  // digits * 10^exponent; |exponent| <= kMaxDecimalExponent (the parser's
  // limit), so 10^|exponent| has at most 332,193 bits.
  Integer num, scale;
  mpz_set_str(num.get(), decimal.digits.c_str(), 10);
  const unsigned long k = static_cast<unsigned long>(decimal.exponent < 0 ? -decimal.exponent : decimal.exponent);
  mpz_ui_pow_ui(scale.get(), 10, k);
  if (decimal.negative) mpz_neg(num.get(), num.get());
  if (decimal.exponent >= 0) {
    mpz_mul(num.get(), num.get(), scale.get());
    mpq_set_z(q_, num.get());
  } else {
    mpq_set_num(q_, num.get());
    mpq_set_den(q_, scale.get());
    mpq_canonicalize(q_);
  }
}

Rational::Rational(const NumberLiteral& literal) : Rational(literal.numerator) {
  if (literal.denominator) mpq_div(q_, q_, Rational(*literal.denominator).q_);  // nonzero: the parser says so
}

Rational operator+(const Rational& a, const Rational& b) {
  Rational out;
  mpq_add(out.q_, a.q_, b.q_);
  return out;
}

Rational operator-(const Rational& a, const Rational& b) {
  Rational out;
  mpq_sub(out.q_, a.q_, b.q_);
  return out;
}

Rational operator*(const Rational& a, const Rational& b) {
  Rational out;
  mpq_mul(out.q_, a.q_, b.q_);
  return out;
}

Rational Rational::fraction(unsigned long i, unsigned long n) {
  Rational out;
  mpq_set_ui(out.q_, i, n);
  mpq_canonicalize(out.q_);
  return out;
}

Rational Rational::operator-() const {
  Rational out;
  mpq_neg(out.q_, q_);
  return out;
}

std::string Rational::to_literal() const {
  // A reduced denominator 2^a 5^b makes a terminating decimal with
  // max(a, b) digits after the point.
  Integer rest, two, five;
  mpz_set_ui(two.get(), 2);
  mpz_set_ui(five.get(), 5);
  const unsigned long twos = mpz_remove(rest.get(), mpq_denref(q_), two.get());
  const unsigned long fives = mpz_remove(rest.get(), rest.get(), five.get());
  if (mpz_cmp_ui(rest.get(), 1) != 0) {
    std::string out(mpz_sizeinbase(mpq_numref(q_), 10) + mpz_sizeinbase(mpq_denref(q_), 10) + 3, '\0');
    mpq_get_str(out.data(), 10, q_);
    out.resize(std::char_traits<char>::length(out.c_str()));
    return out;
  }
  const unsigned long places = twos > fives ? twos : fives;
  Integer scaled, scale;
  mpz_ui_pow_ui(scale.get(), 10, places);
  mpz_mul(scaled.get(), mpq_numref(q_), scale.get());
  mpz_divexact(scaled.get(), scaled.get(), mpq_denref(q_));
  const bool negative = mpz_sgn(scaled.get()) < 0;
  mpz_abs(scaled.get(), scaled.get());
  std::string digits(mpz_sizeinbase(scaled.get(), 10) + 2, '\0');
  mpz_get_str(digits.data(), 10, scaled.get());
  digits.resize(std::char_traits<char>::length(digits.c_str()));
  if (places > 0) {
    if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
    digits.insert(digits.size() - places, 1, '.');
  }
  if (negative) digits.insert(0, 1, '-');
  return digits;
}

std::optional<std::array<double, 2>> Rational::tightest_enclosure() const {
  mpq_t d;
  mpq_init(d);
  const auto cmp = [&](double x) {
    mpq_set_d(d, x);  // exact: a double is a binary rational
    return mpq_cmp(q_, d);
  };
  constexpr double kMax = std::numeric_limits<double>::max();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::optional<std::array<double, 2>> out;
  if (cmp(kMax) <= 0 && cmp(-kMax) >= 0) {
    // lo: the largest double <= q, a step or two from the guess (mpq_get_d
    // truncates toward zero, and may give 0 for a subnormal).
    double lo = mpq_get_d(q_);
    while (cmp(lo) < 0) lo = std::nextafter(lo, -kInf);
    while (std::isfinite(std::nextafter(lo, kInf)) && cmp(std::nextafter(lo, kInf)) >= 0) lo = std::nextafter(lo, kInf);
    if (cmp(lo) == 0) {
      out = std::array<double, 2>{lo, lo};
    } else {
      out = std::array<double, 2>{lo, std::nextafter(lo, kInf)};
    }
  }
  mpq_clear(d);
  return out;
}

Interval enclose_tightly(const NumberLiteral& literal) {
  const Interval quick = Interval::enclose(literal);
  if (std::isfinite(quick.inf()) && std::isfinite(quick.sup()) && !possibly_zero(quick)) return quick;
  if (const auto exact = Rational(literal).tightest_enclosure()) return Interval((*exact)[0], (*exact)[1]);
  return quick;
}

LiteralEnds exact_ends(const Literal& literal) {
  const Rational value(literal.value);
  if (!literal.tolerance) return {value, value};
  const Rational tolerance(*literal.tolerance);
  return {value - tolerance, value + tolerance};
}

}  // namespace dexcube
