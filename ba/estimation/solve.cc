// The solver rule and the solve (see solve.h).
#include "ba/estimation/solve.h"

#include <ceres/ceres.h>

#include <cmath>
#include <string>

#include "ba/estimation/levenberg_marquardt.h"

namespace boresight {

bool SolverSettings::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "max_iterations must be >= 1";
    return false;
  }
  if (!(function_tolerance >= 0.0 && parameter_tolerance >= 0.0 &&
        gradient_tolerance >= 0.0)) {
    *why = "solver tolerances must be >= 0";
    return false;
  }
  if (!(initial_trust_region_radius > 0.0)) {
    *why = "initial_trust_region_radius must be > 0";
    return false;
  }
  if (dense_qr_max_columns < 0 || dense_schur_max_columns < 0) {
    *why = "dense_qr_max_columns and dense_schur_max_columns must be >= 0";
    return false;
  }
  if (num_threads < 1 || schur_threads < 1) {
    *why = "num_threads and schur_threads must be >= 1";
    return false;
  }
  return true;
}

namespace {

class AfterIteration : public ceres::IterationCallback {
 public:
  explicit AfterIteration(const std::function<void(int)>& f) : f_(f) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    f_(s.iteration);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(int)>& f_;
};

// A NaN or infinite cost (a weight beyond double range, a robust scale of 1e-300) is
// no solution: said here, not later by a writer refusing the file's final_cost.
bool FiniteCost(double cost, std::string* error) {
  if (std::isfinite(cost)) return true;
  *error = "expected a finite final cost, found " + std::to_string(cost) +
           " (a sigma or robust scale too small for double precision)";
  return false;
}

}  // namespace

ceres::Solver::Options MakeSolverOptions(EstimationProblem* p,
                                         const SolverSettings& settings) {
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.max_num_iterations = settings.max_iterations;
  so.function_tolerance = settings.function_tolerance;
  so.parameter_tolerance = settings.parameter_tolerance;
  so.gradient_tolerance = settings.gradient_tolerance;
  so.initial_trust_region_radius = settings.initial_trust_region_radius;
  so.num_threads = settings.num_threads;
  so.logging_type = ceres::SILENT;
  ceres::Problem& problem = *p->problem();
  int free_columns = 0;
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  for (double* b : blocks)
    if (!problem.IsParameterBlockConstant(b))
      free_columns += problem.ParameterBlockTangentSize(b);
  if (free_columns <= settings.dense_qr_max_columns) {
    so.linear_solver_type = ceres::DENSE_QR;
    return so;
  }
  const std::vector<double*> eliminated = p->EliminatedBlocks();
  if (eliminated.empty()) {
    // No point is estimated (markers held): Ceres picks the blocks to eliminate itself
    // (an independent set of the per-image corrections).
    so.linear_solver_type = free_columns > settings.dense_schur_max_columns
                                ? ceres::SPARSE_SCHUR
                                : ceres::DENSE_SCHUR;
    return so;
  }
  auto* ordering = new ceres::ParameterBlockOrdering;
  for (double* b : eliminated) ordering->AddElementToGroup(b, 0);
  for (double* b : blocks)
    if (!ordering->IsMember(b)) ordering->AddElementToGroup(b, 1);
  so.linear_solver_ordering.reset(ordering);
  so.linear_solver_type = p->ReducedColumns() > settings.dense_schur_max_columns
                              ? ceres::SPARSE_SCHUR
                              : ceres::DENSE_SCHUR;
  return so;
}

bool SolveProblem(EstimationProblem* p, const SolverSettings& settings,
                  const std::function<void(int iteration)>& after_iteration,
                  SolveReport* report, std::string* error) {
  if (!settings.IsValid(error)) return false;
  *report = SolveReport{};
  ceres::Solver::Options so = MakeSolverOptions(p, settings);
  AfterIteration callback(after_iteration);
  if (after_iteration) {
    so.callbacks.push_back(&callback);
    so.update_state_every_iteration = true;
  }
  report->linear_solver = ceres::LinearSolverTypeToString(so.linear_solver_type);
  report->reduced_columns = p->ReducedColumns();
  // A reduced system over the dense limit may still be a few dense parts (a multi-pass
  // campaign: one a pass): the batched step takes it when its largest part is within
  // the limit.
  if (settings.batched_schur && (so.linear_solver_type == ceres::DENSE_SCHUR ||
                                 so.linear_solver_type == ceres::SPARSE_SCHUR)) {
    const std::vector<double*> eliminated = p->EliminatedBlocks();
    bool applies = false;
    std::string why;
    if (!eliminated.empty()) {
      if (SolveBatchedSchur(p->problem(), eliminated, settings, after_iteration, report,
                            &applies, &why)) {
        report->linear_solver = "DENSE_SCHUR";  // each part dense
        report->schur_structure = "batched";
        return FiniteCost(report->final_cost, error);
      }
      if (applies) {
        *error = why;
        return false;
      }
    }
    // Not the structure the batched step needs (it says why): Ceres' solver.
  }
  ceres::Solver::Summary summary;
  ceres::Solve(so, p->problem(), &summary);
  report->termination = ceres::TerminationTypeToString(summary.termination_type) +
                        std::string(": ") + summary.message;
  if (summary.termination_type == ceres::FAILURE) {
    *error = "ceres failed: " + summary.message;
    return false;
  }
  if (!FiniteCost(summary.final_cost, error)) return false;
  report->iterations = static_cast<int>(summary.iterations.size()) - 1;
  report->final_cost = summary.final_cost;
  report->converged = summary.termination_type == ceres::CONVERGENCE;
  report->schur_structure = summary.schur_structure_used;
  SolveTimings& t = report->timings;
  for (size_t i = 1; i < summary.iterations.size(); ++i)
    t.iteration_seconds.push_back(summary.iterations[i].iteration_time_in_seconds);
  t.solve_seconds = summary.total_time_in_seconds;
  t.linear_solver_seconds = summary.linear_solver_time_in_seconds;
  t.jacobian_seconds = summary.jacobian_evaluation_time_in_seconds;
  t.residual_seconds = summary.residual_evaluation_time_in_seconds;
  return true;
}

}  // namespace boresight
