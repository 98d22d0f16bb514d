// certmesh/pipeline/observer.hpp — the observation layer of a run: progress lines, step
// times and, when a limit stops the run, the failure state. The steps of Sec. 5.2 get it
// passed in; they keep no state of their own about being watched.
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

  void set_failure(FailureState state) { failure_ = std::move(state); }
  const std::optional<FailureState>& failure() const { return failure_; }

 private:
  Progress progress_;
  StepTimes times_;
  std::optional<FailureState> failure_;
};

}  // namespace certmesh::pipeline
