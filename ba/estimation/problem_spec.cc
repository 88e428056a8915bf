// Validation of a problem specification: everything the builder would otherwise CHECK
// (a residual's constructor aborts on a sigma <= 0) is refused here with its index.
#include "ba/estimation/problem_spec.h"

#include <cmath>

namespace boresight {
namespace {

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

const char* RobustLossName(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone: return "none";
    case RobustLoss::kHuber: return "huber";
    case RobustLoss::kCauchy: return "cauchy";
  }
  return "?";
}

bool ParseRobustLoss(const std::string& text, RobustLoss* loss) {
  for (RobustLoss l : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy})
    if (text == RobustLossName(l)) {
      *loss = l;
      return true;
    }
  return false;
}

bool ProblemSpec::IsValid(std::string* why) const {
  if (!Positive(robust_scale_px)) {
    *why = "robust_scale_px must be > 0";
    return false;
  }
  for (size_t c = 0; c < cameras.size(); ++c) {
    const CameraSpec& cam = cameras[c];
    if (!cam.theta_constant && cam.held.sum() == 3) {
      *why = "all three angles of camera #" + std::to_string(c) +
             " are held: nothing to estimate";
      return false;
    }
    if (cam.focal_sigma_rel && !Positive(*cam.focal_sigma_rel)) {
      *why = "camera #" + std::to_string(c) + ": the focal prior sd must be > 0";
      return false;
    }
    if (!Positive(cam.pinhole.focal_m) || !Positive(cam.pinhole.pixel_m)) {
      *why = "camera #" + std::to_string(c) + ": focal length and pixel pitch must be > 0";
      return false;
    }
    if (!(cam.interior_sigma.array() >= 0.0).all() || !cam.interior_sigma.allFinite() ||
        !cam.interior.allFinite() || !cam.interior_mean.allFinite()) {
      *why = "camera #" + std::to_string(c) +
             ": the interior orientation, its prior mean and sds must be finite, the sds "
             ">= 0";
      return false;
    }
    if (cam.clock_sigma_s && (!Positive(*cam.clock_sigma_s) || !std::isfinite(cam.clock_s) ||
                              model == MeasurementModel::kDirection)) {
      *why = "camera #" + std::to_string(c) +
             ": a clock is estimated with a finite start, a prior sd > 0 and the "
             "collinearity model";
      return false;
    }
    if (!theta_terms.empty() && !cam.theta_terms_rad.empty() &&
        cam.theta_terms_rad.size() != theta_terms.size()) {
      *why = "camera #" + std::to_string(c) + ": a theta model takes one start per term";
      return false;
    }
    const int width = 3 * (1 + static_cast<int>(theta_terms.size()));
    if (cam.theta_prior && (cam.theta_prior->mean_rad.size() != width ||
                            cam.theta_prior->sqrt_information.rows() != width ||
                            cam.theta_prior->sqrt_information.cols() != width)) {
      *why = "camera #" + std::to_string(c) + ": a theta prior must be " +
             std::to_string(width) + " wide, as the theta block";
      return false;
    }
    if (cam.EstimatesInterior() && model == MeasurementModel::kDirection) {
      *why = "camera #" + std::to_string(c) +
             ": the direction model has no interior orientation to estimate";
      return false;
    }
  }
  std::vector<int> group_of(images.size(), -1);
  for (size_t g = 0; g < attitude_groups.size(); ++g) {
    const AttitudeGroupPrior& group = attitude_groups[g];
    const Eigen::Index n = 3 * static_cast<Eigen::Index>(group.images.size());
    if (group.images.empty() || group.covariance.rows() != n || group.covariance.cols() != n ||
        !group.covariance.allFinite() || !Positive(group.floor_variance)) {
      *why = "attitude group #" + std::to_string(g) +
             ": expected images, a finite 3n x 3n covariance and a floor > 0";
      return false;
    }
    for (int i : group.images) {
      if (i < 0 || i >= static_cast<int>(images.size()) || group_of[i] >= 0 ||
          images[i].attitude_sigma_rad) {
        *why = "attitude group #" + std::to_string(g) +
               ": an image out of range, in two groups or with its own attitude prior";
        return false;
      }
      group_of[i] = static_cast<int>(g);
    }
  }
  for (size_t i = 0; i < images.size(); ++i) {
    const ImageSpec& im = images[i];
    if ((im.attitude_sigma_rad && !(im.attitude_sigma_rad->minCoeff() > 0.0)) ||
        (im.position_sigma_m && !Positive(*im.position_sigma_m))) {
      *why = "image #" + std::to_string(i) + ": a prior sd must be > 0";
      return false;
    }
    bool finite = true;
    for (double b : im.theta_basis) finite = finite && std::isfinite(b);
    if (im.theta_basis.size() != theta_terms.size() || !finite) {
      *why = "image #" + std::to_string(i) + ": expected a finite theta basis of " +
             std::to_string(theta_terms.size()) + " values, found " +
             std::to_string(im.theta_basis.size());
      return false;
    }
  }
  for (size_t k = 0; k < points.size(); ++k) {
    const PointSpec& p = points[k];
    if (p.kind == PointSpec::Kind::kPrior && !(p.prior_sigma_enu_m.minCoeff() > 0.0)) {
      *why = p.name + ": the catalogue prior sd must be > 0";
      return false;
    }
    if (p.height && !Positive(p.height->sigma_m)) {
      *why = p.name + ": the height prior sd must be > 0";
      return false;
    }
  }
  for (size_t m = 0; m < measurements.size(); ++m) {
    const MeasurementSpec& s = measurements[m];
    if (s.camera < 0 || s.camera >= static_cast<int>(cameras.size()) || s.image < 0 ||
        s.image >= static_cast<int>(images.size()) || s.point < 0 ||
        s.point >= static_cast<int>(points.size())) {
      *why = "measurement #" + std::to_string(m) + " refers to a missing block";
      return false;
    }
    if (!Positive(s.pixel.sigma_px) ||
        (model == MeasurementModel::kDirection && !Positive(s.direction_sigma_rad))) {
      *why = "measurement #" + std::to_string(m) + ": its sigma must be > 0";
      return false;
    }
  }
  return true;
}

}  // namespace boresight
