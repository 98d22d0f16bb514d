// The observation layer of a run (pipeline/observer.hpp).
#include "certmesh/pipeline/observer.hpp"

#include "certmesh/exact/error.hpp"

namespace certmesh::pipeline {

void RunObserver::check_time() const {
  if (deadline_ && std::chrono::steady_clock::now() > *deadline_)
    throw LimitError("the time limit of " + std::to_string(time_limit_s_) + " s (--time-limit) was reached in " + step_,
                     "--time-limit");
}

}  // namespace certmesh::pipeline
