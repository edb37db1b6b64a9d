// When a search must stop: a point in time and the caller's stop flag.
//
// A time limit counted by each step from its own start holds only for the
// first step: a run of several steps (the search, the certificate, the
// psi ranges, a second search) would spend the limit once per step. One
// absolute Deadline, handed down to every step that can run long, makes the
// limit hold for the whole run; a step that sees it passed stops at its
// next check and answers what it has proven (never more).
#pragma once

#include <atomic>
#include <chrono>
#include <limits>
#include <optional>

namespace dexcube {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() = default;  // never passes (unless `stop` is set)

  // `seconds` after `start`; 0 (or less, or not finite) for none, the
  // meaning of task.time_limit = 0.
  static Deadline after(double seconds, Clock::time_point start = Clock::now(),
                        const std::atomic<bool>* stop = nullptr) {
    Deadline d;
    d.stop_ = stop;
    if (seconds > 0.0 && seconds < 1e9) {  // beyond 30 years: none (and no overflow)
      d.at_ = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }
    return d;
  }

  // The earlier of two deadlines, and whichever stop flag is set.
  Deadline sooner(const Deadline& other) const {
    Deadline d = *this;
    if (other.at_ && (!d.at_ || *other.at_ < *d.at_)) d.at_ = other.at_;
    if (d.stop_ == nullptr) d.stop_ = other.stop_;
    return d;
  }

  bool time_passed() const { return at_ && Clock::now() >= *at_; }
  bool stop_requested() const { return stop_ != nullptr && stop_->load(std::memory_order_relaxed); }
  // Either: the step should stop now.
  bool passed() const { return time_passed() || stop_requested(); }

  // Seconds until the time limit (+inf without one; 0 once passed).
  double seconds_left() const {
    if (!at_) return std::numeric_limits<double>::infinity();
    const double left = std::chrono::duration<double>(*at_ - Clock::now()).count();
    return left > 0.0 ? left : 0.0;
  }
  bool has_time_limit() const { return at_.has_value(); }
  const std::atomic<bool>* stop_flag() const { return stop_; }

 private:
  std::optional<Clock::time_point> at_{};
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace dexcube
