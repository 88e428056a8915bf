// Lines of sight and the closed-form locators. The fuzzy observer processes eq. (5)
// (rank 2) and eq. (4) (rank 1) as two measurement blocks per pass, each a Kalman-style
// elementary correction r* <- r* - K z with P <- (I - K H) P (Joseph form).
#include "ba/georef/line_of_sight.h"

#include <Eigen/Dense>
#include <cmath>

#include "ba/geometry/rotation.h"
#include "ba/geometry/wgs84.h"
#include "ba/model/camera_model.h"

namespace boresight {

bool ThetaOfImage(const CameraCalibrationInput& cal, int image, Eigen::Vector3d* theta) {
  if (!cal.theta_model) {
    *theta = cal.theta_rad;
    return true;
  }
  if (image < 0 || image >= static_cast<int>(cal.theta_model->image_theta_rad.size()))
    return false;
  *theta = cal.theta_model->image_theta_rad[image];
  return true;
}

bool MakePixelLineOfSight(const ImageSet& set, const std::vector<Exposure>& exposures,
                          const std::vector<CameraCalibrationInput>& calibration,
                          int image, double col_px, double row_px, LineOfSight* line,
                          std::string* error) {
  const Image& im = set.images[image];
  const CameraCalibrationInput& cal = calibration[im.camera];
  const Camera& camera = set.cameras[im.camera];
  Eigen::Vector3d theta;
  if (!ThetaOfImage(cal, image, &theta)) {
    *error = "image '" + im.id + "': its camera's theta model was not resolved for it";
    return false;
  }
  const Eigen::Matrix3d c_ek = CorrectedCek(theta, camera.CekModel());
  Eigen::Vector3d d_k;
  if (!RayInCamera(cal.interior ? WithInterior(camera, *cal.interior) : camera,
                   cal.focal_m, col_px, row_px, &d_k, error)) {
    *error = "image '" + im.id + "': " + *error;
    return false;
  }
  line->origin_m = exposures[image].position_m;
  line->direction = (exposures[image].c_je * (c_ek * d_k)).normalized();
  line->observation = -1;
  return true;
}

bool PixelOfPoint(const ImageSet& set, const std::vector<Exposure>& exposures,
                  const std::vector<CameraCalibrationInput>& calibration, int image,
                  const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel) {
  const Image& im = set.images[image];
  const CameraCalibrationInput& cal = calibration[im.camera];
  const Camera& camera = set.cameras[im.camera];
  Eigen::Vector3d theta;
  if (!ThetaOfImage(cal, image, &theta)) return false;
  const Eigen::Matrix3d c_ek = CorrectedCek(theta, camera.CekModel());
  const Eigen::Vector3d d_k =
      c_ek.transpose() *
      (exposures[image].c_je.transpose() * (point_m - exposures[image].position_m));
  return ProjectToPixel(cal.interior ? WithInterior(camera, *cal.interior) : camera,
                        cal.focal_m, d_k, pixel);
}

bool MakeLineOfSight(const ImageSet& set, const std::vector<Exposure>& exposures,
                     const std::vector<CameraCalibrationInput>& calibration,
                     int observation, LineOfSight* line, std::string* error) {
  const Observation& o = set.observations[observation];
  if (!MakePixelLineOfSight(set, exposures, calibration, o.image, o.col_px, o.row_px,
                            line, error))
    return false;
  line->observation = observation;
  return true;
}

bool MakeLinesOfSight(const ImageSet& set, const std::vector<Exposure>& exposures,
                      const std::vector<CameraCalibrationInput>& calibration,
                      const std::vector<int>& observations, std::vector<LineOfSight>* lines,
                      std::string* error) {
  lines->assign(observations.size(), LineOfSight());
  for (size_t i = 0; i < observations.size(); ++i)
    if (!MakeLineOfSight(set, exposures, calibration, observations[i], &(*lines)[i], error))
      return false;
  return true;
}

bool IntersectLines(const std::vector<LineOfSight>& lines, Eigen::Vector3d* point_m,
                    std::string* error) {
  if (lines.size() < 2) {
    *error =
        "expected at least two lines of sight, found " + std::to_string(lines.size());
    return false;
  }
  // Phi(e)^T Phi(e) = I - e e^T; Phi(e)^T (e x R) = (I - e e^T) R. Centred on the first
  // origin so that the normal equations do not lose digits to the 6.4e6 m coordinates.
  const Eigen::Vector3d centre = lines.front().origin_m;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const LineOfSight& l : lines) {
    const Eigen::Matrix3d p =
        Eigen::Matrix3d::Identity() - l.direction * l.direction.transpose();
    a += p;
    b += p * (l.origin_m - centre);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev[0] > 1e-12 * ev[2])) {
    *error = "lines of sight are parallel (smallest eigenvalue " + std::to_string(ev[0]) +
             " of " + std::to_string(ev[2]) + ")";
    return false;
  }
  *point_m = centre + a.ldlt().solve(b);
  return true;
}

double LargestConvergenceAngle(const std::vector<LineOfSight>& lines) {
  double best = 0.0;
  for (size_t i = 0; i < lines.size(); ++i)
    for (size_t j = i + 1; j < lines.size(); ++j) {
      const Eigen::Vector3d& a = lines[i].direction;
      const Eigen::Vector3d& b = lines[j].direction;
      best = std::max(best, std::atan2(a.cross(b).norm(), a.dot(b)));
    }
  return best;
}

bool IntersectSurface(const LineOfSight& line, double height_m, Eigen::Vector3d* point_m,
                      std::string* error, int* newton_steps) {
  const double a = kWgs84A + height_m, b = kWgs84B + height_m;
  // Quadric (x^2 + y^2)/a^2 + z^2/b^2 = 1 along O + t d: q2 t^2 + 2 q1 t + q0 = 0.
  const Eigen::Vector3d w(1.0 / (a * a), 1.0 / (a * a), 1.0 / (b * b));
  const Eigen::Vector3d& o = line.origin_m;
  const Eigen::Vector3d& d = line.direction;
  const double q2 = d.cwiseProduct(w).dot(d);
  const double q1 = d.cwiseProduct(w).dot(o);
  const double q0 = o.cwiseProduct(w).dot(o) - 1.0;
  const double disc = q1 * q1 - q2 * q0;
  if (!(disc >= 0.0) || !(q0 > 0.0)) {
    *error = !(q0 > 0.0) ? "the image position lies below the surface at height " +
                               std::to_string(height_m) + " m"
                         : "the line of sight misses the surface at height " +
                               std::to_string(height_m) + " m";
    return false;
  }
  // Nearer root, written to avoid cancellation: t = q0 / (-q1 + sqrt(disc)).
  double t = q0 / (-q1 + std::sqrt(disc));
  if (!(t > 0.0)) {
    *error =
        "the surface at height " + std::to_string(height_m) + " m lies behind the camera";
    return false;
  }
  int steps = 0;
  for (; steps < 20; ++steps) {
    const Eigen::Vector3d p = o + t * d;
    const Geodetic g = GeodeticFromEcef(p);
    const double slope = EcefFromEnu(g.lat_rad, g.lon_rad).col(2).dot(d);  // dh/dt
    if (!(std::fabs(slope) > 1e-6)) {
      *error = "the line of sight grazes the surface (incidence within 1e-6 rad)";
      return false;
    }
    const double dt = (g.h_m - height_m) / slope;
    t -= dt;
    if (std::fabs(dt) < 1e-7) {
      ++steps;
      break;
    }
  }
  *point_m = o + t * d;
  if (newton_steps != nullptr) *newton_steps = steps;
  return true;
}

bool FuzzySingleOptions::IsValid(std::string* why) const {
  if (passes < 1) {
    *why = "passes must be >= 1";
    return false;
  }
  if (!(s0_m > 0.0) || !(noise_m > 0.0)) {
    *why = "s0_m and noise_m must be > 0";
    return false;
  }
  return true;
}

bool FuzzySingleImage(const LineOfSight& line, double height_m,
                      const Eigen::Vector3d& initial_m, const FuzzySingleOptions& options,
                      FuzzySingleResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  const double a = kWgs84A + height_m, b = kWgs84B + height_m;
  const Eigen::Vector3d e = -line.direction;  // the paper's e_J: point -> O
  const Eigen::Matrix3d phi_e = Phi(e);
  const double r2 = options.noise_m * options.noise_m;
  Eigen::Vector3d r = initial_m;
  Eigen::Matrix3d p = Eigen::Matrix3d::Identity() * options.s0_m * options.s0_m;
  double last = 0.0;
  for (int pass = 0; pass < options.passes; ++pass) {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    {  // Eq. (5): Phi(e) dr = e x (r* - R).
      const Eigen::Vector3d z = e.cross(r - line.origin_m);
      const Eigen::Matrix3d s =
          phi_e * p * phi_e.transpose() + r2 * Eigen::Matrix3d::Identity();
      const Eigen::Matrix3d k = p * phi_e.transpose() * s.inverse();
      const Eigen::Vector3d dr = k * z;
      r -= dr;
      total += dr;
      const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * phi_e;
      p = ikh * p * ikh.transpose() + r2 * k * k.transpose();
    }
    {  // Eq. (4): e°^T dr = s - a (derived) or a - s (printed).
      const Eigen::Vector3d r0(r.x(), r.y(), a * r.z() / b);
      const double s_norm = r0.norm();
      const Eigen::Vector3d e0 = r0 / s_norm;
      const double z = options.printed_sign ? a - s_norm : s_norm - a;
      const double s = e0.dot(p * e0) + r2;
      const Eigen::Vector3d k = p * e0 / s;
      const Eigen::Vector3d dr = k * z;
      r -= dr;
      total += dr;
      const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * e0.transpose();
      p = ikh * p * ikh.transpose() + r2 * k * k.transpose();
    }
    last = total.norm();
    if (!r.allFinite() || r.norm() > 2.0 * kWgs84A) {
      *error = "fuzzy observer diverged at pass " + std::to_string(pass + 1) +
               " (|r| = " + std::to_string(r.norm()) + " m)";
      return false;
    }
  }
  result->point_m = r;
  result->passes = options.passes;
  result->last_correction_m = last;
  return true;
}

}  // namespace boresight
