// Sightings are rebuilt here for non-control points from the same exposures as
// BuildCalibrationData's, so that both kinds are predicted by one function.
#include "ba/calib/residuals_at.h"

#include "ba/calib/problem_terms.h"

namespace boresight {

std::vector<ObservationResidual> ResidualsAtModel(
    const CalibrationData& data,
    const std::vector<std::optional<Eigen::Vector3d>>& start_m) {
  const ImageSet& set = *data.set;
  std::vector<ObservationResidual> out;
  for (size_t k = 0; k < set.observations.size(); ++k) {
    const Observation& obs = set.observations[k];
    const bool control = set.points[obs.point].role == PointRole::kControl;
    const bool started =
        obs.point < static_cast<int>(start_m.size()) && start_m[obs.point];
    if (!control && !started) continue;
    const Sighting s =
        SightingOf(set, data.exposures, static_cast<int>(k),
                   control ? data.points_m[obs.point] : *start_m[obs.point]);
    ObservationResidual r;
    if (PixelResidual(data, s, Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d::Zero(),
                      Eigen::Vector3d::Zero(), s.point_m, &r))
      out.push_back(r);
  }
  return out;
}

std::optional<std::vector<ObservationResidual>> ResidualsAtAngles(
    const CalibrationData& data, const std::vector<CameraCalibration>& cameras) {
  const ImageSet& set = *data.set;
  std::vector<Eigen::Vector3d> theta(set.cameras.size(), Eigen::Vector3d::Zero());
  std::vector<double> focal_rel(set.cameras.size(), 0.0);
  for (const CameraCalibration& c : cameras) {
    if (!c.theta_terms_rad.empty() || c.interior_estimated.any() || c.clock_estimated)
      return std::nullopt;
    theta[c.camera] = c.theta_rad;
    focal_rel[c.camera] = c.focal_m / set.cameras[c.camera].focal_m - 1.0;
  }
  std::vector<ObservationResidual> out;
  for (const Sighting& s : data.sightings) {
    ObservationResidual r;
    if (PixelResidual(data, s, theta[s.camera], focal_rel[s.camera],
                      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), s.point_m, &r))
      out.push_back(r);
  }
  return out;
}

double PixelChiSquare(const std::vector<ObservationResidual>& residuals) {
  double sum = 0.0;
  for (const ObservationResidual& r : residuals)
    if (!r.outlier) sum += r.norm_res * r.norm_res;
  return sum;
}

}  // namespace boresight
