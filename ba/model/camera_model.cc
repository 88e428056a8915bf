// The frame camera: pinhole projection with the distortion added as a displacement that
// is exactly zero for a camera without one (so such a camera keeps its pinhole numbers to
// the last bit), and the frame-wide invertibility check of the distortion.
#include "ba/model/camera_model.h"

#include <algorithm>
#include <cmath>

namespace boresight {
InteriorOrientation InteriorOf(const Camera& camera) {
  return InteriorOrientation{camera.cx_px, camera.cy_px, camera.distortion};
}

Eigen::Matrix<double, 7, 1> InteriorValues(const InteriorOrientation& o) {
  Eigen::Matrix<double, 7, 1> v;
  const BrownConrady& d = o.distortion;
  v << o.cx_px, o.cy_px, d.k1, d.k2, d.k3, d.p1, d.p2;
  return v;
}

Camera WithInterior(Camera camera, const InteriorOrientation& interior) {
  camera.cx_px = interior.cx_px;
  camera.cy_px = interior.cy_px;
  camera.distortion = interior.distortion;
  return camera;
}

bool RayInCamera(const Camera& camera, double focal_m, double col_px, double row_px,
                 Eigen::Vector3d* d_k, std::string* error) {
  const double u = (col_px - camera.cx_px) * camera.pixel_m;
  const double v = (row_px - camera.cy_px) * camera.pixel_m;
  if (camera.distortion.IsZero()) {
    *d_k = Eigen::Vector3d(u, -v, -focal_m);
    return true;
  }
  Eigen::Vector2d x;
  if (!Undistort(camera.distortion, Eigen::Vector2d(u / focal_m, v / focal_m), &x,
                 error)) {
    *error = "camera '" + camera.id + "', pixel (" + std::to_string(col_px) + ", " +
             std::to_string(row_px) + "): " + *error;
    return false;
  }
  *d_k = Eigen::Vector3d(focal_m * x.x(), -focal_m * x.y(), -focal_m);
  return true;
}

bool ProjectToPixel(const Camera& camera, double focal_m, const Eigen::Vector3d& d_k,
                    Eigen::Vector2d* pixel) {
  if (!(d_k.z() < 0.0)) return false;
  // d ~ [u, -v, -f]: u = -f d1 / d3, v = f d2 / d3.
  const double u = -focal_m * d_k.x() / d_k.z();
  const double v = focal_m * d_k.y() / d_k.z();
  // xd - x of the normalised coordinates: +-0 without distortion.
  const Eigen::Vector2d shift = camera.distortion.Displacement(
      Eigen::Vector2d(-d_k.x() / d_k.z(), d_k.y() / d_k.z()));
  pixel->x() = camera.cx_px + u / camera.pixel_m + focal_m * shift.x() / camera.pixel_m;
  pixel->y() = camera.cy_px + v / camera.pixel_m + focal_m * shift.y() / camera.pixel_m;
  return true;
}

bool OnSensor(const Camera& camera, const Eigen::Vector2d& pixel) {
  return pixel.x() >= -0.5 && pixel.x() < camera.cols - 0.5 && pixel.y() >= -0.5 &&
         pixel.y() < camera.rows - 0.5;
}

double FrameCornerRadius(const Camera& camera, double focal_m) {
  double r = 0.0;
  for (const double col : {-0.5, camera.cols - 0.5})
    for (const double row : {-0.5, camera.rows - 0.5})
      r = std::max(r, std::hypot(col - camera.cx_px, row - camera.cy_px));
  return r * camera.pixel_m / focal_m;
}

bool DistortionInvertibleOverFrame(const Camera& camera, std::string* why) {
  const BrownConrady& d = camera.distortion;
  if (d.IsZero()) return true;
  const double corner = FrameCornerRadius(camera, camera.focal_m);
  // Grow the checked radius until the distorted radius reaches the corner along every
  // direction (1 deg apart); a map that never gets there folds back or saturates.
  double radius = corner;
  for (int round = 0; round < 16; ++round) {
    std::string fold;
    if (!IsInvertibleOver(d, radius, &fold)) {
      *why = "camera '" + camera.id + "': " + fold;
      return false;
    }
    double reach = INFINITY;
    for (int a = 0; a < 360; ++a) {
      const double phi = 2.0 * M_PI * a / 360.0;
      reach = std::min(reach,
                       d.Distort(radius * Eigen::Vector2d(std::cos(phi), std::sin(phi)))
                           .norm());
    }
    if (reach >= corner) return true;
    radius *= std::min(2.0, 1.01 * corner / reach);
  }
  *why = "camera '" + camera.id + "': distortion " + d.Describe() +
         " does not reach the frame's corner (normalised radius " +
         std::to_string(corner) + ") in every direction: the frame's corners have no "
         "undistorted direction";
  return false;
}

}  // namespace boresight
