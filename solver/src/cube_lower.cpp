#include "cube_lower.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dexcube/box.hpp"
#include "dexcube/local/local_search.hpp"
#include "dexcube/prove_cube.hpp"

namespace dexcube::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Verifications of the quick refutation before a certificate.
constexpr std::size_t kRefuteBudget = 3000;

}  // namespace

LowerCertifier::LowerCertifier(const Mechanism& mech, const Criteria& criteria, const Criteria& model,
                               const LargestCubeOptions& options, int threads, tbb::task_arena& arena,
                               const Deadline& deadline, const UpperProver& upper)
    : mech_(mech),
      criteria_(criteria),
      model_(model),
      options_(options),
      dim_(mech.dimension()),
      threads_(threads),
      arena_(arena),
      deadline_(deadline),
      upper_(upper),
      record_(options.record_evidence) {}

CertifyResult LowerCertifier::certify_split(const Box& box, const Criteria& criteria, std::size_t budget,
                                            bool record) const {
  std::vector<Box> pieces{box};
  for (int k = 0; k < dim_; ++k) {
    std::vector<Box> next;
    for (const Box& b : pieces) {
      const auto halves = bisect(b, k);
      next.push_back(halves[0]);
      next.push_back(halves[1]);
    }
    pieces = std::move(next);
  }
  std::vector<CertifyResult> parts(pieces.size());
  const std::size_t each = budget / pieces.size() + 1;
  std::size_t spent = 0;
  auto run_round = [&](const std::vector<std::size_t>& which, std::size_t share) {
    auto run = [&](std::size_t j) {
      const std::size_t i = which[j];
      parts[i] = certify_inside(mech_, pieces[i], criteria, {share, 1e-12, record, deadline_});
    };
    if (threads_ > 1) {
      arena_.execute([&] { tbb::parallel_for(std::size_t(0), which.size(), run); });
    } else {
      for (std::size_t j = 0; j < which.size(); ++j) run(j);
    }
    for (const std::size_t i : which) spent += parts[i].boxes;
  };
  std::vector<std::size_t> all(pieces.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  run_round(all, each);
  std::vector<std::size_t> starved;  // Unknown only for want of budget
  bool others_inside = true;
  std::size_t finished = 0;  // spent by the pieces proven Inside
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const CertifyResult& r = parts[i];
    if (r.verdict == Verdict::Unknown && !r.stopped && r.boxes >= each) {
      starved.push_back(i);
    } else if (r.verdict != Verdict::Inside) {
      others_inside = false;
    } else {
      finished += r.boxes;
    }
  }
  if (others_inside && !starved.empty() && finished < budget) {
    const std::size_t share = (budget - finished) / starved.size();
    if (share > each) run_round(starved, share);
  }
  CertifyResult out;
  out.verdict = Verdict::Inside;
  out.boxes = spent;
  for (const CertifyResult& r : parts) {
    out.stopped = out.stopped || r.stopped;
    out.leaves.insert(out.leaves.end(), r.leaves.begin(), r.leaves.end());
    if (r.verdict == Verdict::Outside) out.verdict = Verdict::Outside;
    if (r.verdict == Verdict::Unknown && out.verdict == Verdict::Inside) out.verdict = Verdict::Unknown;
  }
  return out;
}

Candidate LowerCertifier::certify_proposal(const Point& c, double h, double floor, std::size_t budget,
                                           std::size_t& verifications, std::vector<Point>& found) const {
  // Not closer to the guess than 1e-8 h: a cube that touches the boundary
  // that closely costs the whole budget, whatever the accuracy asked.
  const double tau = std::min(std::max(options_.accuracy / 16.0, 1e-8 * h), h / 64.0);
  double step = tau;
  Candidate out;
  for (int attempt = 0; attempt < 3; ++attempt, step *= 4.0) {
    const double try_h = h - step;
    if (!(try_h > 0.0) || try_h <= floor || deadline_.passed()) break;
    out.tried = true;
    const Box cube = cube_box(c, try_h, dim_);
    // Cheap refutations first: a denser worst-point search (5 points per
    // axis, four descents), then a short bisection. certify_inside stops at the first piece
    // it cannot split (where the cube crosses the boundary of W), and a
    // cube across a thin wall of non-dextrous points (near singularities)
    // would spend its whole budget there; a short bisection that goes on
    // past such pieces often finds a piece proven outside instead. Its
    // centre is then a witness that bounds the boxes near it, so that
    // their guesses stop crossing the wall.
    const local::WorstPoint worst = local::worst_point(mech_, model_, cube, local::Backend::Nlopt, true, 0.0, 4);
    if (worst.margin < 0.0) {
      Point w = worst.point;
      if (upper_.prove_witness(c, w, verifications)) {
        found.push_back(w);
        break;
      }
    }
    const ProveResult quick = prove_cube(mech_, cube, criteria_, {kRefuteBudget, 1e-9, false, deadline_});
    verifications += quick.verifications;
    if (quick.witness && quick.witness_verdict == Verdict::Outside) {
      found.push_back(*quick.witness);
      break;
    }
    CertifyResult r = certify_split(cube, criteria_, budget, record_);
    verifications += r.boxes;
    if (r.verdict == Verdict::Inside) {
      Candidate proven{c, try_h, true, std::move(r.leaves), r.boxes};
      // Between the proven try and the one that failed before it.
      double failed_h = attempt > 0 ? h - step / 4.0 : try_h;
      for (int b = 0; b < options_.certificate_bisections && attempt > 0 && !deadline_.passed(); ++b) {
        const double mid_h = 0.5 * (proven.half_edge + failed_h);
        CertifyResult m = certify_split(cube_box(c, mid_h, dim_), criteria_, budget, record_);
        verifications += m.boxes;
        if (m.verdict == Verdict::Inside) {
          proven = {c, mid_h, true, std::move(m.leaves), m.boxes};
        } else {
          failed_h = mid_h;
        }
      }
      return proven;
    }
  }
  return out;
}

}  // namespace dexcube::detail
