// Boresight's own Levenberg-Marquardt loop for a problem with eliminated points and a
// reduced system whose parts are dense (the DENSE_SCHUR case of solve.h, and the
// SPARSE_SCHUR one when it is a multi-pass campaign's one part a pass): Ceres'
// trust-region rules (radius update, step acceptance, the three tolerances, invalid
// steps) around the batched Schur step of schur_normal_equations.h, which runs near the
// machine's matrix product rate where Ceres' eliminator updates the reduced system cell
// by cell behind a lock (docs/performance.md). It minimises the same cost from the same
// start, so it reaches the same minimum; its path (the iterates) may differ in the last
// digits.
#ifndef BORESIGHT_BA_ESTIMATION_LEVENBERG_MARQUARDT_H_
#define BORESIGHT_BA_ESTIMATION_LEVENBERG_MARQUARDT_H_

#include <ceres/problem.h>

#include <functional>
#include <string>
#include <vector>

#include "ba/estimation/solve.h"

namespace boresight {

// Solves `problem` in place with `eliminated` eliminated. *applies false (and nothing
// touched) when the problem lacks the structure, or a part of its reduced system is over
// settings.dense_schur_max_columns (schur_normal_equations.h's Init says why in
// *error); the caller then solves it with Ceres. Otherwise as SolveProblem:
// false with *error only when the problem cannot be evaluated at the start (or after
// an accepted step), an iteration limit is a report with converged false.
bool SolveBatchedSchur(ceres::Problem* problem, const std::vector<double*>& eliminated,
                       const SolverSettings& settings,
                       const std::function<void(int iteration)>& after_iteration,
                       SolveReport* report, bool* applies, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_LEVENBERG_MARQUARDT_H_
