// Build, solve and (when asked) reject gross errors, for every estimator of the core:
// after a solve, every measurement whose |residual| / sigma_px exceeds reject_sigma is
// excluded and the problem is built and solved again from the spec's starting values,
// until a round adds none (or max_rounds). Best with a robust loss, whose first solve is
// not dragged by the outliers (mis-identified markers, blunders in object pixels).
#ifndef BORESIGHT_BA_ESTIMATION_OUTLIER_REJECTION_H_
#define BORESIGHT_BA_ESTIMATION_OUTLIER_REJECTION_H_

#include <functional>
#include <string>

#include "ba/estimation/estimation_problem.h"
#include "ba/estimation/problem_spec.h"
#include "ba/estimation/solve.h"

namespace boresight {

struct RejectionSettings {
  double reject_sigma = 0.0;  // 0 = off, else >= 2
  int max_rounds = 10;        // solves in all, >= 1
  bool IsValid(std::string* why) const;
};

struct RejectionReport {
  int rounds = 1;    // solves
  int rejected = 0;  // measurements excluded by the loop (not those the spec excluded)
};

// The solved problem of the last round is left in *problem (its spec has the rejected
// measurements marked excluded). `after_iteration` as SolveProblem's (every round starts
// again at iteration 0). False with *error when the spec is invalid or Ceres fails.
bool BuildAndSolve(ProblemSpec spec, const SolverSettings& settings,
                   const RejectionSettings& rejection,
                   const std::function<void(int iteration)>& after_iteration,
                   EstimationProblem* problem, SolveReport* report,
                   RejectionReport* rejection_report, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_OUTLIER_REJECTION_H_
