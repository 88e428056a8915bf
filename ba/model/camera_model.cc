// Pinhole projection of DATASET.md: direction in K ~ [u, -v, -f]; a point is in front
// only when d3 < 0 (k3 points from the scene to the camera).
#include "ba/model/camera_model.h"

namespace boresight {

Eigen::Vector3d RayInCamera(const Camera& camera, double focal_m, double col_px,
                            double row_px) {
  const double u = (col_px - camera.cx_px) * camera.pixel_m;
  const double v = (row_px - camera.cy_px) * camera.pixel_m;
  return Eigen::Vector3d(u, -v, -focal_m);
}

Eigen::Vector3d UnitToCameraInK(const Camera& camera, double focal_m, double col_px,
                                double row_px) {
  return -RayInCamera(camera, focal_m, col_px, row_px).normalized();
}

bool ProjectToPixel(const Camera& camera, double focal_m, const Eigen::Vector3d& d_k,
                    Eigen::Vector2d* pixel) {
  if (!(d_k.z() < 0.0)) return false;
  // d ~ [u, -v, -f]: u = -f d1 / d3, v = f d2 / d3.
  const double u = -focal_m * d_k.x() / d_k.z();
  const double v = focal_m * d_k.y() / d_k.z();
  pixel->x() = camera.cx_px + u / camera.pixel_m;
  pixel->y() = camera.cy_px + v / camera.pixel_m;
  return true;
}

bool OnSensor(const Camera& camera, const Eigen::Vector2d& pixel) {
  return pixel.x() >= -0.5 && pixel.x() < camera.cols - 0.5 && pixel.y() >= -0.5 &&
         pixel.y() < camera.rows - 0.5;
}

}  // namespace boresight
