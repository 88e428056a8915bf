// The frame camera of DATASET.md with the interior orientation of FLIGHT-DATA.md:
// u = (col - cx) * pixel, v = (row - cy) * pixel are the distorted image coordinates
// f (xd, yd) of the Brown-Conrady map (ba/geometry/lens_distortion.h) of the normalised
// x = -d1/d3, y = d2/d3; for a camera without distortion the direction from O to a point
// is proportional to [u, -v, -f] in K (k3 points from the scene to the camera, so the
// unit vector M->O has e3 ~ 1, as in the paper).
#ifndef BORESIGHT_BA_MODEL_CAMERA_MODEL_H_
#define BORESIGHT_BA_MODEL_CAMERA_MODEL_H_

#include <Eigen/Core>
#include <string>

#include "ba/model/image_set.h"

namespace boresight {

// The interior orientation a calibration estimates: the principal point and the
// distortion coefficients (the focal length is carried on its own, as the model's f
// corrected by df).
struct InteriorOrientation {
  double cx_px = 0.0, cy_px = 0.0;
  BrownConrady distortion;
};
InteriorOrientation InteriorOf(const Camera& camera);
// [cx_px, cy_px, k1, k2, k3, p1, p2]: the order of FLIGHT-DATA.md's columns and of the
// estimation's interior block (which holds cx, cy as corrections).
Eigen::Matrix<double, 7, 1> InteriorValues(const InteriorOrientation& interior);
// `camera` with its principal point and distortion replaced by `interior`.
Camera WithInterior(Camera camera, const InteriorOrientation& interior);

// Direction O -> point in K (not normalised) of a pixel, for focal length `focal_m`,
// through the camera's distortion (Undistort). Without distortion these are the pinhole
// numbers [u, -v, -f], bit for bit. False, with *error naming the coefficients and the
// pixel, when the pixel lies beyond a fold of the distortion.
bool RayInCamera(const Camera& camera, double focal_m, double col_px, double row_px,
                 Eigen::Vector3d* d_k, std::string* error);

// Pixel (col, row) of a direction O -> point given in K, through the camera's distortion.
// Returns false, leaving *pixel untouched, when the point is not in front of the camera
// (d3 >= 0).
bool ProjectToPixel(const Camera& camera, double focal_m, const Eigen::Vector3d& d_k,
                    Eigen::Vector2d* pixel);

// True when the pixel lies on the sensor: -0.5 <= col < cols - 0.5, same for rows
// (pixel centres are integers, (0, 0) the top-left one).
bool OnSensor(const Camera& camera, const Eigen::Vector2d& pixel);

// The largest normalised (distorted) radius |(u, v)| / f of the sensor's four outer
// corners (pixel edges, -0.5 and cols - 0.5), for focal length focal_m.
double FrameCornerRadius(const Camera& camera, double focal_m);

// Whether the camera's distortion has a unique inverse over the whole frame: the
// undistorted radius out to which IsInvertibleOver is checked is grown until its image
// covers the frame's corner radius in every direction (barrel distortion pulls the
// corner in). False, with *why naming the coefficients and where the map folds (or
// that it never reaches the corner), when it does not: such a camera would have points
// with two pixels or none, and is refused.
bool DistortionInvertibleOverFrame(const Camera& camera, std::string* why);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_CAMERA_MODEL_H_
