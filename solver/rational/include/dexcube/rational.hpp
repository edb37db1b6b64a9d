// The exact value of a parsed literal (dexcube/literal.hpp) as a GMP
// rational. The scenario's exact sums (a sweep's R + lambda), the exact
// ends of a tolerance, the tightest double enclosure of a subnormal or of
// DBL_MAX, and the numbers the CGAL cylinder check decides with all come
// from here, so they read the same value from the same parse.
#pragma once

#include <gmp.h>

#include <array>
#include <optional>
#include <string>

#include "dexcube/interval.hpp"
#include "dexcube/literal.hpp"

namespace dexcube {

// An mpq_t that frees itself; always canonical (reduced, denominator > 0).
class Rational {
 public:
  Rational() { mpq_init(q_); }  // 0
  explicit Rational(const Decimal& decimal);
  explicit Rational(const NumberLiteral& literal);
  Rational(const Rational& other) : Rational() { mpq_set(q_, other.q_); }
  Rational& operator=(const Rational& other) {
    mpq_set(q_, other.q_);
    return *this;
  }
  ~Rational() { mpq_clear(q_); }

  mpq_srcptr get() const { return q_; }
  int sign() const { return mpq_sgn(q_); }

  friend Rational operator+(const Rational& a, const Rational& b);
  friend Rational operator-(const Rational& a, const Rational& b);
  friend Rational operator*(const Rational& a, const Rational& b);
  // The fraction i / n (n > 0), reduced.
  static Rational fraction(unsigned long i, unsigned long n);
  Rational operator-() const;
  friend bool operator==(const Rational& a, const Rational& b) { return mpq_equal(a.q_, b.q_) != 0; }

  // The literal that reads back as this value: a decimal when the reduced
  // denominator divides a power of ten ("0.55", "-0.125", "3"), "p/q"
  // otherwise ("153/260").
  std::string to_literal() const;

  // The tightest double interval around the value: [d, d] when it is a
  // double, else the two doubles either side. nullopt beyond +-DBL_MAX.
  std::optional<std::array<double, 2>> tightest_enclosure() const;

 private:
  mpq_t q_;
};

// The enclosure every scenario parameter gets: Interval::enclose, which is
// two ulps wide at most and quick, except where it reaches 0 or an
// infinity (a subnormal such as 5e-324, DBL_MAX, a quotient of numbers
// beyond the doubles); there the exact value decides and gives the
// tightest interval. A value beyond the doubles keeps its unbounded
// enclosure, for the caller to refuse.
Interval enclose_tightly(const NumberLiteral& literal);

// The exact ends value -+ tolerance of a literal (the value twice without
// a tolerance).
struct LiteralEnds {
  Rational lower;
  Rational upper;
};
LiteralEnds exact_ends(const Literal& literal);

}  // namespace dexcube
