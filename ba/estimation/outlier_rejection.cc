// The rejection loop (see outlier_rejection.h). Each measurement is judged by its own
// residual, by its position in the spec (observation indices are the caller's and need
// not be set). A round that would reject every measurement is refused: nothing would be
// left to estimate, and the sigmas, not the observations, are the likely fault.
#include "ba/estimation/outlier_rejection.h"

#include <cstdio>
#include <utility>

namespace boresight {

bool RejectionSettings::IsValid(std::string* why) const {
  if (!(reject_sigma == 0.0 || reject_sigma >= 2.0)) {
    *why = "reject_sigma must be 0 (off) or >= 2, found " + std::to_string(reject_sigma);
    return false;
  }
  if (max_rounds < 1) {
    *why = "max_reject_rounds must be >= 1";
    return false;
  }
  return true;
}

bool BuildAndSolve(ProblemSpec spec, const SolverSettings& settings,
                   const RejectionSettings& rejection,
                   const std::function<void(int iteration)>& after_iteration,
                   EstimationProblem* problem, SolveReport* report,
                   RejectionReport* rejection_report, std::string* error) {
  if (!rejection.IsValid(error)) return false;
  *rejection_report = RejectionReport{};
  rejection_report->rounds = 0;
  const bool rejecting = rejection.reject_sigma > 0.0;
  while (true) {
    // Without rejection there is one round: the spec moves into the problem (at a
    // million observations a copy is tens of MB).
    const bool built = rejecting ? BuildProblem(spec, problem, error)
                                 : BuildProblem(std::move(spec), problem, error);
    if (!built || !SolveProblem(problem, settings, after_iteration, report, error))
      return false;
    ++rejection_report->rounds;
    // The last round's solution is the answer: what it excluded is what is rejected.
    if (!rejecting || rejection_report->rounds >= rejection.max_rounds)
      return true;
    int added = 0, left = 0;
    ObservationResidual r;
    for (size_t k = 0; k < spec.measurements.size(); ++k) {
      MeasurementSpec& m = spec.measurements[k];
      if (m.excluded) continue;
      if (problem->MeasurementResidual(k, &r) && r.norm_res > rejection.reject_sigma) {
        m.excluded = true;
        ++added;
      } else {
        ++left;
      }
    }
    if (added == 0) return true;
    if (left == 0) {
      char buf[200];
      std::snprintf(buf, sizeof(buf),
                    "outlier rejection would reject every one of the %d remaining "
                    "measurements (|residual| / sigma_px > %g): the stated sigmas do not "
                    "describe the data",
                    added, rejection.reject_sigma);
      *error = buf;
      return false;
    }
    rejection_report->rejected += added;
  }
}

}  // namespace boresight
