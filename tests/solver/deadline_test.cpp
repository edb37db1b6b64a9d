// Deadlines (solver/include/dexcube/deadline.hpp): the bisections stop at
// one and claim nothing they did not prove; the cube search's time limit
// holds through its certificates, with valid bounds and a certificate that
// still tiles its cube. The Delta under a 35° passive joint limit is the
// hard case: one certificate of its proposals spends 250k verifications.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>

#include "dexcube/deadline.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/models/delta.hpp"
#include "dexcube/prove_cube.hpp"
#include "dexcube/trig.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::unique_ptr<Mechanism> delta() {
  return make_delta({"delta", Interval::enclose("0.2"), Interval::enclose("0.05"), Interval::enclose("0.35"),
                     Interval::enclose("0.8")});
}

Criteria delta_passive(double degrees) {
  Criteria c{Interval::enclose("0.15"), Interval::enclose("0.6")};
  c.passive_cos_min = cos_enclosure(radians_from_degrees(Interval(degrees)));
  return c;
}

Deadline already_passed() { return Deadline::after(1e-6, Clock::now() - std::chrono::seconds(1)); }

}  // namespace

TEST_CASE("Deadline: none, passed, the stop flag and the sooner of two", "[deadline]") {
  CHECK_FALSE(Deadline{}.passed());
  CHECK_FALSE(Deadline::after(0.0).passed());  // task.time_limit = 0: none
  CHECK_FALSE(Deadline::after(-1.0).has_time_limit());
  CHECK(Deadline{}.seconds_left() == std::numeric_limits<double>::infinity());
  const Deadline later = Deadline::after(3600.0);
  CHECK_FALSE(later.passed());
  CHECK(later.seconds_left() > 3500.0);
  CHECK(already_passed().passed());
  CHECK(already_passed().seconds_left() == 0.0);
  std::atomic<bool> stop{false};
  const Deadline flagged = Deadline::after(0.0, Clock::now(), &stop);
  CHECK_FALSE(flagged.passed());
  stop = true;
  CHECK(flagged.passed());
  CHECK(flagged.stop_requested());
  CHECK_FALSE(flagged.time_passed());
  CHECK(later.sooner(already_passed()).passed());
  CHECK(already_passed().sooner(later).passed());
  CHECK(later.sooner(flagged).stop_requested());
}

TEST_CASE("certify_inside and prove_cube claim nothing after their deadline", "[deadline][verify]") {
  const auto mech = delta();
  const Criteria c = delta_passive(50.0);
  const Box cube = cube_box({0.0, 0.0, -0.9}, 0.02, 3);
  // Without a deadline the cube is proven inside, so any other answer
  // below comes from the deadline.
  REQUIRE(certify_inside(*mech, cube, c).verdict == Verdict::Inside);
  REQUIRE(prove_cube(*mech, cube, c).verdict == BoxVerdict::Inside);

  CertifyOptions co;
  co.deadline = already_passed();
  const CertifyResult r = certify_inside(*mech, cube, c, co);
  CHECK(r.verdict == Verdict::Unknown);
  CHECK(r.stopped);
  CHECK(r.boxes == 0);

  ProveOptions po;
  po.deadline = already_passed();
  const ProveResult p = prove_cube(*mech, cube, c, po);
  CHECK(p.termination == Termination::TimeLimit);
  CHECK(p.verdict != BoxVerdict::Inside);
  CHECK(p.verdict != BoxVerdict::Outside);

  std::atomic<bool> stop{true};
  po.deadline = Deadline::after(0.0, Clock::now(), &stop);
  CHECK(prove_cube(*mech, cube, c, po).termination == Termination::Interrupted);
}

TEST_CASE("certify_inside stops at its deadline on a cube whose proof takes seconds", "[deadline][verify]") {
  // A proposal of the 35° search, 1e-4 from where the local solver put the
  // boundary: inside, but its proof takes 314k verifications (seconds).
  const auto mech = delta();
  const Criteria c = delta_passive(35.0);
  const Box cube = cube_box({-0.013316132561361759, 1.9339030712909389e-15, -0.99314011147642445},
                            0.067746067308276037, 3);
  CertifyOptions options;
  options.max_boxes = 100'000'000;
  options.min_width = 1e-12;
  options.deadline = Deadline::after(0.3);
  const auto t0 = Clock::now();
  const CertifyResult r = certify_inside(*mech, cube, c, options);
  const double took = seconds_since(t0);
  CHECK(r.verdict == Verdict::Unknown);
  CHECK(r.stopped);
  CHECK(r.boxes > 0);
  CHECK(took < 0.3 + 2.0);  // stops within a millisecond; 2 s for a loaded machine
}

TEST_CASE("largest_cube: the time limit holds through certificates, with valid bounds and evidence",
          "[deadline][largest_cube]") {
  const auto mech = delta();
  const Criteria c = delta_passive(35.0);
  Box region = mech->workspace_bounds();
  region[2] = Interval(region[2].inf(), 0.0);  // below the base, as the scenario loader gives it
  LargestCubeOptions options;
  // Not reached in 10 s on the project's 2-core machine (1e-6 converged in
  // 1.34 s there once the search got faster, and 1e-8 in 1.7 s), so the
  // 1.5 s limit is what stops the search.
  options.accuracy = 1e-10;
  options.region = region;
  options.threads = 2;
  options.time_limit = 1.5;
  options.record_evidence = true;
  const auto t0 = Clock::now();
  const LargestCubeResult r = largest_cube(*mech, c, options);
  const double took = seconds_since(t0);
  CAPTURE(took, r.edge, r.edge_upper);
  // A few hundredths over on a quiet machine; 6 s for one whose two cores
  // also run the suite's other cases (ctest -j2).
  CHECK(took < 1.5 + 6.0);
  CHECK(r.termination == Termination::TimeLimit);
  // The solve at accuracy 1e-3 certified a cube of 0.135492 and proved no
  // cube above 0.136462: any valid pair of bounds brackets that.
  CHECK(r.edge <= 0.136463);
  CHECK(r.edge_upper >= 0.135491);
  CHECK(r.edge <= r.edge_upper);
  REQUIRE(r.evidence);
  if (r.edge > 0.0) {
    // The certificate's pieces, kept from the certification itself: each
    // is inside W and together they have the cube's volume.
    const Box cube = cube_box(r.center.value(), 0.5 * r.edge, 3);
    REQUIRE_FALSE(r.evidence->cube_leaves.empty());
    double volume = 0.0;
    for (const Box& b : r.evidence->cube_leaves) {
      volume += width(b[0]) * width(b[1]) * width(b[2]);
      for (int k = 0; k < 3; ++k) CHECK(is_subset(b[k], cube[k]));
    }
    CHECK(volume == Approx(width(cube[0]) * width(cube[1]) * width(cube[2])).epsilon(1e-9));
    CHECK(verify(*mech, r.evidence->cube_leaves.front(), c) == Verdict::Inside);
  }
}
