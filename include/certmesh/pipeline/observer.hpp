// certmesh/pipeline/observer.hpp — the observation layer of a run: progress lines, step
// times, the time limit and, when a limit stops the run, the failure state. The steps of
// Sec. 5.2 get it passed in; they keep no state of their own about being watched.
// Every loop of every step calls check_time() (a clock read): a --time-limit stops the run
// within a fraction of a second of being reached, with a LimitError naming the step.
//
//   RunObserver obs([](const std::string& s) { std::cerr << s << '\n'; });
//   try { mesh_curves(input, options, obs); }
//   catch (const LimitError&) { if (obs.failure()) dump(*obs.failure()); }
#pragma once

#include "certmesh/pipeline/failure.hpp"
#include "certmesh/pipeline/stats.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <string>

namespace certmesh::pipeline {

class RunObserver {
 public:
  using Progress = std::function<void(const std::string&)>;

  RunObserver() = default;
  explicit RunObserver(Progress progress) : progress_(std::move(progress)) {}

  void progress(const std::string& line) const {
    if (progress_) progress_(line);
  }

  // Adds the wall-clock milliseconds of its lifetime to one field of times().
  class Timer {
   public:
    Timer(RunObserver& o, long long StepTimes::*slot) : o_(o), slot_(slot), t0_(std::chrono::steady_clock::now()) {}
    Timer(const Timer&) = delete;
    Timer& operator=(const Timer&) = delete;
    ~Timer() {
      o_.times_.*slot_ += std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0_).count();
    }

   private:
    RunObserver& o_;
    long long StepTimes::*slot_;
    std::chrono::steady_clock::time_point t0_;
  };
  Timer time(long long StepTimes::*slot) { return Timer(*this, slot); }
  const StepTimes& times() const { return times_; }

  // The run may take until `seconds` from now (none: no limit).
  void set_time_limit(long long seconds) {
    time_limit_s_ = seconds;
    deadline_ = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  }
  // The step that the checks and the failure state name ("step 2", ...).
  void enter(std::string step) { step_ = std::move(step); }
  const std::string& step() const { return step_; }
  // LimitError (limit "--time-limit") once the time limit has passed.
  void check_time() const;

  void set_failure(FailureState state) { failure_ = std::move(state); }
  const std::optional<FailureState>& failure() const { return failure_; }

 private:
  Progress progress_;
  StepTimes times_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  long long time_limit_s_ = 0;
  std::string step_ = "preparation";
  std::optional<FailureState> failure_;
};

}  // namespace certmesh::pipeline
