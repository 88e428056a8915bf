// The pinhole camera of DATASET.md: u = (col - cx) * pixel, v = (row - cy) * pixel; the
// direction from O to a point is proportional to [u, -v, -f] in K (k3 points from the
// scene to the camera, so the unit vector M->O has e3 ~ 1, as in the paper).
#ifndef BORESIGHT_BA_MODEL_CAMERA_MODEL_H_
#define BORESIGHT_BA_MODEL_CAMERA_MODEL_H_

#include <Eigen/Core>

#include "ba/model/image_set.h"

namespace boresight {

// Direction O -> point in K (not normalised) of a pixel, for focal length `focal_m`.
Eigen::Vector3d RayInCamera(const Camera& camera, double focal_m, double col_px,
                            double row_px);

// Unit vector point -> O in K (the paper's e_K) of a pixel.
Eigen::Vector3d UnitToCameraInK(const Camera& camera, double focal_m, double col_px,
                                double row_px);

// Pixel (col, row) of a direction O -> point given in K. Returns false, leaving *pixel
// untouched, when the point is not in front of the camera (d3 >= 0).
bool ProjectToPixel(const Camera& camera, double focal_m, const Eigen::Vector3d& d_k,
                    Eigen::Vector2d* pixel);

// True when the pixel lies on the sensor: -0.5 <= col < cols - 0.5, same for rows
// (pixel centres are integers, (0, 0) the top-left one).
bool OnSensor(const Camera& camera, const Eigen::Vector2d& pixel);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_CAMERA_MODEL_H_
