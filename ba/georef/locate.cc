// One small problem per point, a spec of the estimation core. The focal block is the
// relative correction of the *calibrated* focal length (the spec's pinhole carries it).
// Cameras and images enter in index order, so their priors come in the order the
// problem always had.
#include "ba/georef/locate.h"

#include <map>

#include "ba/calib/problem_terms.h"
#include "ba/calib/spec_entries.h"
#include "ba/calib/star_tracker_correlation.h"
#include "ba/calib/theta_coefficients.h"
#include "ba/estimation/covariance.h"
#include "ba/estimation/estimation_problem.h"
#include "residuals/gaussian_prior_residual.h"

namespace boresight {

ProblemSpec LocateSpec(const GeorefContext& context, const std::vector<int>& observations,
                       const std::optional<HeightConstraint>& height,
                       const Eigen::Vector3d& initial_m, const LocateOptions& options) {
  const ImageSet& set = *context.set;
  std::map<int, int> camera_of, image_of;  // set index -> spec index (ordered)
  for (int k : observations) {
    const Observation& o = set.observations[k];
    camera_of.emplace(set.images[o.image].camera, 0);
    image_of.emplace(o.image, 0);
  }
  ProblemSpec spec;
  // A theta model (every camera has the same one, ResolveThetaModels): its terms are
  // the core's.
  for (const auto& [c, index] : camera_of)
    if (context.calibration[c].theta_model)
      spec.theta_terms = context.calibration[c].theta_model->model.TermNames();
  const size_t m = spec.theta_terms.size();
  for (auto& [c, index] : camera_of) {
    index = static_cast<int>(spec.cameras.size());
    const CameraCalibrationInput& cal = context.calibration[c];
    CameraSpec camera;
    camera.source = c;
    camera.pinhole = PinholeOf(set.cameras[c]);
    camera.pinhole.focal_m = cal.focal_m;
    camera.theta_rad = cal.theta_rad;
    camera.theta_terms_rad =
        cal.theta_model ? cal.theta_model->terms_rad
                        : std::vector<Eigen::Vector3d>(m, Eigen::Vector3d::Zero());
    if (!options.propagate_theta || cal.held.sum() == 3) {
      camera.theta_constant = true;
    } else if (cal.theta_model) {
      // The prior on the whole [theta0; terms]: the model's correlations (theta0 with
      // the rate above all) decide the sd of theta at an image far from the data.
      std::vector<int> held;
      for (size_t j = 0; j <= m; ++j)
        for (int a = 0; a < 3; ++a)
          if (cal.held[a]) held.push_back(static_cast<int>(3 * j) + a);
      Eigen::MatrixXd w;
      if (cal.theta_model->covariance_rad2 &&
          SqrtInformationOf(*cal.theta_model->covariance_rad2, held, &w)) {
        camera.theta_prior =
            ThetaPrior{StackTheta(cal.theta_rad, camera.theta_terms_rad), w};
        camera.held = cal.held;
      } else {
        camera.theta_constant = true;
      }
    } else if (Eigen::Matrix3d w; cal.covariance_rad2 &&
                                  SqrtInformationOf(*cal.covariance_rad2, cal.held, &w)) {
      camera.theta_prior = ThetaPrior{cal.theta_rad, w};
      camera.held = cal.held;
    } else {
      camera.theta_constant = true;
    }
    if (options.propagate_focal && cal.sd_focal_m && *cal.sd_focal_m > 0.0)
      camera.focal_sigma_rel = *cal.sd_focal_m / cal.focal_m;
    // The calibrated interior orientation, held (as the interior block relative to the
    // camera's principal point).
    camera.interior = cal.interior ? InteriorBlockOf(set.cameras[c], *cal.interior)
                                   : InteriorBlockOf(set.cameras[c]);
    spec.cameras.push_back(camera);
  }
  for (auto& [i, index] : image_of) {
    index = static_cast<int>(spec.images.size());
    spec.images.push_back(ImageEntry(set, context.exposures, i, options.estimate_attitudes,
                                     options.estimate_positions));
    if (m > 0) {
      const CameraCalibrationInput& cal = context.calibration[set.images[i].camera];
      spec.images.back().theta_basis = cal.theta_model
                                           ? cal.theta_model->image_basis.at(i)
                                           : std::vector<double>(m, 0.0);
    }
  }
  CorrelateStarTrackerErrors(set, context.exposures, &spec);
  PointSpec point;
  point.name = observations.empty() ? "" : set.observations[observations.front()].point_id;
  point.source = observations.empty() ? -1 : set.observations[observations.front()].point;
  point.position_m = initial_m;
  point.kind = PointSpec::Kind::kFree;
  point.height = height;
  spec.points.push_back(point);
  for (int k : observations) {
    const Observation& o = set.observations[k];
    MeasurementSpec m;
    m.camera = camera_of.at(set.images[o.image].camera);
    m.image = image_of.at(o.image);
    m.point = 0;
    m.pixel = PixelObservation{o.col_px, o.row_px, o.sigma_px};
    m.observation = k;
    spec.measurements.push_back(m);
  }
  return spec;
}

bool LocatePoint(const GeorefContext& context, const std::vector<int>& observations,
                 const std::optional<HeightConstraint>& height,
                 const Eigen::Vector3d& initial_m, const LocateOptions& options,
                 PointSolution* solution, std::string* error) {
  *solution = PointSolution{};
  if (!options.IsValid(error)) return false;
  EstimationProblem p;
  if (!BuildProblem(LocateSpec(context, observations, height, initial_m, options), &p,
                    error))
    return false;
  for (const CameraSpec& c : p.spec().cameras) {
    solution->theta_propagated |= c.theta_prior.has_value();
    solution->focal_propagated |= c.focal_sigma_rel.has_value();
  }
  if (options.solve) {
    SolveReport report;
    if (!SolveProblem(&p, options.solver, {}, &report, error)) return false;
    solution->iterations = report.iterations;
    solution->converged = report.converged;
    solution->final_cost = report.final_cost;
  } else {
    solution->converged = true;
    p.problem()->Evaluate(ceres::Problem::EvaluateOptions(), &solution->final_cost,
                          nullptr, nullptr, nullptr);
  }
  solution->position_m = p.Point(0);
  solution->residuals = p.PixelResiduals();
  if (options.compute_covariance) {
    CovarianceRequest request;
    request.blocks = {p.point(0)};
    CovarianceResult covariance;
    std::string why;
    if (ComputeCovariances(p.problem(), request, CovarianceOptions{}, &covariance, &why))
      solution->covariance_m2 = Eigen::Matrix3d(covariance.blocks[0]);
    else
      solution->covariance_warning = why;
  }
  return true;
}

}  // namespace boresight
