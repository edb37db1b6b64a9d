// Soundness of the interval arithmetic: IEEE 1788 test vectors, containment
// of exact (MPFR) results on random hard inputs, directed rounding of the
// endpoint operations, and enclosure of decimal and rational literals.
//
// Soundness failures are REQUIREd: one is a bug. Results that contain the
// tightest binary64 result but are wider count as "not tight"; those are
// reported, and CHECKed only against the widening that rounding.hpp
// documents (one ulp where a residual could underflow, below 2^-960).
#include <catch2/catch.hpp>
#include <gmp.h>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dexcube/interval.hpp"
#include "dexcube/rounding.hpp"
#include "dexcube/trig.hpp"

namespace {

using dexcube::Interval;
namespace rnd = dexcube::rounding;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kMinNormal = std::numeric_limits<double>::min();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();

std::string hex(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string hex(const Interval& x) {
  if (is_empty(x)) return "[empty]";
  return std::string("[") + hex(x.inf()) + ", " + hex(x.sup()) + "]";
}

// x moved by n ulps (n < 0: downwards).
double ulps(double x, int n) {
  for (; n > 0; --n) x = rnd::next_up(x);
  for (; n < 0; ++n) x = rnd::next_down(x);
  return x;
}

// ---- MPFR: correctly rounded results in both directions --------------------

enum class Op { Add, Sub, Mul, Div, Sqrt };

const char* name(Op op) {
  switch (op) {
    case Op::Add: return "add";
    case Op::Sub: return "sub";
    case Op::Mul: return "mul";
    case Op::Div: return "div";
    case Op::Sqrt: return "sqrt";
  }
  return "?";
}

struct Directed {
  double down;  // the largest double <= the exact result
  double up;    // the smallest double >= the exact result
};

// The exact result of a op b rounded down and up to binary64, subnormals and
// overflow included. MPFR rounds correctly to 53 bits in an exponent range far
// wider than binary64's; rounding that again in the same direction to binary64
// (mpfr_get_d) equals one directed rounding of the exact value, because the
// binary64 numbers (subnormals included) are a subset of the 53-bit numbers.
class Exact {
 public:
  Exact() { mpfr_inits2(53, x_, y_, r_, static_cast<mpfr_ptr>(nullptr)); }
  ~Exact() { mpfr_clears(x_, y_, r_, static_cast<mpfr_ptr>(nullptr)); }
  Exact(const Exact&) = delete;
  Exact& operator=(const Exact&) = delete;

  // NaN in both fields when the operation is undefined (inf - inf, 0 * inf).
  Directed operator()(Op op, double a, double b = 0.0) {
    mpfr_set_d(x_, a, MPFR_RNDN);  // exact: 53 bits hold every double
    mpfr_set_d(y_, b, MPFR_RNDN);
    return {apply(op, MPFR_RNDD), apply(op, MPFR_RNDU)};
  }

 private:
  double apply(Op op, mpfr_rnd_t r) {
    switch (op) {
      case Op::Add: mpfr_add(r_, x_, y_, r); break;
      case Op::Sub: mpfr_sub(r_, x_, y_, r); break;
      case Op::Mul: mpfr_mul(r_, x_, y_, r); break;
      case Op::Div: mpfr_div(r_, x_, y_, r); break;
      case Op::Sqrt: mpfr_sqrt(r_, x_, r); break;
    }
    return mpfr_get_d(r_, r);
  }

  mpfr_t x_, y_, r_;
};

// ---- random hard doubles ----------------------------------------------------

// Keys that order doubles like the reals (-0 and +0 share key 0).
std::int64_t key(double x) {
  const auto b = std::bit_cast<std::int64_t>(x);
  return b >= 0 ? b : -(b & 0x7fff'ffff'ffff'ffff);
}
double unkey(std::int64_t k) {
  return k >= 0 ? std::bit_cast<double>(k) : -std::bit_cast<double>(-k);
}

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}

  std::uint64_t bits() { return rng_(); }
  bool coin() { return (rng_() & 1) != 0; }
  int uniform(int lo, int hi) { return lo + static_cast<int>(rng_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  double unit() { return std::ldexp(static_cast<double>(rng_() >> 11), -53); }  // [0, 1)
  double mantissa() { return 1.0 + std::ldexp(static_cast<double>(rng_() >> 12), -52); }  // [1, 2)

  // Any double but NaN, weighted towards the places where rounding is hard.
  double hard() {
    double v = 0.0;
    switch (rng_() % 12) {
      case 0:  // a random bit pattern: mostly huge or tiny exponents
        do v = std::bit_cast<double>(rng_()); while (v != v);
        return v;
      case 1: {
        static constexpr std::array<double, 16> special = {
            0.0, kInf, kMax, kDenorm, kMinNormal, 1.0, 0x1p-960, 0x1p+960,
            0x1p-1022 * 1.5, 0x1p+1023, 0x1p-1074 * 3, 2.0, 0.5, 3.0, 0x1.fffffffffffffp-961, 1e-310};
        v = special[rng_() % special.size()];
        break;
      }
      case 2: v = std::ldexp(mantissa(), uniform(950, 1023)); break;     // huge
      case 3: v = std::ldexp(mantissa(), uniform(-1022, -940)); break;   // tiny normal
      case 4: v = std::bit_cast<double>(rng_() & 0x000f'ffff'ffff'ffff); break;  // subnormal
      case 5: v = std::ldexp(mantissa(), uniform(-30, 30)); break;       // moderate
      case 6: v = static_cast<double>(uniform(-1000, 1000)) / static_cast<double>(1 << uniform(0, 7)); break;
      case 7: v = ulps(kMax, -uniform(0, 3)); break;
      case 8: v = ulps(std::ldexp(1.0, uniform(-1074, 1023)), uniform(-2, 2)); break;
      case 9:  // few significant bits: many exact results and exact ties
        v = std::ldexp(static_cast<double>(uniform(1, 1 << 12)), uniform(-1080, 1012));
        break;
      default: v = std::ldexp(mantissa(), uniform(-1074, 1023)); break;
    }
    return coin() ? -v : v;
  }

  double finite() {
    double v;
    do v = hard(); while (std::isinf(v));
    return v;
  }

  // Operand pairs for op: independent, or related so that the result is
  // near a cancellation, an overflow or an underflow boundary.
  std::pair<double, double> operands(Op op) {
    const double a = hard();
    switch (rng_() % 8) {
      case 0: case 1: case 2: return {a, hard()};
      case 3: {  // nearly equal magnitudes: cancellation, exact ties
        double b = ulps(a, uniform(-4, 4));
        if (coin()) b = std::ldexp(b, uniform(-60, 60));
        return {a, coin() ? -b : b};
      }
      case 4: {  // a result exponent near a binary64 boundary
        static constexpr std::array<int, 10> target = {1024, 1023, 1022, -960, -961, -1021, -1022, -1023, -1074, -1075};
        const int t = target[rng_() % target.size()] - uniform(0, 1);
        const int ea = (std::isfinite(a) && a != 0.0) ? std::ilogb(a) : 0;
        int eb = t;
        if (op == Op::Mul) eb = t - ea;
        if (op == Op::Div) eb = ea - t;
        const double b = std::ldexp(mantissa(), eb);
        return {a, coin() ? -b : b};
      }
      case 5: {  // TwoSum's s - a overflows: |a| a small multiple of 2^969, |b| near max
        const double small = std::ldexp(static_cast<double>(uniform(1, 64)), uniform(960, 975));
        const double big = ulps(kMax, -uniform(0, 8));
        const double x = coin() ? small : -small;
        const double y = coin() ? big : -big;
        return coin() ? std::pair{x, y} : std::pair{y, x};
      }
      case 6: {  // b a simple multiple of a: exact products and quotients
        const double b = std::ldexp(static_cast<double>(uniform(1, 9)), uniform(-3, 3));
        return {a, coin() ? -b : b};
      }
      default: {  // same binade, random mantissas
        const int e = (std::isfinite(a) && a != 0.0) ? std::ilogb(a) : 0;
        const double b = std::ldexp(mantissa(), std::clamp(e + uniform(-2, 2), -1074, 1023));
        return {a, coin() ? -b : b};
      }
    }
  }

  Interval interval() {
    switch (rng_() % 10) {
      case 0: return Interval(finite());
      case 1: {
        const double a = hard(), b = hard();
        return Interval(std::min(a, b), std::max(a, b));  // [inf, inf] is empty
      }
      case 2: return Interval(-std::fabs(finite()), std::fabs(finite()));
      case 3: {
        const double x = std::fabs(finite());
        switch (rng_() % 4) {
          case 0: return Interval(0.0, x);
          case 1: return Interval(-0.0, x);
          case 2: return Interval(-x, 0.0);
          default: return Interval(-x, -0.0);
        }
      }
      case 4: {
        const double x = finite();
        switch (rng_() % 3) {
          case 0: return Interval(-kInf, x);
          case 1: return Interval(x, kInf);
          default: return Interval::entire();
        }
      }
      case 5: {
        const double x = finite();
        return Interval(x, std::min(ulps(x, uniform(1, 3)), kMax));
      }
      case 6:
        if (rng_() % 20 == 0) return Interval::empty();
        [[fallthrough]];
      default: {
        double a = std::ldexp(mantissa(), uniform(-10, 10)), b = std::ldexp(mantissa(), uniform(-10, 10));
        if (coin()) a = -a;
        if (coin()) b = -b;
        return Interval(std::min(a, b), std::max(a, b));
      }
    }
  }

  // A real number of the non-empty interval x, as a double.
  double point_in(const Interval& x) {
    const double lo = std::max(x.inf(), -kMax), hi = std::min(x.sup(), kMax);
    double p;
    switch (rng_() % 4) {
      case 0: {
        const double u = unit();
        p = lo * (1.0 - u) + hi * u;
        break;
      }
      case 1: {  // uniform in the order of doubles: all magnitudes in a straddling interval
        const std::int64_t k1 = key(lo), k2 = key(hi);
        const std::uint64_t span = static_cast<std::uint64_t>(k2) - static_cast<std::uint64_t>(k1) + 1;
        p = unkey(static_cast<std::int64_t>(static_cast<std::uint64_t>(k1) + rng_() % span));
        break;
      }
      case 2: p = coin() ? lo : hi; break;
      default: {
        static constexpr std::array<double, 6> near_zero = {0.0, -0.0, kDenorm, -kDenorm, kMinNormal, -kMinNormal};
        p = near_zero[rng_() % near_zero.size()];
        break;
      }
    }
    if (!(p == p)) p = lo;
    return std::clamp(p, lo, hi);
  }

 private:
  std::mt19937_64 rng_;
};

// ---- IEEE 1788 test vectors (ITL files) -------------------------------------

struct ItlCase {
  std::string file;
  int line = 0;
  std::string text;  // the statement, for messages
  std::string op;
  std::vector<std::string> args;
  std::vector<std::string> results;
};

std::string strip_comments(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "/*") == 0) {
      const auto end = s.find("*/", i + 2);
      const auto stop = end == std::string::npos ? s.size() : end + 2;
      for (; i < stop; ++i) {
        if (s[i] == '\n') out += '\n';  // keep line numbers
      }
    } else if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else {
      out += s[i++];
    }
  }
  return out;
}

// "[1.0, 2.0]_com" stays one token; other tokens end at white space.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    if (s[i] == '[') {
      j = s.find(']', i);
      j = j == std::string::npos ? s.size() : j + 1;
    }
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// The non-decorated cases of one ITL file (testcases *_dec_* and
// decorated literals such as [1,2]_com are left out).
std::vector<ItlCase> read_itl(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = strip_comments(buf.str());
  std::vector<ItlCase> cases;
  std::size_t pos = 0;
  while ((pos = text.find("testcase", pos)) != std::string::npos) {
    const auto open = text.find('{', pos);
    const auto close = text.find('}', open);
    if (open == std::string::npos || close == std::string::npos) break;
    const auto name_toks = tokens(text.substr(pos + 8, open - pos - 8));
    const bool decorated = !name_toks.empty() && name_toks[0].find("_dec") != std::string::npos;
    std::size_t s = open + 1;
    while (!decorated && s < close) {
      auto semi = text.find(';', s);
      if (semi == std::string::npos || semi > close) semi = close;
      const std::string stmt = text.substr(s, semi - s);
      const auto first = stmt.find_first_not_of(" \t\r\n");
      if (first != std::string::npos && stmt.find("]_") == std::string::npos) {
        ItlCase c;
        c.file = path.filename().string();
        c.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(s + first), '\n'));
        c.text = stmt.substr(first);
        const auto eq = stmt.find('=');
        auto lhs = tokens(stmt.substr(0, eq));
        if (eq != std::string::npos && !lhs.empty()) {
          c.op = lhs[0];
          c.args.assign(lhs.begin() + 1, lhs.end());
          c.results = tokens(stmt.substr(eq + 1));
          cases.push_back(c);
        }
      }
      s = semi + 1;
    }
    pos = close + 1;
  }
  return cases;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// A number of an ITL file, rounded in direction r (MPFR_RNDN for point results).
// Hexadecimal numbers are exact binary64 values, so strtod reads them; decimal
// ones (0.1) are not, and an interval literal [0.1, 0.2] means the tightest
// enclosure, so MPFR rounds them outward.
double itl_number(const std::string& text, mpfr_rnd_t r) {
  std::string t = trim(text);
  std::string lower;
  for (char ch : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower == "infinity" || lower == "+infinity" || lower == "inf" || lower == "+inf") return kInf;
  if (lower == "-infinity" || lower == "-inf") return -kInf;
  if (lower == "nan") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  if (lower.find("0x") != std::string::npos) {
    const double v = std::strtod(t.c_str(), &end);
    if (end == nullptr || *end != '\0') throw std::runtime_error("bad hex number: " + t);
    return v;
  }
  mpfr_t x;
  mpfr_init2(x, 64);
  const int bad = mpfr_strtofr(x, t.c_str(), &end, 10, r);
  (void)bad;
  if (end == nullptr || *end != '\0') {
    mpfr_clear(x);
    throw std::runtime_error("bad decimal number: " + t);
  }
  // Rounding to 64 bits and then to binary64 in the same direction is one
  // directed rounding; round to nearest could double-round, so read RN
  // values with strtod instead.
  const double v = r == MPFR_RNDN ? std::strtod(t.c_str(), nullptr) : mpfr_get_d(x, r);
  mpfr_clear(x);
  return v;
}

Interval itl_interval(const std::string& text) {
  const std::string t = trim(text);
  if (t == "[empty]") return Interval::empty();
  if (t == "[entire]") return Interval::entire();
  if (t.size() < 2 || t.front() != '[' || t.back() != ']') throw std::runtime_error("bad interval: " + t);
  const std::string body = t.substr(1, t.size() - 2);
  const auto comma = body.find(',');
  const std::string lo = comma == std::string::npos ? body : body.substr(0, comma);
  const std::string hi = comma == std::string::npos ? body : body.substr(comma + 1);
  return Interval(itl_number(lo, MPFR_RNDD), itl_number(hi, MPFR_RNDU));
}

bool itl_bool(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  throw std::runtime_error("bad boolean: " + text);
}

struct OpStats {
  int run = 0;
  int not_tight = 0;
};

std::string summary(const std::map<std::string, OpStats>& stats, const char* what) {
  std::ostringstream os;
  os << what << " (op: cases run / not tightest)\n";
  for (const auto& [op, s] : stats) os << "  " << op << ": " << s.run << " / " << s.not_tight << '\n';
  return os.str();
}

}  // namespace

// trig.hpp's sin and cos (for the angle limits) take arguments within
// [-4, 4] only and are not tightest: every ITF1788 sin and cos case whose
// argument lies there must be contained in them, and the thin ones within
// 64 ulps of 1 (the series is summed with terms up to 10 in magnitude).
TEST_CASE("IEEE 1788 sin and cos vectors within [-4, 4] are contained in the trig enclosures", "[trig][itf1788]") {
  const std::filesystem::path file = std::filesystem::path(DEXCUBE_ITF1788_DIR) / "libieeep1788_tests_elem.itl";
  REQUIRE(std::filesystem::is_regular_file(file));
  int run = 0, thin = 0;
  for (const ItlCase& c : read_itl(file)) {
    if ((c.op != "sin" && c.op != "cos") || c.args.size() != 1 || c.results.size() != 1) continue;
    const Interval x = itl_interval(c.args[0]);
    if (is_empty(x) || !(mag(x) <= 4.0)) continue;
    INFO(c.file << ":" << c.line << ": " << c.text);
    const Interval expected = itl_interval(c.results[0]);
    const Interval y = c.op == "sin" ? dexcube::sin_enclosure(x) : dexcube::cos_enclosure(x);
    REQUIRE(is_subset(expected, y));
    if (is_thin(x)) {
      REQUIRE(width(y) <= width(expected) + 64 * 0x1p-52);  // absolute, as the MPFR test
      ++thin;
    }
    ++run;
  }
  CHECK(run >= 20);
  CHECK(thin >= 8);
}

TEST_CASE("IEEE 1788 test vectors: every result contains the tightest one", "[interval][itf1788]") {
  // tests/data/itf1788 (issue 14): a missing file is a failure, not a skip.
  const std::filesystem::path dir = DEXCUBE_ITF1788_DIR;
  INFO("ITF1788 vectors expected in " << dir.string());
  REQUIRE(std::filesystem::is_directory(dir));
  std::vector<ItlCase> cases;
  for (const char* f : {"libieeep1788_tests_elem.itl", "libieeep1788_tests_num.itl", "libieeep1788_tests_bool.itl",
                        "libieeep1788_tests_set.itl"}) {
    INFO(f);
    REQUIRE(std::filesystem::is_regular_file(dir / f));
    const auto part = read_itl(dir / f);
    REQUIRE(!part.empty());
    cases.insert(cases.end(), part.begin(), part.end());
  }

  using Unary = std::function<Interval(const Interval&)>;
  using Binary = std::function<Interval(const Interval&, const Interval&)>;
  const std::map<std::string, Unary> unary = {
      {"pos", [](const Interval& x) { return +x; }},
      {"neg", [](const Interval& x) { return -x; }},
      {"sqr", [](const Interval& x) { return sqr(x); }},
      {"sqrt", [](const Interval& x) { return sqrt(x); }},
      {"abs", [](const Interval& x) { return abs(x); }},
  };
  const std::map<std::string, Binary> binary = {
      {"add", [](const Interval& x, const Interval& y) { return x + y; }},
      {"sub", [](const Interval& x, const Interval& y) { return x - y; }},
      {"mul", [](const Interval& x, const Interval& y) { return x * y; }},
      {"div", [](const Interval& x, const Interval& y) { return x / y; }},
      {"min", [](const Interval& x, const Interval& y) { return min(x, y); }},
      {"max", [](const Interval& x, const Interval& y) { return max(x, y); }},
      {"convexHull", [](const Interval& x, const Interval& y) { return hull(x, y); }},
      {"intersection", [](const Interval& x, const Interval& y) { return intersect(x, y); }},
  };
  const std::map<std::string, std::function<double(const Interval&)>> numeric = {
      {"inf", [](const Interval& x) { return x.inf(); }},
      {"sup", [](const Interval& x) { return x.sup(); }},
      {"mid", [](const Interval& x) { return mid(x); }},
      {"rad", [](const Interval& x) { return rad(x); }},
      {"wid", [](const Interval& x) { return width(x); }},
      {"mag", [](const Interval& x) { return mag(x); }},
      {"mig", [](const Interval& x) { return mig(x); }},
  };
  const std::map<std::string, std::function<bool(const Interval&)>> pred1 = {
      {"isEmpty", [](const Interval& x) { return is_empty(x); }},
      {"isEntire", [](const Interval& x) { return is_entire(x); }},
  };
  const std::map<std::string, std::function<bool(const Interval&, const Interval&)>> pred2 = {
      {"subset", [](const Interval& x, const Interval& y) { return is_subset(x, y); }},
      {"interior", [](const Interval& x, const Interval& y) { return is_interior(x, y); }},
      {"equal", [](const Interval& x, const Interval& y) { return is_equal(x, y); }},
  };

  std::map<std::string, OpStats> stats;
  std::string not_tight_list;
  for (const auto& c : cases) {
    const bool known = unary.count(c.op) || binary.count(c.op) || numeric.count(c.op) || pred1.count(c.op) ||
                       pred2.count(c.op);
    if (!known) continue;
    INFO(c.file << ":" << c.line << ": " << c.text);
    REQUIRE(c.results.size() == 1);
    auto& st = stats[c.op];
    ++st.run;
    if (unary.count(c.op) || binary.count(c.op)) {
      const bool one = unary.count(c.op) != 0;
      REQUIRE(c.args.size() == (one ? 1u : 2u));
      const Interval want = itl_interval(c.results[0]);
      const Interval got = one ? unary.at(c.op)(itl_interval(c.args[0]))
                               : binary.at(c.op)(itl_interval(c.args[0]), itl_interval(c.args[1]));
      INFO("got " << hex(got) << ", tightest " << hex(want));
      REQUIRE(is_subset(want, got));
      if (!is_equal(want, got)) {
        ++st.not_tight;
        not_tight_list += c.file + ":" + std::to_string(c.line) + ": " + c.text + "  got " + hex(got) + "\n";
      }
    } else if (numeric.count(c.op)) {
      REQUIRE(c.args.size() == 1u);
      const double want = itl_number(c.results[0], MPFR_RNDN);
      const double got = numeric.at(c.op)(itl_interval(c.args[0]));
      INFO("got " << hex(got) << ", expected " << hex(want));
      if (std::isnan(want)) {
        REQUIRE(std::isnan(got));
      } else if (c.op == "inf" || c.op == "sup") {
        REQUIRE(got == want);  // exact; the sign of a zero bound is not compared
      } else if (c.op == "mid") {
        CHECK(got == want);  // 1788 fixes mid exactly (round to nearest)
        if (got != want) ++st.not_tight;
      } else if (c.op == "mig") {
        REQUIRE(got <= want);  // a lower bound of |x|
        if (got != want) ++st.not_tight;
      } else {
        REQUIRE(got >= want);  // rad, wid, mag: upper bounds
        if (got != want) ++st.not_tight;
      }
    } else if (pred1.count(c.op)) {
      REQUIRE(c.args.size() == 1u);
      REQUIRE(pred1.at(c.op)(itl_interval(c.args[0])) == itl_bool(c.results[0]));
    } else {
      REQUIRE(c.args.size() == 2u);
      REQUIRE(pred2.at(c.op)(itl_interval(c.args[0]), itl_interval(c.args[1])) == itl_bool(c.results[0]));
    }
  }
  WARN(summary(stats, "ITF1788 non-decorated cases") << (not_tight_list.empty() ? "" : "not tightest:\n")
                                                      << not_tight_list);
  for (const char* op : {"add", "sub", "mul", "div", "neg", "sqr", "sqrt", "abs", "min", "max", "convexHull",
                         "intersection", "inf", "sup", "mid", "rad", "wid", "mag", "mig", "isEmpty", "isEntire",
                         "subset", "interior", "equal"}) {
    INFO(op);
    CHECK(stats[op].run > 0);
    // The vectors have no results in the range where rounding.hpp widens
    // (below 2^-960), so every case is expected to be tightest.
    CHECK(stats[op].not_tight == 0);
  }
}

TEST_CASE("ITL number parsing rounds decimal bounds outward", "[interval][itf1788]") {
  const Interval x = itl_interval("[0.1, 0.1]");
  CHECK(x.inf() == 0x1.9999999999999p-4);
  CHECK(x.sup() == 0x1.999999999999ap-4);
  CHECK(itl_interval("[-0X1.FFFFFFFFFFFFP+0,0x1.999999999999AP-4]").inf() == -0x1.ffffffffffffp+0);
  CHECK(is_entire(itl_interval("[-infinity,+infinity]")));
  CHECK(is_empty(itl_interval("[empty]")));
  CHECK(itl_interval("[1.0,infinity]").sup() == kInf);
  CHECK(itl_number("0X0.0000000000001P-1022", MPFR_RNDN) == kDenorm);
}

// ---- rounding.hpp against MPFR ----------------------------------------------

TEST_CASE("Directed endpoint operations bracket the exact result", "[interval][rounding][mpfr]") {
  constexpr int kCases = 200'000;
  Exact exact;
  Gen gen(0x5eed'1788'0001ULL);
  std::string report;
  for (const Op op : {Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Sqrt}) {
    int run = 0, not_tight = 0, not_tight_documented = 0;
    for (int i = 0; i < kCases; ++i) {
      auto [a, b] = gen.operands(op);
      double down = 0.0, up = 0.0;
      // Whether rounding.hpp documents a one-ulp widening for these operands.
      bool widened = false;
      switch (op) {
        case Op::Add: down = rnd::add_down(a, b); up = rnd::add_up(a, b); break;
        case Op::Sub: down = rnd::sub_down(a, b); up = rnd::sub_up(a, b); break;
        case Op::Mul:
          if ((a == 0.0 && std::isinf(b)) || (b == 0.0 && std::isinf(a))) continue;  // tested below
          down = rnd::mul_down(a, b);
          up = rnd::mul_up(a, b);
          widened = std::fabs(a * b) < rnd::kResidualSafe;
          break;
        case Op::Div:
          if (b == 0.0) continue;  // callers never divide by zero
          down = rnd::div_down(a, b);
          up = rnd::div_up(a, b);
          widened = std::fabs(a / b) < rnd::kResidualSafe || std::fabs(a) < rnd::kResidualSafe ||
                    std::fabs(b) > 0x1p+960;
          break;
        case Op::Sqrt:
          a = std::fabs(a);
          down = rnd::sqrt_down(a);
          up = rnd::sqrt_up(a);
          widened = a < rnd::kResidualSafe;
          break;
      }
      const Directed e = exact(op, a, b);
      if (std::isnan(e.down)) continue;  // inf - inf, inf / inf
      ++run;
      if (!(down <= e.down && e.up <= up)) {
        INFO(name(op) << "(" << hex(a) << ", " << hex(b) << "): got [" << hex(down) << ", " << hex(up)
                      << "], exact in [" << hex(e.down) << ", " << hex(e.up) << "]");
        REQUIRE((down <= e.down && e.up <= up));
      }
      if (down != e.down || up != e.up) {
        ++not_tight;
        if (widened) ++not_tight_documented;
      }
    }
    report += std::string(name(op)) + ": " + std::to_string(run) + " cases, " + std::to_string(not_tight) +
              " not tightest (" + std::to_string(not_tight_documented) +
              " of them where rounding.hpp widens near underflow)\n";
    INFO(name(op));
    CHECK(run > kCases / 2);
    CHECK(not_tight == not_tight_documented);
  }
  WARN("rounding.hpp vs MPFR RNDD/RNDU:\n" << report);
}

TEST_CASE("Directed rounding: special operands", "[interval][rounding]") {
  // The interval convention: an endpoint product with an exact zero factor is zero.
  CHECK(rnd::mul_down(0.0, kInf) == 0.0);
  CHECK(rnd::mul_up(-0.0, -kInf) == 0.0);
  CHECK(rnd::mul_down(kInf, 0.0) == 0.0);
  // Overflow of finite operands stays finite in the direction away from it.
  CHECK(rnd::add_down(kMax, kMax) == kMax);
  CHECK(rnd::add_up(kMax, kMax) == kInf);
  CHECK(rnd::add_up(-kMax, -kMax) == -kMax);
  CHECK(rnd::mul_down(kMax, 2.0) == kMax);
  CHECK(rnd::mul_up(kMax, -2.0) == -kMax);
  CHECK(rnd::div_down(kMax, 0.5) == kMax);
  CHECK(rnd::div_up(-kMax, 0.5) == -kMax);
  // Infinite operands are exact.
  CHECK(rnd::add_down(kInf, 1.0) == kInf);
  CHECK(rnd::div_down(1.0, kInf) == 0.0);
  CHECK(rnd::div_up(-1.0, kInf) == 0.0);
  CHECK(rnd::sqrt_up(kInf) == kInf);
  CHECK(rnd::sqrt_down(-1.0) == 0.0);
  CHECK(rnd::next_up(-kInf) == -kMax);
  CHECK(rnd::next_up(-0.0) == kDenorm);
  CHECK(rnd::next_down(0.0) == -kDenorm);
  CHECK(std::isnan(rnd::next_up(std::numeric_limits<double>::quiet_NaN())));
  // TwoSum's intermediate s - a overflows here although s is finite: the
  // exact sum max - 3*2^970 lies below its round-to-nearest max - 2^971.
  CHECK(rnd::add_down(-0x3p970, kMax) == ulps(kMax, -2));
  CHECK(rnd::add_up(0x3p970, -kMax) == -ulps(kMax, -2));
  CHECK(rnd::add_down(kMax, -0x3p970) == ulps(kMax, -2));
}

// ---- interval operations against MPFR ----------------------------------------

namespace {

// Tightest bounds of the hull of a op b over the given endpoint pairs; NaN
// combinations (0 * inf, inf / inf) are the interval limits and are skipped,
// except 0 * inf, which the 1788 convention makes 0.
struct Hull {
  double lo = kInf, hi = -kInf;
  void add(const Directed& d) {
    if (std::isnan(d.down)) return;
    lo = std::min(lo, d.down);
    hi = std::max(hi, d.up);
  }
};

struct IntervalStats {
  long boxes = 0;
  long points = 0;
  long not_tight = 0;
  long tightness_checked = 0;
  long not_tight_undocumented = 0;
  std::string first_undocumented;
};

}  // namespace

// For kBoxes random boxes per operation: the exact image of the endpoints and
// of kPoints random points lies in the result, and the result contains the
// tightest enclosure of the whole image (from the endpoint combinations).
static void check_interval_operations(int kBoxes, std::uint64_t seed) {
  constexpr int kPoints = 4;  // random points per box, besides the endpoints
  Exact exact;
  Gen gen(seed);
  std::string report;

  enum class IOp { Add, Sub, Mul, Div, Sqr, Sqrt, Abs, Neg, Min, Max };
  const std::array<std::pair<IOp, const char*>, 10> ops = {{{IOp::Add, "add"},
                                                            {IOp::Sub, "sub"},
                                                            {IOp::Mul, "mul"},
                                                            {IOp::Div, "div"},
                                                            {IOp::Sqr, "sqr"},
                                                            {IOp::Sqrt, "sqrt"},
                                                            {IOp::Abs, "abs"},
                                                            {IOp::Neg, "neg"},
                                                            {IOp::Min, "min"},
                                                            {IOp::Max, "max"}}};
  for (const auto& [iop, op_name] : ops) {
    IntervalStats st;
    const bool is_binary = iop == IOp::Add || iop == IOp::Sub || iop == IOp::Mul || iop == IOp::Div ||
                           iop == IOp::Min || iop == IOp::Max;
    for (int i = 0; i < kBoxes; ++i) {
      const Interval x = gen.interval();
      const Interval y = is_binary ? gen.interval() : Interval(0.0);
      Interval z;
      switch (iop) {
        case IOp::Add: z = x + y; break;
        case IOp::Sub: z = x - y; break;
        case IOp::Mul: z = x * y; break;
        case IOp::Div: z = x / y; break;
        case IOp::Sqr: z = sqr(x); break;
        case IOp::Sqrt: z = sqrt(x); break;
        case IOp::Abs: z = abs(x); break;
        case IOp::Neg: z = -x; break;
        case IOp::Min: z = min(x, y); break;
        case IOp::Max: z = max(x, y); break;
      }
      // Messages are built only on failure: INFO would format every box.
      auto describe = [&] {
        const std::string args = is_binary ? hex(x) + " " + hex(y) : hex(x);
        return std::string(op_name) + " " + args + " = " + hex(z);
      };
      if (is_empty(x) || is_empty(y)) {
        if (!is_empty(z)) FAIL(describe() << " should be empty");
        continue;
      }
      ++st.boxes;
      // The exact image of one point pair, as directed doubles.
      auto image = [&](double a, double b) -> Directed {
        switch (iop) {
          case IOp::Add: return exact(Op::Add, a, b);
          case IOp::Sub: return exact(Op::Sub, a, b);
          case IOp::Mul: return exact(Op::Mul, a, b);
          case IOp::Div: return exact(Op::Div, a, b);
          case IOp::Sqr: return exact(Op::Mul, a, a);
          case IOp::Sqrt: return exact(Op::Sqrt, a);
          case IOp::Abs: return {std::fabs(a), std::fabs(a)};
          case IOp::Neg: return {-a, -a};
          case IOp::Min: return {std::min(a, b), std::min(a, b)};
          case IOp::Max: return {std::max(a, b), std::max(a, b)};
        }
        return {};
      };
      auto check_point = [&](double a, double b) {
        if (iop == IOp::Div && b == 0.0) return;  // not in the domain
        if (iop == IOp::Sqrt && a < 0.0) return;
        const Directed e = image(a, b);
        ++st.points;
        if (!(z.inf() <= e.down && e.up <= z.sup())) {
          FAIL(describe() << ": the point (" << hex(a) << ", " << hex(b) << ") has its exact image in ["
                          << hex(e.down) << ", " << hex(e.up) << "]");
        }
      };
      const double xl = std::max(x.inf(), -kMax), xh = std::min(x.sup(), kMax);
      const double yl = std::max(y.inf(), -kMax), yh = std::min(y.sup(), kMax);
      for (double a : {xl, xh}) {
        for (double b : {yl, yh}) check_point(a, b);
      }
      for (int k = 0; k < kPoints; ++k) check_point(gen.point_in(x), gen.point_in(y));

      // The tightest result from the extreme endpoint combinations (every
      // operation here is monotone in each argument on each sign range).
      std::optional<Interval> tight;
      const double a = x.inf(), b = x.sup(), c = y.inf(), d = y.sup();
      switch (iop) {
        case IOp::Add: {
          tight = Interval(exact(Op::Add, a, c).down, exact(Op::Add, b, d).up);
          break;
        }
        case IOp::Sub: {
          tight = Interval(exact(Op::Sub, a, d).down, exact(Op::Sub, b, c).up);
          break;
        }
        case IOp::Mul:
        case IOp::Div: {
          if (iop == IOp::Div && possibly_zero(y)) break;  // checked by the 1788 vectors and the points
          Hull h;
          for (double p : {a, b}) {
            for (double q : {c, d}) {
              if (iop == IOp::Mul && (p == 0.0 || q == 0.0)) {
                h.add({0.0, 0.0});
              } else {
                h.add(exact(iop == IOp::Mul ? Op::Mul : Op::Div, p, q));
              }
            }
          }
          tight = Interval(h.lo, h.hi);
          break;
        }
        case IOp::Sqr: {
          const double lo = possibly_zero(x) ? 0.0 : std::min(std::fabs(a), std::fabs(b));
          const double hi = std::max(std::fabs(a), std::fabs(b));
          tight = Interval(exact(Op::Mul, lo, lo).down, exact(Op::Mul, hi, hi).up);
          break;
        }
        case IOp::Sqrt: {
          tight = b < 0.0 ? Interval::empty()
                          : Interval(exact(Op::Sqrt, std::max(a, 0.0)).down, exact(Op::Sqrt, b).up);
          break;
        }
        case IOp::Abs:
          tight = a >= 0.0 ? x : b <= 0.0 ? Interval(-b, -a) : Interval(0.0, std::max(-a, b));
          break;
        case IOp::Neg: tight = Interval(-b, -a); break;
        case IOp::Min: tight = Interval(std::min(a, c), std::min(b, d)); break;
        case IOp::Max: tight = Interval(std::max(a, c), std::max(b, d)); break;
      }
      if (tight) {
        ++st.tightness_checked;
        if (!is_subset(*tight, z)) FAIL(describe() << " misses part of the tightest " << hex(*tight));
        if (!is_equal(*tight, z)) {
          ++st.not_tight;
          // rounding.hpp widens by one ulp where a residual may underflow:
          // products and quotients below 2^-960, quotients of operands below
          // 2^-960 or divisors above 2^960, square roots of numbers below 2^-960.
          auto zone = [](double v) {
            return v != 0.0 && (std::fabs(v) < rnd::kResidualSafe || std::fabs(v) > 0x1p960);
          };
          auto documented = [&](double bound, double arg) {
            switch (iop) {
              case IOp::Mul: case IOp::Sqr: return std::fabs(bound) <= rnd::kResidualSafe;
              case IOp::Div: return std::fabs(bound) <= rnd::kResidualSafe || zone(a) || zone(b) || zone(c) || zone(d);
              case IOp::Sqrt: return arg < rnd::kResidualSafe;
              default: return false;
            }
          };
          const bool lo_ok = z.inf() == tight->inf() || documented(tight->inf(), a);
          const bool hi_ok = z.sup() == tight->sup() || documented(tight->sup(), b);
          if (!(lo_ok && hi_ok)) {
            ++st.not_tight_undocumented;
            if (st.first_undocumented.empty()) st.first_undocumented = describe() + ", tightest " + hex(*tight);
          }
        }
      }
    }
    report += std::string(op_name) + ": " + std::to_string(st.boxes) + " boxes, " + std::to_string(st.points) +
              " points, " + std::to_string(st.not_tight) + " of " + std::to_string(st.tightness_checked) +
              " results not tightest, all where rounding.hpp widens near underflow but " +
              std::to_string(st.not_tight_undocumented) + "\n";
    INFO(op_name << ": " << st.first_undocumented);
    CHECK(st.boxes > kBoxes / 2);
    CHECK(st.not_tight_undocumented == 0);
  }
  WARN("Interval operations vs MPFR:\n" << report);
}

TEST_CASE("Interval operations contain the exact image of sampled points", "[interval][mpfr]") {
  check_interval_operations(100'000, 0x5eed'1788'0002ULL);
}

TEST_CASE("Interval operations contain exact images, many boxes", "[interval][mpfr][.slow]") {
  check_interval_operations(3'000'000, 0x5eed'1788'0005ULL);
}

TEST_CASE("scale multiplies by 2^k with outward rounding", "[interval][mpfr]") {
  Gen gen(0x5eed'1788'0003ULL);
  mpfr_t m;
  mpfr_init2(m, 53);
  long not_tight = 0, run = 0;
  for (int i = 0; i < 100'000; ++i) {
    const Interval x = gen.interval();
    const int k = gen.uniform(-2200, 2200);
    const Interval z = scale(x, k);
    if (is_empty(x)) {
      REQUIRE(is_empty(z));
      continue;
    }
    ++run;
    mpfr_set_d(m, x.inf(), MPFR_RNDN);
    mpfr_mul_2si(m, m, k, MPFR_RNDN);  // exact: MPFR's exponent range is wide
    const double lo = mpfr_get_d(m, MPFR_RNDD);
    mpfr_set_d(m, x.sup(), MPFR_RNDN);
    mpfr_mul_2si(m, m, k, MPFR_RNDN);
    const double hi = mpfr_get_d(m, MPFR_RNDU);
    INFO("scale(" << hex(x) << ", " << k << ") = " << hex(z) << ", tightest [" << hex(lo) << ", " << hex(hi) << "]");
    REQUIRE(z.inf() <= lo);
    REQUIRE(hi <= z.sup());
    if (z.inf() != lo || z.sup() != hi) ++not_tight;
  }
  mpfr_clear(m);
  WARN("scale: " << run << " cases, " << not_tight << " not tightest");
  CHECK(not_tight == 0);
  CHECK(is_equal(scale(Interval(1.0, 3.0), 2), Interval(4.0, 12.0)));
  CHECK(is_equal(scale(Interval(1.0, 3.0), -1076), Interval(0.0, kDenorm)));
  CHECK(is_equal(scale(Interval(-kInf, 1.0), 2000), Interval(-kInf, kInf)));
}

// ---- set-based edge cases the 1788 vectors leave out -------------------------

TEST_CASE("Empty, entire and unbounded intervals", "[interval]") {
  const Interval e = Interval::empty();
  CHECK(is_empty(e));
  CHECK(is_empty(Interval(2.0, 1.0)));
  CHECK(is_empty(Interval(kInf, kInf)));
  CHECK(is_empty(Interval(-kInf, -kInf)));
  CHECK(is_empty(Interval(std::nan(""), 1.0)));
  CHECK(is_empty(Interval(std::nan(""))));
  // Interval(+inf) is [+inf, +inf], not empty (interval.hpp says why); it
  // behaves as the limit point, and inf - inf has no limit.
  CHECK_FALSE(is_empty(Interval(kInf)));
  CHECK(is_empty(Interval(kInf) - Interval(kInf)));
  CHECK(is_equal(Interval(kInf) - Interval(-kInf), Interval(kInf)));
  CHECK(is_empty(e + Interval(1.0)));
  CHECK(is_empty(e * Interval::entire()));
  CHECK(is_empty(Interval(1.0) / e));
  CHECK(is_empty(sqr(e)));
  CHECK(is_empty(sqrt(e)));
  CHECK(is_empty(abs(e)));
  CHECK(is_empty(-e));
  CHECK(is_empty(scale(e, 3)));
  CHECK(is_empty(intersect(Interval(1.0, 2.0), Interval(3.0, 4.0))));
  CHECK(std::isnan(mid(e)));
  CHECK(std::isnan(rad(e)));
  CHECK(std::isnan(width(e)));
  CHECK(mag(e) == kInf);  // IEEE 1788 says NaN; interval.hpp says why not
  CHECK(mig(e) == kInf);
  CHECK_FALSE(possibly_zero(e));
  CHECK_FALSE(certainly_positive(e));
  CHECK_FALSE(certainly_negative(e));
  CHECK_FALSE(certainly_nonnegative(e));
  CHECK_FALSE(contains(e, 0.0));
  CHECK(is_subset(e, Interval(1.0)));
  CHECK(is_bounded(e));
  CHECK_FALSE(is_bounded(Interval(0.0, kInf)));

  CHECK(mid(Interval(-kInf, 5.0)) == -kMax);
  CHECK(mid(Interval(5.0, kInf)) == kMax);
  CHECK(mid(Interval(0x1p1023, 0x1.8p1023)) == 0x1.4p1023);  // no overflow in the sum
  CHECK(mid(Interval(-kMax, kMax)) == 0.0);
  CHECK(rad(Interval(-kInf, 5.0)) == kInf);
  CHECK(rad(Interval(0.0, 1.0)) == 0.5);
  const Interval r(0.1, 0.7);
  CHECK(mid(r) - rad(r) <= r.inf());
  CHECK(mid(r) + rad(r) >= r.sup());
  CHECK(width(Interval(-kMax, kMax)) == kInf);

  CHECK(is_equal(Interval(1.0, 2.0) / Interval(0.0, 0.0), e));
  CHECK(is_equal(Interval(0.0, 30.0) / Interval(0.0, 3.0), Interval(0.0, kInf)));
  CHECK(is_equal(Interval(-30.0, 0.0) / Interval(0.0, 3.0), Interval(-kInf, 0.0)));
  CHECK(is_equal(Interval(0.0, 30.0) / Interval(-3.0, 0.0), Interval(-kInf, 0.0)));
  CHECK(is_equal(Interval(-30.0, -0.0) / Interval(-3.0, -0.0), Interval(0.0, kInf)));
  CHECK(is_equal(Interval(0.0, 30.0) / Interval(-3.0, 3.0), Interval::entire()));
  CHECK(is_equal(Interval(-1.0, 1.0) / Interval(0.0, 3.0), Interval::entire()));
  CHECK(is_equal(Interval(0.0) / Interval::entire(), Interval(0.0)));
}

TEST_CASE("Predicates say what they guarantee", "[interval]") {
  CHECK(certainly_positive(Interval(kDenorm, 1.0)));
  CHECK_FALSE(certainly_positive(Interval(0.0, 1.0)));
  CHECK(certainly_negative(Interval(-1.0, -kDenorm)));
  CHECK_FALSE(certainly_negative(Interval(-1.0, -0.0)));
  CHECK(certainly_nonnegative(Interval(-0.0, 1.0)));
  CHECK(possibly_zero(Interval(-0.0, -0.0)));
  CHECK(possibly_zero(Interval(-1.0, 0.0)));
  CHECK_FALSE(possibly_zero(Interval(kDenorm, 1.0)));
  CHECK(certainly_less(Interval(0.0, 1.0), Interval(ulps(1.0, 1), 2.0)));
  CHECK_FALSE(certainly_less(Interval(0.0, 1.0), Interval(1.0, 2.0)));
  CHECK(is_thin(Interval(3.0)));
  CHECK(contains(Interval(-kInf, 0.0), -kMax));
  CHECK(is_interior(Interval(-kInf, 0.0), Interval(-kInf, 1.0)));
  CHECK_FALSE(is_interior(Interval(-kInf, 1.0), Interval(-kInf, 1.0)));
  Interval acc(1.0);
  acc += Interval(2.0);
  acc *= Interval(3.0);
  acc -= Interval(1.0);
  acc /= Interval(4.0);
  CHECK(is_equal(acc, Interval(2.0)));
  std::ostringstream os;
  os << Interval(0.5, 1.0) << ' ' << Interval::empty();
  CHECK(os.str() == "[0.5, 1] [empty]");
}

// ---- enclose -----------------------------------------------------------------

namespace {

// The exact value of a decimal or rational literal as a GMP rational; the
// test's own small parser, independent of interval.cpp's.
void exact_rational(mpq_t q, const std::string& text) {
  const auto slash = text.find('/');
  if (slash != std::string::npos) {
    mpq_t n, d;
    mpq_inits(n, d, static_cast<mpq_ptr>(nullptr));
    exact_rational(n, text.substr(0, slash));
    exact_rational(d, text.substr(slash + 1));
    mpq_div(q, n, d);
    mpq_clears(n, d, static_cast<mpq_ptr>(nullptr));
    return;
  }
  std::string digits;
  long exp10 = 0;
  bool negative = false, in_fraction = false;
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') {
      in_fraction = true;
    } else {
      digits += text[i];
      if (in_fraction) --exp10;
    }
  }
  if (i < text.size()) exp10 += std::stol(text.substr(i + 1));
  mpz_t num, pow;
  mpz_inits(num, pow, static_cast<mpz_ptr>(nullptr));
  mpz_set_str(num, digits.c_str(), 10);
  mpz_ui_pow_ui(pow, 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  if (exp10 < 0) {
    mpq_set_num(q, num);
    mpq_set_den(q, pow);
  } else {
    mpz_mul(num, num, pow);
    mpq_set_z(q, num);
  }
  mpq_canonicalize(q);
  if (negative) mpq_neg(q, q);
  mpz_clears(num, pow, static_cast<mpz_ptr>(nullptr));
}

// -1, 0, +1 as the double d is below, equal to or above the rational q.
int compare(double d, const mpq_t q) {
  if (std::isinf(d)) return d > 0 ? 1 : -1;
  mpq_t dq;
  mpq_init(dq);
  mpq_set_d(dq, d);  // exact
  const int c = mpq_cmp(dq, q);
  mpq_clear(dq);
  return (c > 0) - (c < 0);
}

// Checks that enclose(text) holds the exact value and is at most two ulps
// wide; with exact_is_thin, that a binary64 value gives a thin interval (true
// for literals of up to 15 digits and a power of ten up to 10^22, which
// interval.cpp turns into one exact quotient or product).
void check_enclosure(const std::string& text, bool bounded = true, bool exact_is_thin = false) {
  const Interval x = Interval::enclose(text);
  mpq_t q;
  mpq_init(q);
  exact_rational(q, text);
  INFO("enclose(\"" << text << "\") = " << hex(x));
  CHECK(compare(x.inf(), q) <= 0);
  CHECK(compare(x.sup(), q) >= 0);
  if (bounded) {
    CHECK(x.sup() <= ulps(x.inf(), 2));
    // An exact binary64 value gives a thin interval.
    const double nearest = mpq_get_d(q);  // truncates, exact when q is a double
    if (exact_is_thin && compare(nearest, q) == 0) CHECK(is_thin(x));
  }
  mpq_clear(q);
}

}  // namespace

TEST_CASE("enclose holds the exact decimal or rational value", "[interval][enclose]") {
  for (const char* t : {"3/26", "7/13", "0.086", "0.1", "1e-3", "-2.5", "1", "123456789012345678901234567890",
                        "1e-400", "-3/26", "2/4", "0", "-0.0", "1e22", "1e23", "123456789012345", "1234567890123456",
                        "0.000000000000000000000001", "4.9e-324", "2.2250738585072014e-308", "1.7976931348623157e308",
                        "1.7976931348623158e308", "9007199254740993", "1e-3/7e2", "+5", "  0.25  "}) {
    std::string s = t;
    s.erase(0, s.find_first_not_of(' '));
    s.erase(s.find_last_not_of(' ') + 1);
    if (std::string(t) != s) {  // surrounding white space is allowed
      CHECK(is_equal(Interval::enclose(t), Interval::enclose(s)));
      continue;
    }
    check_enclosure(s);
  }
  for (const char* t : {"0", "-0.0", "1", "-2.5", "+5", "2/4", "0.25", "1e22", "123456789012345", "-15/30"}) {
    check_enclosure(t, true, true);  // exact binary64 values, short literals: thin
  }
  CHECK(is_equal(Interval::enclose("1"), Interval(1.0)));
  CHECK(is_equal(Interval::enclose("-2.5"), Interval(-2.5)));
  CHECK(is_equal(Interval::enclose("-3/26"), -Interval::enclose("3/26")));
  // Beyond the binary64 range the enclosure is [max, +inf]: it still holds
  // the value, so enclose does not throw; a caller that needs a bounded
  // parameter checks is_bounded.
  check_enclosure("1e400", false);
  CHECK(is_equal(Interval::enclose("1e400"), Interval(kMax, kInf)));
  CHECK(is_equal(Interval::enclose("-1e400"), Interval(-kInf, -kMax)));
  CHECK_FALSE(is_bounded(Interval::enclose("1e400")));
}

TEST_CASE("enclose at the exponent extremes, in the subnormals and on long digit strings", "[interval][enclose]") {
  for (const char* t : {"1e308", "-1e308", "1e-308", "1e-320", "-1e-320", "5e-324", "2.4703282292062327e-324",
                        "2.4703282292062328e-324", "1e-400", "1e-99999", "-0", "2.2250738585072011e-308"}) {
    check_enclosure(t);
  }
  const std::string long_integer = "9" + std::string(299, '7');  // 300 digits, about 9.8e299
  const std::string long_fraction = "0." + std::string(320, '0') + "123456789123456789123456789";
  for (const std::string& t : {long_integer, long_fraction}) check_enclosure(t);
  // A quotient of two enclosures: a few ulps, not two.
  const std::string long_quotient = "1" + std::string(200, '3') + "/3" + std::string(200, '1');
  for (const std::string& t : {std::string("7/13"), std::string("-7/13"), std::string("1/3e-300"),
                               std::string("1e-300/3"), std::string("0/5"), long_quotient}) {
    check_enclosure(t, false);
    const Interval x = Interval::enclose(t);
    CHECK(x.sup() <= ulps(x.inf(), 8));
  }
  for (const char* t : {"1e400", "1e100000", "-1e100000", "1e308/1e-308"}) check_enclosure(t, false);
  CHECK(is_equal(Interval::enclose("1e100000"), Interval(kMax, kInf)));
  CHECK(is_equal(Interval::enclose("1e-100000"), Interval(-kDenorm, kDenorm)));
  // "-0" is zero: the thin interval at +0, so nothing prints -0.
  CHECK(is_equal(Interval::enclose("-0"), Interval(0.0)));
  CHECK_FALSE(std::signbit(Interval::enclose("-0").inf()));
  CHECK_FALSE(std::signbit(Interval::enclose("-0/7").sup()));
  // A denominator whose enclosure reaches 0 is still known nonzero, so the
  // quotient is a half-line on the right side of 0, not an error.
  CHECK(is_equal(Interval::enclose("1/1e-400"), Interval(kMax, kInf)));
  CHECK(is_equal(Interval::enclose("-1/1e-400"), Interval(-kInf, -kMax)));
  CHECK(is_equal(Interval::enclose("1/-1e-400"), Interval(-kInf, -kMax)));
  CHECK(is_equal(Interval::enclose("0/1e-400"), Interval(0.0)));
  // One exponent limit (dexcube/literal.hpp) for this and the exact layers.
  CHECK_THROWS_AS(Interval::enclose("1e100001"), dexcube::LiteralError);
  CHECK_THROWS_AS(Interval::enclose("1e-100001"), dexcube::LiteralError);
  CHECK_THROWS_AS(Interval::enclose("1/0"), dexcube::LiteralError);
}

TEST_CASE("enclose rejects malformed literals", "[interval][enclose]") {
  for (const char* t : {"abc", "1/0", "", "1..2", "nan", "inf", "-inf", "infinity", " ", "+", "-", ".", "1e", "1e+",
                        "e5", "1/", "/2", "1/2/3", "0x10", "1,5", "1.5.", "--1", "1 2", "0/0", "1/0.0", "1/-0",
                        "3/26x", "1e5.5"}) {
    INFO("enclose(\"" << t << "\")");
    CHECK_THROWS_AS(Interval::enclose(t), std::invalid_argument);
  }
}

TEST_CASE("enclose on random decimals and rationals", "[interval][enclose]") {
  Gen gen(0x5eed'1788'0004ULL);
  for (int i = 0; i < 3000; ++i) {
    std::string s = gen.coin() ? "-" : "";
    const int n = gen.uniform(1, 25);
    for (int k = 0; k < n; ++k) s += static_cast<char>('0' + gen.uniform(0, 9));
    if (gen.coin()) s.insert(s.size() - static_cast<std::size_t>(gen.uniform(0, n - 1)), 1, '.');
    if (gen.coin()) s.append(1, 'e').append(std::to_string(gen.uniform(-340, 320)));
    if (s.find_first_of("123456789") == std::string::npos) s += "1";  // keep denominators non-zero
    if (i % 3 == 0) {
      std::string d = std::to_string(gen.uniform(1, 1'000'000));
      if (gen.coin()) d.append(1, 'e').append(std::to_string(gen.uniform(-20, 20)));
      s.append(1, '/').append(d);
    }
    const bool bounded = std::fabs(std::strtod(s.c_str(), nullptr)) < 1e300;  // leaves out overflow
    check_enclosure(s, bounded && s.find('/') == std::string::npos);
    if (s.find('/') != std::string::npos && bounded) {
      // A quotient of two enclosures: a few ulps, not two.
      const Interval x = Interval::enclose(s);
      if (std::fabs(x.inf()) > 1e-290 && std::fabs(x.sup()) < 1e290) CHECK(x.sup() <= ulps(x.inf(), 8));
    }
  }
}
