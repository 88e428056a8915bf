// A summary of an image set for `boresight validate` and reports: what is in it (cameras,
// images, points by role, observations) and the geometry that matters for calibration
// (time span, off-nadir angle of each image). No I/O; angles in rad (degrees only where
// printed).
#ifndef BORESIGHT_BA_MODEL_SUMMARY_H_
#define BORESIGHT_BA_MODEL_SUMMARY_H_

#include <string>
#include <vector>

#include "ba/model/image_set.h"

namespace boresight {

struct CameraSummary {
  std::string id;
  double focal_m = 0.0;
  double pixel_m = 0.0;
  int cols = 0, rows = 0;
};

// Distribution of a count over items (e.g. observations per image).
struct CountStats {
  int min = 0;
  double median = 0.0;  // mean of the two middle values for an even number of items
  int max = 0;
};

struct ImageSetSummary {
  std::vector<CameraSummary> cameras;

  int num_images = 0;
  int num_inertial_attitude = 0;     // images with C_IE (need Earth orientation)
  int num_earth_fixed_attitude = 0;  // images with C_JE
  std::string first_t_utc, last_t_utc;  // earliest and latest exposure, as written
  double time_span_s = 0.0;

  // Off-nadir angle of each image (file order): between the camera's look direction
  // -C_JE C_EK* k3 and the geodetic nadir below O. Empty, with off_nadir_error set, when
  // C_JE cannot be formed (an image time outside the EOP table).
  std::vector<double> off_nadir_rad;
  double off_nadir_min_rad = 0.0, off_nadir_max_rad = 0.0;
  std::string off_nadir_error;

  int num_control = 0, num_check = 0, num_object = 0;
  int num_objects_with_position = 0;
  int num_observations = 0;
  CountStats observations_per_image;

  // Points seen in fewer than two distinct images (cannot be intersected; a control
  // point there constrains little): their number and the first kMaxListedIds ids.
  static constexpr int kMaxListedIds = 10;
  int num_points_in_fewer_than_two_images = 0;
  std::vector<std::string> points_in_fewer_than_two_images;

  bool eop_present = false;
  int eop_rows = 0;
  std::string eop_first_date, eop_last_date;
  bool truth_present = false;
};

ImageSetSummary Summarize(const ImageSet& set);

// The off-nadir angle (rad) of the look direction -C_JE C_EK k3 of a camera at
// `position_m` (ITRS), against the geodetic nadir there.
double OffNadirAngle(const Eigen::Matrix3d& c_je, const Eigen::Matrix3d& c_ek,
                     const Eigen::Vector3d& position_m);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_SUMMARY_H_
