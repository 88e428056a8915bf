// The campaign series and its summary (see theta_model_series.h).
#include "ba/experiment/theta_model_series.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "ba/calib/theta_coefficients.h"
#include "ba/calib/theta_model_choice.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/stats/chi_square.h"

namespace boresight {
namespace {

bool OneRun(const ThetaModelSeriesOptions& o, int k, ThetaModelRun* out,
            std::string* error) {
  ImageSet set;
  CampaignReport report;
  if (!SimulateCampaign(o.scenario, o.campaign, o.seed, k, &set, error, &report))
    return false;
  CalibrationData data;
  if (!BuildCalibrationData(set, &data, error)) return false;
  CeresCalibrationOptions ceres = o.ceres;
  ceres.solver.num_threads = 1;  // the runs are the parallel unit
  CalibrationResult result;
  if (!SolveCeres(data, ceres, &result, error)) return false;
  if (!result.converged || result.cameras.empty() ||
      !result.cameras.front().theta_model_covariance_rad2) {
    *error = "ceres did not converge or gave no covariance (" + result.termination + ")";
    return false;
  }
  const CameraCalibration& cal = result.cameras.front();
  // The truth in the estimated model's terms (zero for a term the truth lacks).
  const std::vector<Eigen::Vector3d> true_terms = TermsInModel(
      o.scenario.theta_model_true, report.truth.theta_terms_rad, o.ceres.theta_model);
  CalibrationTruth at_truth = TruthOfSimulation(data, report.truth);
  at_truth.theta_terms_rad.assign(set.cameras.size(), true_terms);
  std::vector<Eigen::MatrixXd> bound;
  if (!CramerRaoThetaModel(data, ceres, at_truth, &bound, error) || bound.empty())
    return false;
  out->run = k;
  out->error = ThetaCoefficients(cal) - StackTheta(report.truth.theta_rad, true_terms);
  out->reported = *cal.theta_model_covariance_rad2;
  out->bound = bound.front();
  // NEES over the estimated components (held ones have zero rows).
  std::vector<int> keep;
  for (int i = 0; i < out->reported.rows(); ++i)
    if (out->reported(i, i) > 0.0) keep.push_back(i);
  Eigen::MatrixXd p(keep.size(), keep.size());
  Eigen::VectorXd e(keep.size());
  for (size_t a = 0; a < keep.size(); ++a) {
    e[a] = out->error[keep[a]];
    for (size_t b = 0; b < keep.size(); ++b) p(a, b) = out->reported(keep[a], keep[b]);
  }
  out->nees = e.dot(p.ldlt().solve(e));
  if (o.model_choice) {
    ThetaModelChoice choice;
    if (!CompareThetaModels(data, ceres, result, o.alpha, &choice, error)) return false;
    out->picked = ThetaModelName(choice.supported);
  }
  return true;
}

}  // namespace

bool ThetaModelSeriesOptions::IsValid(std::string* why) const {
  if (runs < 1 || threads < 1) {
    *why = "runs and threads must be >= 1";
    return false;
  }
  if (ceres.theta_model.IsConstant()) {
    *why = "the series estimates a theta model: theta_model must not be constant";
    return false;
  }
  return scenario.IsValid(why) && campaign.IsValid(why) && ceres.IsValid(why);
}

bool RunThetaModelSeries(const ThetaModelSeriesOptions& options,
                         std::vector<ThetaModelRun>* runs, std::string* error) {
  if (!options.IsValid(error)) return false;
  runs->assign(options.runs, ThetaModelRun{});
  std::vector<std::string> errors(options.runs);
  std::vector<char> failed(options.runs, 0);
  std::atomic<int> next{0}, done{0}, finished{0};
  const int workers = std::min(options.threads, options.runs);
  auto work = [&]() {
    for (int k = next++; k < options.runs; k = next++) {
      if (!OneRun(options, k, &(*runs)[k], &errors[k])) failed[k] = 1;
      ++done;
    }
    ++finished;
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  for (int ticks = 1; finished.load() < workers; ++ticks) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (options.progress && ticks % 4 == 0) options.progress(done.load(), options.runs);
  }
  for (std::thread& t : pool) t.join();
  if (options.progress) options.progress(options.runs, options.runs);
  for (int k = 0; k < options.runs; ++k)
    if (failed[k]) {
      *error = "run " + std::to_string(k) + ": " + errors[k];  // the first, by run
      return false;
    }
  return true;
}

ThetaModelSeriesSummary SummariseThetaModelSeries(
    const ThetaModelSeriesOptions& options, const std::vector<ThetaModelRun>& runs) {
  ThetaModelSeriesSummary s;
  s.terms = options.ceres.theta_model.TermNames();
  s.terms.insert(s.terms.begin(), "theta0");
  const int n = static_cast<int>(3 * s.terms.size());
  s.runs = static_cast<int>(runs.size());
  s.mean_error = s.mc_sd = s.reported_sd = s.bound_sd = Eigen::VectorXd::Zero(n);
  s.estimated = Eigen::VectorXi::Zero(n);
  if (runs.empty()) return s;
  // Sums in run order: the same numbers for any thread count.
  for (const ThetaModelRun& r : runs) {
    s.mean_error += r.error;
    s.reported_sd += r.reported.diagonal();
    s.bound_sd += r.bound.diagonal();
    s.nees_mean += r.nees;
    if (options.model_choice) ++s.picked[r.picked];
  }
  s.mean_error /= s.runs;
  for (const ThetaModelRun& r : runs)
    s.mc_sd += (r.error - s.mean_error).array().square().matrix();
  s.mc_sd = (s.mc_sd / std::max(1, s.runs - 1)).cwiseSqrt();
  s.reported_sd = (s.reported_sd / s.runs).cwiseSqrt();
  s.bound_sd = (s.bound_sd / s.runs).cwiseSqrt();
  for (int i = 0; i < n; ++i) s.estimated[i] = runs.front().reported(i, i) > 0.0 ? 1 : 0;
  s.dof = s.estimated.sum();
  s.nees_mean /= s.runs;
  s.nees_lo99 = ChiSquareQuantile(0.005, static_cast<double>(s.dof) * s.runs) / s.runs;
  s.nees_hi99 = ChiSquareQuantile(0.995, static_cast<double>(s.dof) * s.runs) / s.runs;
  return s;
}

}  // namespace boresight
