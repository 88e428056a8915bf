// The Levenberg-Marquardt loop (see levenberg_marquardt.h). The constants are Ceres'
// defaults (ceres::Solver::Options), so both solvers stop by the same rules.
#include "ba/estimation/levenberg_marquardt.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ba/estimation/schur_normal_equations.h"

namespace boresight {
namespace {

constexpr double kMaxRadius = 1e16;
constexpr double kMinRadius = 1e-32;
constexpr double kMinRelativeDecrease = 1e-3;
constexpr double kMinDiagonal = 1e-6;
constexpr double kMaxDiagonal = 1e32;
constexpr int kMaxConsecutiveInvalidSteps = 5;

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string Message(const char* format, double a, double b) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), format, a, b);
  return buf;
}

double Norm(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s);
}

}  // namespace

bool SolveBatchedSchur(ceres::Problem* problem, const std::vector<double*>& eliminated,
                       const SolverSettings& settings,
                       const std::function<void(int iteration)>& after_iteration,
                       SolveReport* report, bool* applies, std::string* error) {
  const auto start = Clock::now();
  SchurNormalEquations normal;
  std::string why;
  *applies = normal.Init(problem, eliminated, &why, settings.dense_schur_max_columns);
  if (!*applies) {
    *error = why;
    return false;
  }
  normal.set_threads(settings.schur_threads);
  report->reduced_parts = normal.reduced_parts();
  report->shared_columns = normal.shared_columns();
  report->largest_part_columns = normal.largest_part_columns();
  SolveTimings& t = report->timings;
  const auto finish = [&](const char* type, const std::string& message, double cost) {
    report->termination = std::string(type) + ": " + message;
    report->converged = std::string(type) == "CONVERGENCE";
    report->final_cost = cost;
    t.solve_seconds = Since(start);
  };

  // The cost of N residuals is resolved to about sqrt(N) ulps (its terms' rounding, in
  // the evaluation and the sum): a cost change below that is noise, and a function
  // tolerance below it would let noise decide the stop (at 1M observations the last
  // three of 13 iterations moved the cost by a few 1e-14 of itself, up and down,
  // thousands of times what the model predicted, docs/performance.md). So a positive
  // tolerance is raised to that floor.
  const double function_tolerance =
      settings.function_tolerance > 0.0
          ? std::max(settings.function_tolerance,
                     std::sqrt(static_cast<double>(normal.residual_rows())) *
                         std::numeric_limits<double>::epsilon())
          : 0.0;
  double cost = 0.0;
  auto clock = Clock::now();
  if (!normal.Linearize(&cost)) {
    *error =
        "the batched Schur solve failed: a residual or its Jacobian cannot be "
        "evaluated";
    return false;
  }
  t.jacobian_seconds += Since(clock);
  if (!std::isfinite(cost)) {  // SolveProblem says so, with the figure
    finish("NO_CONVERGENCE", "the cost at the start is not finite", cost);
    return true;
  }
  std::vector<double> x;
  normal.Save(&x);
  if (after_iteration) after_iteration(0);
  double radius = settings.initial_trust_region_radius, decrease_factor = 2.0;
  int invalid_steps = 0;
  const auto gradient_reached = [&]() {
    const double g =
        normal.Gradient().size() ? normal.Gradient().lpNorm<Eigen::Infinity>() : 0.0;
    if (g > settings.gradient_tolerance) return false;
    finish("CONVERGENCE",
           Message("Gradient tolerance reached. Gradient max norm: %e <= %e", g,
                   settings.gradient_tolerance),
           cost);
    return true;
  };
  if (gradient_reached()) return true;

  Eigen::VectorXd d, y, delta;
  for (int iteration = 1;; ++iteration) {
    if (iteration > settings.max_iterations) {
      finish("NO_CONVERGENCE",
             "Maximum number of iterations reached. Number of iterations: " +
                 std::to_string(settings.max_iterations) + ".",
             cost);
      return true;
    }
    const auto iteration_start = Clock::now();
    report->iterations = iteration;
    const auto reject = [&]() {
      radius /= decrease_factor;
      decrease_factor *= 2.0;
    };
    // The LM diagonal of Ceres: diag(J_s^T J_s) clamped, over the radius.
    d = (normal.ScaledDiagonal().array().max(kMinDiagonal).min(kMaxDiagonal) / radius)
            .matrix();
    clock = Clock::now();
    const bool solved = normal.Solve(d, &y);
    t.linear_solver_seconds += Since(clock);
    const double model_change = solved ? normal.ModelCostChange(y) : 0.0;
    if (!solved || !(model_change > 0.0)) {
      if (++invalid_steps > kMaxConsecutiveInvalidSteps) {
        *error = "the batched Schur solve failed: " +
                 std::to_string(kMaxConsecutiveInvalidSteps + 1) +
                 " steps in a row without a positive definite system or a predicted "
                 "decrease (a parameter the data cannot determine)";
        return false;
      }
      reject();
    } else {
      invalid_steps = 0;
      delta = normal.Scale().cwiseProduct(y);
      const double step_norm = delta.norm();
      const double tolerance =
          settings.parameter_tolerance * (Norm(x) + settings.parameter_tolerance);
      if (step_norm <= tolerance) {
        finish("CONVERGENCE",
               Message("Parameter tolerance reached. Relative step_norm: %e <= %e.",
                       step_norm / (Norm(x) + settings.parameter_tolerance),
                       settings.parameter_tolerance),
               cost);
        t.iteration_seconds.push_back(Since(iteration_start));
        return true;
      }
      double candidate = INFINITY;
      clock = Clock::now();
      if (!normal.Plus(x, delta) || !normal.Cost(&candidate)) candidate = INFINITY;
      t.residual_seconds += Since(clock);
      const double change = cost - candidate;
      if (std::fabs(change) <= function_tolerance * cost) {
        normal.Restore(x);
        finish("CONVERGENCE",
               Message("Function tolerance reached. |cost_change|/cost: %e <= %e",
                       std::fabs(change) / cost, function_tolerance) +
                   (function_tolerance > settings.function_tolerance
                        ? Message(" (the cost's rounding, sqrt(%.0f) ulps; asked: %g)",
                                  static_cast<double>(normal.residual_rows()),
                                  settings.function_tolerance)
                        : std::string()),
               cost);
        t.iteration_seconds.push_back(Since(iteration_start));
        return true;
      }
      const double rho = change / model_change;
      if (std::isfinite(candidate) && rho > kMinRelativeDecrease) {
        cost = candidate;
        normal.Save(&x);
        radius = std::min(
            kMaxRadius, radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
        decrease_factor = 2.0;
        clock = Clock::now();
        double linearized = 0.0;
        if (!normal.Linearize(&linearized)) {
          *error =
              "the batched Schur solve failed: a residual or its Jacobian cannot be "
              "evaluated";
          return false;
        }
        t.jacobian_seconds += Since(clock);
        t.iteration_seconds.push_back(Since(iteration_start));
        if (after_iteration) after_iteration(iteration);
        if (gradient_reached()) return true;
        continue;
      }
      normal.Restore(x);
      reject();
    }
    t.iteration_seconds.push_back(Since(iteration_start));
    if (after_iteration) after_iteration(iteration);
    if (radius < kMinRadius) {
      finish("CONVERGENCE",
             Message("Minimum trust region radius reached. Trust region radius: %e <= %e",
                     radius, kMinRadius),
             cost);
      return true;
    }
  }
}

}  // namespace boresight
