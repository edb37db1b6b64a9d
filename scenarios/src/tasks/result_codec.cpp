#include "result_codec.hpp"

#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>

namespace dexcube::scenarios {
namespace {

// The layout, in order; the length of the whole is checked on decoding. An
// optional point is a flag (1: present) and three coordinates (0 when absent).
constexpr std::size_t kLength = 1 + 1 + 3 + 2 + 1 + 6 + 3 + 6 + 1 + 3 + 1 + 8;

class Reader {
 public:
  explicit Reader(const std::vector<double>& d) : d_(d) {}
  double next() { return d_.at(at_++); }
  std::size_t count() {
    const double x = next();
    if (!(x >= 0.0) || x != std::trunc(x) || x > 9007199254740992.0) throw std::runtime_error("bad count in a result");
    return static_cast<std::size_t>(x);
  }
  bool flag() {
    const std::size_t x = count();
    if (x > 1) throw std::runtime_error("bad flag in a result");
    return x == 1;
  }
  std::optional<Point> point() {
    const bool present = flag();
    Point p{};
    for (double& x : p) x = next();
    if (!present) return std::nullopt;
    return p;
  }
  Interval interval() {
    const double lo = next(), hi = next();
    return Interval(lo, hi);
  }

 private:
  const std::vector<double>& d_;
  std::size_t at_ = 0;
};

void push_point(std::vector<double>& d, const std::optional<Point>& p) {
  d.push_back(p ? 1.0 : 0.0);
  for (double x : p.value_or(Point{})) d.push_back(x);
}

}  // namespace

std::vector<double> encode_result(const LargestCubeResult& r) {
  std::vector<double> d;
  d.reserve(kLength);
  d.push_back(r.dimension);
  push_point(d, r.center);
  d.push_back(r.edge);
  d.push_back(r.edge_upper);
  d.push_back(static_cast<double>(static_cast<int>(r.termination)));
  for (const Interval& j : r.joint_ranges) d.push_back(j.inf()), d.push_back(j.sup());
  for (double s : r.strokes) d.push_back(s);
  for (const Interval& p : r.psi_range) d.push_back(p.inf()), d.push_back(p.sup());
  push_point(d, r.binding_point);
  d.push_back(r.binding_distance);
  const LargestCubeStats& s = r.stats;
  for (std::size_t n : {s.boxes, s.verifications, s.local_solves, s.proposals_tried, s.proposals_accepted,
                        s.witnesses}) {
    d.push_back(static_cast<double>(n));
  }
  d.push_back(s.threads);
  d.push_back(s.seconds);
  return d;
}

LargestCubeResult decode_result(const std::vector<double>& data) {
  if (data.size() != kLength) throw std::runtime_error("a sweep point's result has the wrong length");
  Reader in(data);
  LargestCubeResult r;
  r.dimension = static_cast<int>(in.count());
  r.center = in.point();
  r.edge = in.next();
  r.edge_upper = in.next();
  const std::size_t t = in.count();
  if (t > static_cast<std::size_t>(Termination::Empty)) throw std::runtime_error("bad termination in a result");
  r.termination = static_cast<Termination>(t);
  for (Interval& j : r.joint_ranges) j = in.interval();
  for (double& s : r.strokes) s = in.next();
  for (Interval& p : r.psi_range) p = in.interval();
  r.binding_point = in.point();
  r.binding_distance = in.next();
  LargestCubeStats& s = r.stats;
  for (std::size_t* n : {&s.boxes, &s.verifications, &s.local_solves, &s.proposals_tried, &s.proposals_accepted,
                         &s.witnesses}) {
    *n = in.count();
  }
  s.threads = static_cast<int>(in.count());
  s.seconds = in.next();
  return r;
}

}  // namespace dexcube::scenarios
