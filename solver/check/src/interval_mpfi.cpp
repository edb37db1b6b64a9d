// The checker's intervals where MPFI is needed (interval.hpp): the
// literals, pi and the trigonometric functions, computed by MPFI at 128
// bits and rounded outward to doubles.
#include <mpfi.h>

#include "interval.hpp"

namespace check {
namespace {

constexpr mpfr_prec_t kPrecision = 128;

// An MPFI interval for the duration of one operation.
struct Big {
  mpfi_t x;
  Big() { mpfi_init2(x, kPrecision); }
  explicit Big(const I& a) : Big() {
    // exact: every double fits in 128 bits (an end read as NaN stays NaN)
    mpfr_set_d(&x->left, a.inf_down(), MPFR_RNDD);
    mpfr_set_d(&x->right, a.sup_up(), MPFR_RNDU);
  }
  ~Big() { mpfi_clear(x); }
  Big(const Big&) = delete;
  Big& operator=(const Big&) = delete;

  I rounded_out() const {
    if (mpfi_nan_p(x)) return I::nan();
    return I::from_ends(mpfr_get_d(&x->left, MPFR_RNDD), mpfr_get_d(&x->right, MPFR_RNDU));
  }
};

}  // namespace

bool I::from_literal(const std::string& text, I& out) {
  std::string t = text;
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  if (t.empty() || t.find_first_not_of("0123456789+-./eE") != std::string::npos) return false;
  const auto slash = t.find('/');
  Big r;
  if (slash == std::string::npos) {
    if (mpfi_set_str(r.x, t.c_str(), 10) != 0) return false;
  } else {
    Big p, q;
    if (mpfi_set_str(p.x, t.substr(0, slash).c_str(), 10) != 0) return false;
    if (mpfi_set_str(q.x, t.substr(slash + 1).c_str(), 10) != 0) return false;
    if (mpfi_is_strictly_pos(q.x) <= 0) return false;
    mpfi_div(r.x, p.x, q.x);
  }
  out = r.rounded_out();
  return true;
}

I tan(const I& a) {
  const Big x(a);
  Big r;
  mpfi_tan(r.x, x.x);
  return r.rounded_out();
}
I cos(const I& a) {
  const Big x(a);
  Big r;
  mpfi_cos(r.x, x.x);
  return r.rounded_out();
}
I sin(const I& a) {
  const Big x(a);
  Big r;
  mpfi_sin(r.x, x.x);
  return r.rounded_out();
}
I I::pi() {
  Big r;
  mpfi_const_pi(r.x);
  return r.rounded_out();
}

}  // namespace check
