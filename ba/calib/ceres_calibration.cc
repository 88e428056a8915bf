// Solves the calibration spec (calibration_spec.h) with the estimation core: one build,
// one solve (with rejection rounds when asked), one covariance request for theta and
// focal of every camera and, when the markers are estimated, their positions.
#include "ba/calib/ceres_calibration.h"

#include <chrono>
#include <cstdio>

#include "ba/calib/calibration_spec.h"
#include "ba/calib/camera_record.h"
#include "ba/calib/problem_terms.h"
#include "ba/estimation/covariance.h"
#include "ba/estimation/fit_statistics.h"
#include "ba/estimation/outlier_rejection.h"

namespace boresight {

bool CeresCalibrationOptions::IsValid(std::string* why) const {
  if (!(robust_scale_px > 0.0)) {
    *why = "robust_scale_px must be > 0";
    return false;
  }
  if (!RejectionSettings{reject_sigma, max_reject_rounds}.IsValid(why)) return false;
  if (!solver.IsValid(why)) return false;
  for (const Eigen::Vector3i& h : held) {
    if (h.sum() == 3) {
      *why = "all three angles of a camera are held: nothing to estimate";
      return false;
    }
  }
  return true;
}

bool ThetaModelApplies(const CalibrationData& data, const ThetaModel& model,
                       std::string* error) {
  if (!model.NeedsOrbitPhase()) return true;
  for (size_t i = 0; i < data.phases.size(); ++i)
    if (!data.phases[i].has_u) {
      *error = "image '" + data.set->images[i].id + "': --theta_model=" +
               ThetaModelName(model) +
               " needs its argument of latitude: expected a velocity (ephemeris.csv) or "
               "another exposure within " +
               std::to_string(static_cast<int>(kPhaseNeighbourS)) + " s of it, found neither";
      return false;
    }
  return true;
}

bool SolveCeres(const CalibrationData& data, const CeresCalibrationOptions& options,
                CalibrationResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  if (!ThetaModelApplies(data, options.theta_model, error)) return false;
  const auto start = std::chrono::steady_clock::now();
  const ImageSet& set = *data.set;
  *result = CalibrationResult{};
  result->solver = "ceres";

  EstimationProblem p;
  SolveReport report;
  RejectionReport rejection;
  std::function<void(int)> trace;
  if (options.trace)
    trace = [&](int iteration) {
      if (iteration == 0) result->trace.clear();  // a rejection round starts again
      for (size_t c = 0; c < set.cameras.size(); ++c)
        if (p.camera_used(c))
          result->trace.push_back({iteration, static_cast<int>(c), p.Theta(c)});
    };
  if (!BuildAndSolve(CalibrationSpec(data, options), options.solver,
                     RejectionSettings{options.reject_sigma, options.max_reject_rounds},
                     trace, &p, &report, &rejection, error))
    return false;
  ceres::Problem& problem = *p.problem();
  result->iterations = report.iterations;
  result->final_cost = report.final_cost;
  result->converged = report.converged;
  result->termination = report.termination;
  const FitStatistics fit =
      FitStatisticsOf(report.final_cost, p.residual_count(), p.free_parameters());
  result->degrees_of_freedom = fit.degrees_of_freedom;
  result->sigma0 = fit.sigma0;
  result->chi2_p_value = fit.chi2_p_value;
  // One policy with the adjustment: a rejected chi-square test is said, not only
  // printed as a p-value (calibrate repeats every warning on stderr).
  const std::string verdict = ChiSquareVerdict(fit);
  if (!verdict.empty()) result->warnings.push_back(verdict);

  // Covariance of every camera's blocks, all other free blocks marginalised.
  CovarianceRequest angles;
  for (size_t c = 0; c < set.cameras.size(); ++c)
    if (p.camera_used(c)) RequestCameraBlocks(&p, static_cast<int>(c), &angles);
  CovarianceResult covariance;
  bool have_covariance = false;
  if (options.compute_covariance) {
    std::string why;
    have_covariance =
        ComputeCovariances(&problem, angles, CovarianceOptions{}, &covariance, &why);
    if (!have_covariance) result->warnings.push_back(why);
  }

  size_t slot = 0;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!p.camera_used(c)) continue;
    const int ci = static_cast<int>(c);
    result->cameras.push_back(CameraRecordOf(set, p, ci, HeldAngles(options.held, ci),
                                             have_covariance ? &covariance : nullptr, &slot));
  }
  RecordThetaModel(options.theta_model, data.exposures, result);
  result->residuals = p.PixelResiduals();
  if (options.estimate_points) {
    // The markers' own marginals, asked separately: the sparse method refuses many
    // columns, and the angles' covariance must not be lost with the markers'.
    result->points_m.assign(set.points.size(), std::nullopt);
    result->point_covariances_m2.assign(set.points.size(), std::nullopt);
    std::vector<int> point_index;
    CovarianceRequest points;
    for (size_t k = 0; k < set.points.size(); ++k) {
      if (!p.point_used(k) || !p.IsFree(p.point(k))) continue;
      result->points_m[k] = p.Point(k);
      point_index.push_back(static_cast<int>(k));
      points.blocks.push_back(p.point(k));
    }
    CovarianceResult point_cov;
    std::string why;
    if (have_covariance && !point_index.empty() &&
        ComputeCovariances(&problem, points, CovarianceOptions{}, &point_cov, &why)) {
      for (size_t i = 0; i < point_index.size(); ++i)
        result->point_covariances_m2[point_index[i]] = Eigen::Matrix3d(point_cov.blocks[i]);
    }
  }
  result->rejected_observations = rejection.rejected;
  if (rejection.rejected > 0) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "rejected %d of %zu observations with |residual| / sigma_px > %g (%d "
                  "solves); residuals.csv marks them outlier = 1",
                  rejection.rejected, data.sightings.size(), options.reject_sigma,
                  rejection.rounds);
    result->warnings.push_back(buf);
  }
  result->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}  // namespace boresight
