// The rejection loop (see outlier_rejection.h). Measurements are matched to their
// residuals by position in the spec: PixelResiduals skips a point behind its camera, so
// the residual carries the measurement's observation index and is looked up by it.
#include "ba/estimation/outlier_rejection.h"

#include <unordered_map>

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
  while (true) {
    if (!BuildProblem(spec, problem, error) ||
        !SolveProblem(problem, settings, after_iteration, report, error))
      return false;
    ++rejection_report->rounds;
    // The last round's solution is the answer: what it excluded is what is rejected.
    if (rejection.reject_sigma <= 0.0 || rejection_report->rounds >= rejection.max_rounds)
      return true;
    std::unordered_map<int, double> norm_of;  // observation -> |res| / sigma
    for (const ObservationResidual& r : problem->PixelResiduals())
      norm_of[r.observation] = r.norm_res;
    int added = 0;
    for (MeasurementSpec& m : spec.measurements) {
      auto it = norm_of.find(m.observation);
      if (!m.excluded && it != norm_of.end() && it->second > rejection.reject_sigma) {
        m.excluded = true;
        ++added;
      }
    }
    if (added == 0) return true;
    rejection_report->rejected += added;
  }
}

}  // namespace boresight
