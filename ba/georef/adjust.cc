// The joint adjustment in named steps: starting values and spec (adjust_spec.cc), one
// build-and-solve of the core (with rejection rounds when asked), the Schur-complement
// covariances, then the per-camera, per-point and check-point results.
#include "ba/georef/adjust.h"

#include <chrono>
#include <cstdio>

#include "ba/calib/camera_record.h"
#include "ba/calib/ceres_calibration.h"
#include "ba/calib/observability.h"
#include "ba/calib/problem_terms.h"
#include "ba/calib/sightings.h"
#include "ba/calib/theta_model_observability.h"
#include "ba/estimation/covariance.h"
#include "ba/estimation/fit_statistics.h"
#include "ba/estimation/fixed_pieces.h"
#include "ba/estimation/outlier_rejection.h"
#include "ba/geometry/rotation.h"

namespace boresight {

std::vector<CameraCalibrationInput> CalibrationInputs(const ImageSet& set,
                                                      const CalibrationResult& result) {
  std::vector<CameraCalibrationInput> out(set.cameras.size());
  for (size_t c = 0; c < set.cameras.size(); ++c) out[c].focal_m = set.cameras[c].focal_m;
  for (const CameraCalibration& cal : result.cameras) {
    CameraCalibrationInput& in = out[cal.camera];
    in.theta_rad = cal.theta_rad;
    in.held = cal.held;
    in.covariance_rad2 = cal.covariance_rad2;
    in.focal_m = cal.focal_m;
    in.sd_focal_m = cal.sd_focal_m;
    in.interior = cal.interior;
    if (!result.theta_model.IsConstant())
      in.theta_model = ThetaModelInput{result.theta_model,
                                       cal.theta_terms_rad,
                                       cal.theta_model_covariance_rad2,
                                       result.theta_t0,
                                       result.theta_span_days,
                                       {},
                                       {}};
  }
  return out;
}

namespace {

// A theta model in the adjustment, checked as calibrate checks it on the same markers
// (ba/calib/theta_model_observability.h): each image's argument of latitude for
// orbital terms, and every term determined by the control sightings. The objects add
// little on theta (each is a free point), so a term the markers cannot tell is refused
// here too, by name and with its figure.
bool AdjustThetaModelApplies(const ImageSet& set, const AdjustOptions& options,
                             std::vector<OrbitPhase>* phases, std::string* error) {
  CalibrationData data;
  if (!BuildCalibrationData(set, &data, error) ||
      !ThetaModelApplies(data, options.theta_model, error))
    return false;
  std::vector<Eigen::Vector3i> held = options.held;
  held.resize(set.cameras.size(), Eigen::Vector3i::Zero());
  const ObservabilityOptions limits;
  std::string refused;
  for (const ThetaModelObservability& o : AnalyseThetaModelObservability(
           data, options.theta_model, held, limits.max_condition, limits.max_sd_rad))
    if (!o.diagnostic.empty()) refused += (refused.empty() ? "" : "; ") + o.diagnostic;
  if (!refused.empty()) {
    *error = refused +
             " (from the control points' sightings). Spread the passes over "
             "more days or over the orbit, or choose a smaller --theta_model";
    return false;
  }
  *phases = data.phases;
  return true;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void RecordSolve(const EstimationProblem& p, const SolveReport& report,
                 const RejectionReport& rejection, AdjustResult* result) {
  CalibrationResult& cal = result->calibration;
  cal.iterations = report.iterations;
  cal.final_cost = report.final_cost;
  cal.converged = report.converged;
  cal.termination = report.termination;
  const FitStatistics fit =
      FitStatisticsOf(report.final_cost, p.residual_count(), p.free_parameters());
  cal.degrees_of_freedom = fit.degrees_of_freedom;
  cal.sigma0 = fit.sigma0;
  cal.chi2_p_value = fit.chi2_p_value;
  if (!report.converged)
    result->warnings.push_back("the adjustment did not converge (" + report.termination +
                               "): its numbers are not a solution");
  const std::string verdict = ChiSquareVerdict(fit);
  if (!verdict.empty()) result->warnings.push_back(verdict);
  cal.rejected_observations = rejection.rejected;
  result->reject_rounds = rejection.rounds;
  result->linear_solver = report.linear_solver;
  result->schur_structure = report.schur_structure;
  result->reduced_columns = report.reduced_columns;
  result->reduced_parts = report.reduced_parts;
  result->reduced_shared = report.shared_columns;
  result->largest_part_columns = report.largest_part_columns;
  AdjustTimings& t = result->timings;
  t.iteration_seconds = report.timings.iteration_seconds;
  t.solve_seconds = report.timings.solve_seconds;
  t.linear_solver_seconds = report.timings.linear_solver_seconds;
  t.jacobian_seconds = report.timings.jacobian_seconds;
  t.residual_seconds = report.timings.residual_seconds;
}

// Marginal covariances by the Schur complement: the points eliminated once, the reduced
// system inverted once, then a 3x3 back-substitution per point. A point seen along one
// line loses only its own; when the Schur method fails, the angles' covariance still
// comes from the dense/sparse method.
bool AdjustCovariances(const ImageSet& set, EstimationProblem* p, int threads,
                       AdjustResult* result, CovarianceResult* covariance,
                       std::vector<int>* point_slot) {
  const auto start = std::chrono::steady_clock::now();
  CovarianceRequest request;
  for (size_t c = 0; c < set.cameras.size(); ++c)
    if (p->camera_used(c)) RequestCameraBlocks(p, static_cast<int>(c), &request);
  point_slot->assign(set.points.size(), -1);
  for (size_t k = 0; k < set.points.size(); ++k)
    if (p->point_used(k) && p->IsFree(p->point(k))) {
      (*point_slot)[k] = static_cast<int>(request.eliminated.size());
      request.eliminated.push_back(p->point(k));
      request.eliminated_names.push_back("point " + set.points[k].id);
    }
  request.drop_singular = true;
  std::string why;
  CovarianceOptions limits;
  limits.threads = threads;
  const bool ok = ComputeCovariances(p->problem(), request, limits, covariance, &why);
  if (!covariance->eliminated_failure.empty())
    result->warnings.push_back("no point covariances: " + covariance->eliminated_failure);
  if (!ok) result->warnings.push_back("no covariance of the angles: " + why);
  if (!covariance->dropped.empty()) {
    char figure[64];
    std::snprintf(figure, sizeof(figure), "%.3g", covariance->dropped.front().second);
    result->warnings.push_back(
        "no covariance for " + std::to_string(covariance->dropped.size()) +
        " points whose own information is rank-deficient (dropped from the others' "
        "covariance; first: " + request.eliminated_names[covariance->dropped.front().first] +
        ", condition number " + figure + ")");
  }
  result->timings.covariance_seconds = SecondsSince(start);
  result->covariance_parts = covariance->reduced_parts;
  result->covariance_shared = covariance->reduced_shared;
  return ok;
}

void RecordCameras(const ImageSet& set, const AdjustOptions& options,
                   const EstimationProblem& p, const CovarianceResult* covariance,
                   CalibrationResult* cal) {
  size_t slot = 0;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!p.camera_used(c)) continue;
    const int ci = static_cast<int>(c);
    cal->cameras.push_back(
        CameraRecordOf(set, p, ci, HeldAngles(options.held, ci), covariance, &slot));
  }
}

// Every point of the set in set order: the adjusted objects and estimated markers, the
// check points located with the adjusted calibration (`checks`), the rest with a note.
// Each point on its own (its lines of sight, convergence angle, CE90 and LE90), the
// points in the fixed pieces on up to two threads; the results and warnings are then
// recorded in point order, so nothing depends on the threads.
void RecordPoints(const ImageSet& set, const std::vector<Exposure>& exposures,
                  const std::vector<CameraCalibrationInput>& adjusted,
                  const AdjustmentStart& start, EstimationProblem& p,
                  const CovarianceResult* covariance, const std::vector<int>& point_slot,
                  const GeorefResult& checks, int threads, AdjustResult* result) {
  const size_t n = set.points.size();
  std::vector<LocatedPoint> points(n);
  std::vector<std::string> warnings(n);
  const auto record = [&](size_t k) {
    LocatedPoint& lp = points[k];
    lp.point = static_cast<int>(k);
    lp.n_images = start.n_images[k];
    lp.n_observations = static_cast<int>(start.observations[k].size());
    if (set.points[k].role == PointRole::kCheck) {
      for (const LocatedPoint& c : checks.points)
        if (c.point == lp.point) lp = c;
    } else if (p.point_used(k) && p.IsFree(p.point(k))) {
      lp.located = true;
      lp.method = start.height[k] ? "single" : "multi";
      lp.solver = "adjust";
      lp.position_m = p.Point(k);
      if (start.height[k]) {
        lp.height_used_m = start.height[k]->height_m;
        lp.height_sigma_m = start.height[k]->sigma_m;
      }
      if (covariance != nullptr && !covariance->eliminated.empty() &&
          covariance->eliminated[point_slot[k]].size() == 9)
        lp.covariance_m2 = Eigen::Matrix3d(covariance->eliminated[point_slot[k]]);
      std::vector<LineOfSight> lines;
      std::string no_line;
      if (MakeLinesOfSight(set, exposures, adjusted, start.observations[k], &lines, &no_line))
        lp.convergence_rad = LargestConvergenceAngle(lines);
      else
        warnings[k] =
            "point '" + set.points[k].id + "': no convergence angle: " + no_line;
      lp.iterations = result->calibration.iterations;
      FinishLocatedPoint(set, &lp);
    } else {
      lp.note = p.point_used(k) ? "held at the catalogue" : "not observed";
    }
  };
  ForEachFixedPiece(threads, [&](int piece) {
    const auto [from, to] = PieceRange(n, piece);
    for (size_t k = from; k < to; ++k) record(k);
  });
  for (size_t k = 0; k < n; ++k) {
    if (!warnings[k].empty()) result->warnings.push_back(warnings[k]);
    result->points.push_back(std::move(points[k]));
  }
}

}  // namespace

bool RunAdjustment(const ImageSet& set, const AdjustOptions& options,
                   AdjustResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  const auto start_time = std::chrono::steady_clock::now();
  *result = AdjustResult{};
  result->calibration.solver = "adjust";
  std::vector<Exposure> exposures;
  AdjustmentStart start;
  if (!ComputeExposures(set, &exposures, error) ||
      !AdjustmentStartOf(set, exposures, options.height, &start, error))
    return false;
  if (!options.theta_model.IsConstant() &&
      !AdjustThetaModelApplies(set, options, &start.phases, error))
    return false;
  ProblemSpec spec = AdjustmentSpec(set, exposures, options, start);
  if (spec.measurements.empty()) {
    *error = "no observation of a control or object point to adjust";
    return false;
  }
  EstimationProblem p;
  SolveReport report;
  RejectionReport rejection;
  if (!BuildAndSolve(std::move(spec), options.solver,
                     RejectionSettings{options.reject_sigma, options.max_reject_rounds}, {},
                     &p, &report, &rejection, error))
    return false;
  result->parameter_blocks = p.ReportedParameterBlocks();
  result->residual_blocks = p.problem()->NumResidualBlocks();
  RecordSolve(p, report, rejection, result);

  CovarianceResult covariance;
  std::vector<int> point_slot;
  const bool have_cov = AdjustCovariances(set, &p, options.solver.schur_threads, result,
                                          &covariance, &point_slot);
  RecordCameras(set, options, p, have_cov ? &covariance : nullptr, &result->calibration);
  RecordThetaModel(options.theta_model, exposures, &result->calibration);
  result->phases = start.phases;
  result->calibration.residuals = p.PixelResiduals();
  // The adjusted poses (C_JE = C_JE* Exp(delta), O = R* + dR), for the RPC export.
  result->exposures = exposures;
  for (size_t i = 0; i < p.spec().images.size(); ++i) {
    const int source = p.spec().images[i].source;
    if (source < 0 || !p.image_used(static_cast<int>(i))) continue;
    result->exposures[source].c_je =
        result->exposures[source].c_je * ExpRotation(p.Attitude(static_cast<int>(i)));
    result->exposures[source].position_m += p.Position(static_cast<int>(i));
  }
  if (rejection.rejected > 0) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "rejected %d of %zu observations with |residual| / sigma_px > %g (%d "
                  "solves); residuals.csv marks them outlier = 1",
                  rejection.rejected, p.spec().measurements.size(), options.reject_sigma,
                  rejection.rounds);
    result->warnings.push_back(buf);
  }

  // Check points, located with the adjusted calibration: georef over the checks only.
  GeorefResult checks;
  GeorefContext context;
  GeorefOptions go;
  go.height = options.height;
  go.only_checks = true;
  if (!MakeGeorefContext(set, CalibrationInputs(set, result->calibration), &context,
                         error) ||
      !RunGeoref(context, go, &checks, error))
    return false;
  for (const std::string& w : checks.warnings) result->warnings.push_back(w);
  result->checks = checks.checks;
  RecordPoints(set, exposures, context.calibration, start, p,
               have_cov ? &covariance : nullptr, point_slot, checks,
               options.solver.schur_threads, result);
  result->calibration.seconds = SecondsSince(start_time);
  return true;
}

}  // namespace boresight
