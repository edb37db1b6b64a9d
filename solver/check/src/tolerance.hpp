// Tolerances (docs/certificate.md, "What a valid tolerance certificate
// proves"): a mechanism literal "1 ± 0.001" (or "1 +- 0.001") is the
// closed interval [1 - 0.001, 1 + 0.001] of machines. The checker keeps
// each such interval's ends exactly (GMP rationals), so that a machine
// said to lie in the box is compared with it exactly, and replays the
// lower bound with its model evaluated on interval parameters: a piece
// proven inside W with every parameter an enclosure of its interval is
// inside W(theta) for every theta of the box, the model's interval
// evaluation being an enclosure of it at every (p, theta).
#pragma once

#include <gmp.h>

#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "machine.hpp"

namespace check {

// An exact rational (GMP), copyable.
class Exact {
 public:
  Exact();
  Exact(const Exact& other);
  Exact& operator=(const Exact& other);
  ~Exact();
  // A decimal ("0.086", "-1.5e-3") or "p/q" literal of decimals; nullopt
  // when the text is neither.
  static std::optional<Exact> of_literal(const std::string& text);
  // A finite double, exactly.
  static Exact of_double(double x);
  friend Exact operator+(const Exact& a, const Exact& b);
  friend Exact operator-(const Exact& a, const Exact& b);
  Exact half() const;
  friend int compare(const Exact& a, const Exact& b);
  int sign() const;
  // "p" or "p/q" in lowest terms, which I::from_literal reads exactly.
  std::string literal() const;
  // An enclosure (MPFI at 128 bits, rounded outward to doubles).
  I enclosure() const;

 private:
  mpq_t q_;
};

// The parts of a literal with a tolerance sign; nullopt when it has none.
// `error` is set (and nullopt returned) when it has one but is not
// "VALUE ± TOLERANCE" with two literals and a tolerance >= 0.
struct ToleranceText {
  std::string value, tolerance;
  Exact lower, upper;  // value - tolerance, value + tolerance, exactly
};
std::optional<ToleranceText> split_tolerance(const std::string& text, std::string& error);
bool has_tolerance_sign(const std::string& text);

// One toleranced parameter of problem.mechanism: its key as dexcube names
// it ("mechanism.leg_length", "mechanism.leg[0].elevation"), the places in
// problem.mechanism that hold it (a custom leg's length that repeats
// mechanism.leg_length's literal is that parameter, as dexcube reads it),
// and its interval's exact ends.
struct Parameter {
  std::string key;
  std::vector<nlohmann::json::json_pointer> places;
  std::string literal;  // as written: "1 ± 0.001"
  Exact lower, upper;
};

// Every toleranced literal of problem.mechanism (an error for a malformed
// one). Literals with a tolerance elsewhere in the problem are not
// parameters; the checker's literal() refuses them.
std::vector<Parameter> toleranced_parameters(const nlohmann::json& problem);

// The place in problem.mechanism of a parameter named as dexcube names it
// ("mechanism.base_radius", "mechanism.leg[0].offset[1]"); nullopt when
// the name is not of that form or the problem holds no literal there.
std::optional<nlohmann::json::json_pointer> parameter_place(const nlohmann::json& problem, const std::string& key);

// The problem with every place of `p` holding `literal` instead.
nlohmann::json with_literal(nlohmann::json problem, const Parameter& p, const std::string& literal);

// The machines of a parameter box, to replay a test over all of them:
// node 0 is the whole box; node n halves parameter level(n) mod P of its
// box at the midpoint (exactly), its halves nodes 2n + 1 (lower) and
// 2n + 2 (upper), down to `depth` levels; a node's machine is built when
// a test first needs it. Without parameters, one node.
class Family {
 public:
  // `build` makes the machine of a problem (main.cpp's machine_of).
  Family(const nlohmann::json& problem, std::vector<Parameter> params, int depth,
         std::function<Machine(const nlohmann::json&)> build);
  // One machine (no parameters): the tests of machine.cpp, unchanged.
  explicit Family(Machine m);

  const Machine& whole() const { return *whole_; }
  const std::vector<Parameter>& parameters() const { return params_; }
  bool toleranced() const { return !params_.empty(); }

  // Proven for every machine of the box: the box x is inside W, bisecting
  // x up to x_depth times and the parameter box up to the family's depth
  // where undecided (whichever makes the pencils' entries wider), at most
  // kBudget tests; outside likewise.
  bool inside(const Box& x, int x_depth) const;
  bool outside(const Box& x, int x_depth) const;
  bool pair(const Box& c, const std::array<std::array<double, 3>, 2>& s, double h, const std::array<int, 2>& pencils,
            const std::array<double, 2>& weights, int depth) const;

  // Raises the family's budget in all by kPerBox tests for each of `boxes`
  // boxes a certificate lists (check_all), so that a pave of 460k leaves
  // is not cut short by a budget sized for one cube's pieces.
  void allow(std::size_t boxes) const;

 private:
  // At most this many tests a box, and in all kTotal plus kPerBox a listed
  // box (a forged certificate must not keep the checker for hours: its
  // cost stays linear in its size, as without tolerances, where an outside
  // box may take 8191 tests; a genuine one's pieces took at most 1459 tests
  // each, tests/check's and the corpus's certificates, and the Orthoglide's
  // paving with leg_length 1 ± 0.001 at accuracy 0.01, 462k inner and outer
  // leaves, about 80 on average); a box left undecided by a spent budget is
  // not proven.
  static constexpr std::size_t kBudget = std::size_t{1} << 13;
  static constexpr std::size_t kTotal = std::size_t{1} << 24;
  static constexpr std::size_t kPerBox = std::size_t{1} << 8;
  struct Cache {
    std::atomic<std::size_t> tests{0};
    std::atomic<std::size_t> allowed{kTotal};
    std::mutex mutex;
    std::map<std::size_t, std::shared_ptr<const Machine>> machines;
  };
  static std::size_t level(std::size_t node);
  nlohmann::json sub_problem(std::size_t node) const;
  // At most this many machines kept (a few hundred bytes each).
  static constexpr std::size_t kCached = std::size_t{1} << 17;
  std::shared_ptr<const Machine> node(std::size_t n) const;
  bool has_children(std::size_t n) const;
  double parameter_share(const Box& x, std::size_t node) const;
  bool prove(const Box& x, std::size_t node, int x_depth, bool want_inside, std::size_t& budget) const;
  bool prove_pair(std::size_t node, const std::function<bool(const Machine&)>& holds) const;

  std::vector<Parameter> params_;
  int depth_ = 0;
  nlohmann::json problem_;
  std::function<Machine(const nlohmann::json&)> build_;
  std::shared_ptr<const Machine> whole_;
  std::shared_ptr<Cache> cache_;  // shared by copies: the same family
};

}  // namespace check
