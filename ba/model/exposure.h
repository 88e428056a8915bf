// The measured geometry of one exposure in the Earth-fixed frame J: the star tracker's
// C_JE (C_JI(t) C_IE for an inertial attitude, or the file's C_JE), the GPS position,
// their sigmas and, from telemetry streams, their motion at the exposure epoch and how
// their errors depend on the stream samples' errors.
#ifndef BORESIGHT_BA_MODEL_EXPOSURE_H_
#define BORESIGHT_BA_MODEL_EXPOSURE_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/geometry/utc_time.h"
#include "ba/model/image_set.h"

namespace boresight {

// One stream sample's share in an exposure's measured value (first order): the error of
// the interpolated attitude about E is sum_k weight_k eps_k (eps_k the error of sample k
// about its E axes); of the position sum_k weight_k(0, 0) eps_k (per axis, the same
// scalar on each).
struct SampleWeight {
  int sample = -1;  // index into the stream
  Eigen::Matrix3d weight = Eigen::Matrix3d::Zero();
};

struct Exposure {
  Eigen::Matrix3d c_je = Eigen::Matrix3d::Identity();  // E -> J, measured
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // O in J, measured
  Eigen::Vector3d sigma_st_rad = Eigen::Vector3d::Zero();  // attitude sd about E axes
  double sigma_pos_m = 0.0;                                // position sd per axis
  UtcTime epoch;  // t_utc + the camera's time_offset_s: where the pose was taken
  // Telemetry only (zero for images.csv poses): the motion at the epoch, as in
  // residuals/observation.h MeasuredPose (velocity, acceleration in J; body rate of C_JE
  // and its derivative in E), and the samples' weights.
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_dot_rad_s2 = Eigen::Vector3d::Zero();
  std::vector<SampleWeight> attitude_weights, position_weights;
};

// Exposures of every image of the set, in image order: from images.csv's poses, or
// interpolated from the telemetry streams at each image's epoch (ba/model/
// telemetry_exposure.h). Returns false with *error ("images.csv: image 'id': ...") when
// an image time lies outside a given EOP table or outside (or in a gap of) a stream.
bool ComputeExposures(const ImageSet& set, std::vector<Exposure>* exposures,
                      std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_EXPOSURE_H_
