#include "tolerance.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

namespace check {

Exact::Exact() { mpq_init(q_); }
Exact::Exact(const Exact& other) : Exact() { mpq_set(q_, other.q_); }
Exact& Exact::operator=(const Exact& other) {
  mpq_set(q_, other.q_);
  return *this;
}
Exact::~Exact() { mpq_clear(q_); }

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// [+-]digits[.digits][(e|E)[+-]digits], at least one digit in the
// mantissa, exactly as a rational.
bool decimal(const std::string& t, mpq_t out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
  std::string digits;
  long fraction = 0;
  bool point = false;
  for (; i < t.size(); ++i) {
    const char c = t[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digits += c;
      if (point) ++fraction;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (digits.empty() || digits.size() > 4000) return false;
  long exponent = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    bool minus = false;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) minus = t[i++] == '-';
    if (i == t.size()) return false;
    for (; i < t.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
      exponent = exponent * 10 + (t[i] - '0');
      if (exponent > 4000) return false;  // far beyond the doubles: not a parameter
    }
    if (minus) exponent = -exponent;
  }
  if (i != t.size()) return false;
  mpz_t num, scale;
  mpz_init_set_str(num, digits.c_str(), 10);
  mpz_init(scale);
  const long e = exponent - fraction;
  mpz_ui_pow_ui(scale, 10, static_cast<unsigned long>(e < 0 ? -e : e));
  if (e >= 0) {
    mpz_mul(num, num, scale);
    mpz_set_ui(scale, 1);
  }
  if (negative) mpz_neg(num, num);
  mpq_set_num(out, num);
  mpq_set_den(out, scale);
  mpq_canonicalize(out);
  mpz_clears(num, scale, static_cast<mpz_ptr>(nullptr));
  return true;
}

constexpr const char* kPlusMinus = "\xc2\xb1";  // U+00B1

}  // namespace

std::optional<Exact> Exact::of_literal(const std::string& text) {
  const std::string t = trim(text);
  Exact out;
  const auto slash = t.find('/');
  if (slash == std::string::npos) {
    if (!decimal(t, out.q_)) return std::nullopt;
    return out;
  }
  Exact p, q;
  if (!decimal(t.substr(0, slash), p.q_) || !decimal(t.substr(slash + 1), q.q_)) return std::nullopt;
  if (mpq_sgn(q.q_) <= 0) return std::nullopt;
  mpq_div(out.q_, p.q_, q.q_);
  return out;
}

Exact Exact::of_double(double x) {
  Exact out;
  mpq_set_d(out.q_, x);  // exact for a finite double
  return out;
}

Exact operator+(const Exact& a, const Exact& b) {
  Exact r;
  mpq_add(r.q_, a.q_, b.q_);
  return r;
}
Exact operator-(const Exact& a, const Exact& b) {
  Exact r;
  mpq_sub(r.q_, a.q_, b.q_);
  return r;
}
Exact Exact::half() const {
  Exact r;
  mpq_div_2exp(r.q_, q_, 1);
  return r;
}
int compare(const Exact& a, const Exact& b) { return mpq_cmp(a.q_, b.q_); }
int Exact::sign() const { return mpq_sgn(q_); }

std::string Exact::literal() const {
  char* s = mpq_get_str(nullptr, 10, q_);
  std::string out(s);
  void (*release)(void*, std::size_t) = nullptr;
  mp_get_memory_functions(nullptr, nullptr, &release);
  release(s, out.size() + 1);
  return out;
}

I Exact::enclosure() const {
  // the rational rounded down and up to 53 bits: the tightest doubles
  mpfr_t lo, hi;
  mpfr_inits2(53, lo, hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(lo, q_, MPFR_RNDD);
  mpfr_set_q(hi, q_, MPFR_RNDU);
  const I out = I::from_ends(mpfr_get_d(lo, MPFR_RNDD), mpfr_get_d(hi, MPFR_RNDU));
  mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr));
  return out;
}

bool has_tolerance_sign(const std::string& text) {
  return text.find(kPlusMinus) != std::string::npos || text.find("+-") != std::string::npos;
}

std::optional<ToleranceText> split_tolerance(const std::string& text, std::string& error) {
  error.clear();
  std::size_t at = text.find(kPlusMinus), width = 2;
  if (at == std::string::npos) at = text.find("+-");
  if (at == std::string::npos) return std::nullopt;
  const std::string rest = text.substr(at + width);
  if (has_tolerance_sign(rest) || (text.find(kPlusMinus) != std::string::npos && text.find("+-") != std::string::npos)) {
    error = "more than one tolerance sign";
    return std::nullopt;
  }
  ToleranceText out;
  out.value = trim(text.substr(0, at));
  out.tolerance = trim(rest);
  const std::optional<Exact> v = Exact::of_literal(out.value), t = Exact::of_literal(out.tolerance);
  if (!v || !t) {
    error = "expected VALUE ± TOLERANCE, two decimal or rational literals";
    return std::nullopt;
  }
  if (t->sign() < 0) {
    error = "expected a tolerance >= 0";
    return std::nullopt;
  }
  out.lower = *v - *t;
  out.upper = *v + *t;
  return out;
}

namespace {

using nlohmann::json;

// dexcube's name of the place: mechanism.leg[0].offset[1]
std::string key_of(const std::vector<std::string>& path) {
  std::string out = "mechanism";
  for (const std::string& part : path) {
    const bool index = !part.empty() && std::isdigit(static_cast<unsigned char>(part[0]));
    out += index ? "[" + part + "]" : "." + part;
  }
  return out;
}

void scan(const json& j, std::vector<std::string>& path, std::vector<Parameter>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      path.push_back(key);
      scan(value, path, out);
      path.pop_back();
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      path.push_back(std::to_string(i));
      scan(j[i], path, out);
      path.pop_back();
    }
  } else if (j.is_string() && has_tolerance_sign(j.get<std::string>())) {
    std::string error;
    const std::optional<ToleranceText> t = split_tolerance(j.get<std::string>(), error);
    const std::string key = key_of(path);
    if (!t) throw std::invalid_argument("problem." + key + ": " + error);
    std::string pointer = "/mechanism";
    for (const std::string& part : path) pointer += "/" + part;
    out.push_back({key, {json::json_pointer(pointer)}, j.get<std::string>(), t->lower, t->upper});
  }
}

}  // namespace

std::vector<Parameter> toleranced_parameters(const json& problem) {
  std::vector<Parameter> found;
  if (!problem.is_object() || !problem.contains("mechanism")) return found;
  std::vector<std::string> path;
  scan(problem.at("mechanism"), path, found);
  // A custom leg's length written as mechanism.leg_length's literal is that
  // parameter (dexcube's loader: the legs' default length), one interval.
  std::vector<Parameter> out;
  const Parameter* shared = nullptr;
  for (const Parameter& p : found) {
    if (p.key == "mechanism.leg_length") shared = &p;
  }
  for (const Parameter& p : found) {
    const bool leg_length = p.key.rfind("mechanism.leg[", 0) == 0 && p.key.size() > 7 &&
                            p.key.compare(p.key.size() - 7, 7, ".length") == 0;
    if (shared != nullptr && leg_length && p.literal == shared->literal) continue;
    out.push_back(p);
  }
  for (Parameter& p : out) {
    if (p.key != "mechanism.leg_length") continue;
    for (const Parameter& q : found) {
      const bool leg_length = q.key.rfind("mechanism.leg[", 0) == 0 && q.key.size() > 7 &&
                              q.key.compare(q.key.size() - 7, 7, ".length") == 0;
      if (leg_length && q.literal == p.literal) p.places.push_back(q.places.front());
    }
  }
  return out;
}

std::optional<json::json_pointer> parameter_place(const json& problem, const std::string& key) {
  const std::string head = "mechanism.";
  if (key.rfind(head, 0) != 0) return std::nullopt;
  std::string pointer = "/mechanism";
  std::string part;
  const auto flush = [&] {
    if (part.empty()) return false;
    pointer += "/" + part;
    part.clear();
    return true;
  };
  for (std::size_t i = head.size(); i < key.size(); ++i) {
    const char c = key[i];
    if (c == '.') {
      if (!flush()) return std::nullopt;
    } else if (c == '[') {
      if (!flush()) return std::nullopt;
      const std::size_t close = key.find(']', i);
      if (close == std::string::npos || close == i + 1) return std::nullopt;
      const std::string index = key.substr(i + 1, close - i - 1);
      if (index.find_first_not_of("0123456789") != std::string::npos || index.size() > 3) return std::nullopt;
      pointer += "/" + index;
      i = close;
      if (i + 1 < key.size() && key[i + 1] != '.' && key[i + 1] != '[') return std::nullopt;
      if (i + 1 < key.size() && key[i + 1] == '.') ++i;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      part += c;
    } else {
      return std::nullopt;
    }
  }
  flush();
  const json::json_pointer place(pointer);
  if (!problem.contains(place) || !problem.at(place).is_string()) return std::nullopt;
  return place;
}

json with_literal(json problem, const Parameter& p, const std::string& literal) {
  for (const json::json_pointer& place : p.places) problem[place] = literal;
  return problem;
}

Family::Family(Machine m) : depth_(0), whole_(std::make_shared<Machine>(std::move(m))) {}

Family::Family(const json& problem, std::vector<Parameter> params, int depth,
               std::function<Machine(const json&)> build)
    : params_(std::move(params)),
      depth_(params_.empty() ? 0 : depth),
      problem_(problem),
      build_(std::move(build)),
      cache_(std::make_shared<Cache>()) {
  whole_ = std::make_shared<Machine>(build_(sub_problem(0)));
}

std::size_t Family::level(std::size_t node) {
  std::size_t out = 0;
  for (std::size_t k = node + 1; k > 1; k >>= 1) ++out;
  return out;
}

json Family::sub_problem(std::size_t node) const {
  // the node's box: from the root, each level halving parameter level mod P
  std::vector<std::pair<Exact, Exact>> box;
  for (const Parameter& p : params_) box.emplace_back(p.lower, p.upper);
  std::vector<std::size_t> path;
  for (std::size_t n = node; n > 0; n = (n - 1) / 2) path.push_back(n);
  for (std::size_t step = path.size(); step-- > 0;) {
    const std::size_t n = path[step];
    auto& [lo, hi] = box[level((n - 1) / 2) % params_.size()];
    const Exact mid = (lo + hi).half();
    (n % 2 == 1 ? hi : lo) = mid;  // 2n + 1 the lower half, 2n + 2 the upper
  }
  json sub = problem_;
  for (std::size_t k = 0; k < params_.size(); ++k) {
    const auto& [lo, hi] = box[k];
    // the interval [lo, hi] as "m ± r", both exact rationals
    sub = with_literal(std::move(sub), params_[k], (lo + hi).half().literal() + " ± " + (hi - lo).half().literal());
  }
  return sub;
}

std::shared_ptr<const Machine> Family::node(std::size_t n) const {
  if (n == 0) return whole_;
  {
    const std::lock_guard<std::mutex> lock(cache_->mutex);
    const auto it = cache_->machines.find(n);
    if (it != cache_->machines.end()) return it->second;
  }
  // built outside the lock (MPFI, JSON); a twin built by another thread
  // at the same time is the same machine, and the first one stays. Past
  // kCached machines (a forged certificate could ask for a new one at
  // every test) they are built for the test and not kept.
  auto built = std::make_shared<const Machine>(build_(sub_problem(n)));
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  if (cache_->machines.size() >= kCached) return built;
  return cache_->machines.emplace(n, std::move(built)).first->second;
}

bool Family::has_children(std::size_t n) const { return !params_.empty() && static_cast<int>(level(n)) < depth_; }

// The parameters' share of the pencils' widest entry over (x, node): the
// entry's width at x's midpoint over the parameter box, over its width on
// the whole box (NaN, read as x's, where the pencils are undefined).
double Family::parameter_share(const Box& x, std::size_t node) const {
  const std::shared_ptr<const Machine> held = this->node(node);
  const Machine& m = *held;
  std::array<double, 3> mid{};
  for (std::size_t k = 0; k < 3; ++k) mid[k] = 0.5 * (x.lo[k] + x.hi[k]);
  const Box c{mid, mid};
  double whole = 0.0, params = 0.0;
  for (int which = 0; which < 2; ++which) {
    const auto over = pencil_enclosure(m, x, which), at = pencil_enclosure(m, c, which);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        whole = std::max(whole, over[i][j].sup_up() - over[i][j].inf_down());
        params = std::max(params, at[i][j].sup_up() - at[i][j].inf_down());
      }
    }
  }
  return params / whole;
}

bool Family::prove(const Box& x, std::size_t node, int x_depth, bool want_inside, std::size_t& budget) const {
  if (budget == 0) return false;
  --budget;
  // and at most the family's allowance over all (all pieces, all threads)
  if (cache_->tests.fetch_add(1, std::memory_order_relaxed) >= cache_->allowed.load(std::memory_order_relaxed)) {
    return false;
  }
  const std::shared_ptr<const Machine> held = this->node(node);
  const Machine& m = *held;
  // inside: also by the entries' perturbation bound, which the
  // parameters' dependency spoils far less than the determinant
  if (want_inside ? check::inside(m, x) || inside_entrywise(m, x) : check::outside(m, x)) return true;
  const std::size_t lower = 2 * node + 1;
  const bool can_split_params = has_children(node);
  if (!can_split_params && x_depth == 0) return false;
  // halve what makes the enclosures wide: the parameter box when its share
  // of the widest pencil entry is over half, else x
  const bool split_params = can_split_params && (x_depth == 0 || parameter_share(x, node) > 0.5);
  if (split_params) {
    return prove(x, lower, x_depth, want_inside, budget) && prove(x, lower + 1, x_depth, want_inside, budget);
  }
  const auto halves = bisect(x, widest(x, m.dim));
  return prove(halves[0], node, x_depth - 1, want_inside, budget) &&
         prove(halves[1], node, x_depth - 1, want_inside, budget);
}

void Family::allow(std::size_t boxes) const {
  if (!toleranced()) return;
  const std::size_t cap = std::numeric_limits<std::size_t>::max() / 2;
  const std::size_t more = boxes > cap / kPerBox ? cap : kPerBox * boxes;
  std::size_t now = cache_->allowed.load();
  while (!cache_->allowed.compare_exchange_weak(now, now > cap - more ? cap : now + more)) {
  }
}

bool Family::inside(const Box& x, int x_depth) const {
  if (!toleranced()) return inside_by_bisection(whole(), x, x_depth);
  std::size_t budget = kBudget;
  return prove(x, 0, x_depth, true, budget);
}

bool Family::outside(const Box& x, int x_depth) const {
  if (!toleranced()) return outside_by_bisection(whole(), x, x_depth);
  std::size_t budget = kBudget;
  return prove(x, 0, x_depth, false, budget);
}

bool Family::prove_pair(std::size_t node, const std::function<bool(const Machine&)>& holds) const {
  if (holds(*this->node(node))) return true;
  const std::size_t lower = 2 * node + 1;
  return has_children(node) && prove_pair(lower, holds) && prove_pair(lower + 1, holds);
}

bool Family::pair(const Box& c, const std::array<std::array<double, 3>, 2>& s, double h,
                  const std::array<int, 2>& pencils, const std::array<double, 2>& weights, int depth) const {
  return prove_pair(0, [&](const Machine& m) { return pair_holds(m, c, s, h, pencils, weights, depth); });
}

}  // namespace check
