// Solving a built problem: one settings struct for every caller (iteration limit,
// tolerances, threads, trust region) and one rule for the linear solver, from the size
// of the reduced system that is left once the points are eliminated:
//   every free column <= dense_qr_max_columns  -> DENSE_QR (a problem factorised whole:
//                                                 one point's location; off by default);
//   reduced columns   <= dense_schur_max_columns -> DENSE_SCHUR (points eliminated;
//                                                 by the batched Schur step unless
//                                                 batched_schur is off);
//   else                                         -> SPARSE_SCHUR (SuiteSparse),
//                                                 unless the reduced system falls
//                                                 into parts (a multi-pass campaign:
//                                                 one a pass, and the shared columns)
//                                                 each within dense_schur_max_columns:
//                                                 then the batched step, part by part.
// Without free points (markers held) Ceres chooses what to eliminate, and the free
// columns take the place of the reduced ones in the test.
// The reduced system is dense when points are seen in many images, so its size, not the
// block count, is the test: SPARSE_SCHUR would store the same dense matrix as a map of
// cells with a look-up and a lock per update (docs/performance.md).
#ifndef BORESIGHT_BA_ESTIMATION_SOLVE_H_
#define BORESIGHT_BA_ESTIMATION_SOLVE_H_

#include <functional>
#include <string>
#include <vector>

#include <ceres/solver.h>

#include "ba/estimation/estimation_problem.h"

namespace boresight {

struct SolverSettings {
  int max_iterations = 100;  // Levenberg-Marquardt iterations, >= 1
  double function_tolerance = 1e-14;
  double parameter_tolerance = 1e-14;
  double gradient_tolerance = 1e-16;
  // Ceres' default; a locator starting 100 km off wants a large one (Gauss-Newton steps
  // from the first iteration).
  double initial_trust_region_radius = 1e4;
  int dense_qr_max_columns = 0;
  // 2000 columns factorise in about a second.
  int dense_schur_max_columns = 2000;
  // Ceres' threads. Ceres sums residual blocks and Schur cells in a thread-dependent
  // order, so more than one thread makes the last digits differ from run to run.
  int num_threads = 1;
  // The batched Schur step's threads (it uses up to 2), also those of adjust's Schur
  // covariance and points' record: the same bits with any count.
  int schur_threads = 1;
  // Points eliminated and every part of the reduced system within
  // dense_schur_max_columns: boresight's own Levenberg-Marquardt with the batched Schur
  // step (levenberg_marquardt.h; at 1M observations 5.8x faster per iteration than
  // Ceres' DENSE_SCHUR on one thread, 10.8x on two, docs/performance.md); false: Ceres'
  // own DENSE_SCHUR or SPARSE_SCHUR (the references the batched step is tested against).
  bool batched_schur = true;
  bool IsValid(std::string* why) const;
};

// Where the time of a solve went (Ceres' own clocks).
struct SolveTimings {
  std::vector<double> iteration_seconds;  // per Levenberg-Marquardt iteration
  double solve_seconds = 0.0;
  double linear_solver_seconds = 0.0;
  double jacobian_seconds = 0.0;
  double residual_seconds = 0.0;
};

struct SolveReport {
  int iterations = 0;
  double final_cost = 0.0;  // 1/2 sum of squared whitened residuals (loss applied)
  bool converged = false;   // Ceres' CONVERGENCE (NO_CONVERGENCE: iteration limit)
  std::string termination;  // Ceres' own words
  std::string linear_solver;  // "DENSE_QR", "DENSE_SCHUR" or "SPARSE_SCHUR"
  // Ceres' eliminator, e.g. "2,3,3" or "d,d,d"; "batched" for the batched Schur step.
  std::string schur_structure;
  int reduced_columns = 0;
  // The batched step's parts of the reduced system (0: Ceres' solver), the columns
  // they share, and the largest part's columns (schur_normal_equations.h).
  int reduced_parts = 0, shared_columns = 0, largest_part_columns = 0;
  SolveTimings timings;
};

// The Ceres options of `problem` under `settings` (the rule above; points eliminated
// first when there are free points).
ceres::Solver::Options MakeSolverOptions(EstimationProblem* problem,
                                         const SolverSettings& settings);

// Solves in place. `after_iteration` (may be empty) is called after every iteration
// with the blocks updated. False with *error only when Ceres fails (FAILURE: the
// problem cannot be evaluated); an iteration limit is a report with converged false.
bool SolveProblem(EstimationProblem* problem, const SolverSettings& settings,
                  const std::function<void(int iteration)>& after_iteration,
                  SolveReport* report, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_SOLVE_H_
