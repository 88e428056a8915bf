// The calibration's measurements: every observation of a control point (marker), with
// the measured geometry it needs (star-tracker C_JE*, GPS position, catalogue position,
// the camera's model C_EK* and focal length). Check and object points never enter.
#ifndef BORESIGHT_BA_CALIB_SIGHTINGS_H_
#define BORESIGHT_BA_CALIB_SIGHTINGS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ba/model/exposure.h"
#include "ba/model/image_set.h"
#include "ba/model/orbit_phase.h"

namespace boresight {

struct Sighting {
  int observation = -1;  // index into ImageSet::observations
  int image = -1;
  int camera = -1;
  int point = -1;
  double col_px = 0.0, row_px = 0.0, sigma_px = 0.0;
  Eigen::Matrix3d c_je = Eigen::Matrix3d::Identity();  // measured, E -> J
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // measured O, ECEF
  Eigen::Vector3d sigma_st_rad = Eigen::Vector3d::Zero();  // the exposure's sigmas
  double sigma_pos_m = 0.0;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();     // catalogue marker, ECEF
};

// The image set's control sightings and exposures, grouped for the solvers.
struct CalibrationData {
  const ImageSet* set = nullptr;
  std::vector<Exposure> exposures;      // per image
  std::vector<OrbitPhase> phases;       // per image: days since t0, argument of latitude
  std::vector<Sighting> sightings;      // control observations, in file order
  std::vector<Eigen::Vector3d> points_m;  // per point: catalogue ECEF (zero for objects)
  // Per camera: indices into sightings, and the images that observe a marker.
  std::vector<std::vector<int>> sightings_of_camera;
};

// Builds the calibration data of `set`. Fails (with *error) when an image lies outside
// the EOP table or no camera has a control sighting.
// Observation k as a sighting of point_m with its image's measured exposure geometry.
Sighting SightingOf(const ImageSet& set, const std::vector<Exposure>& exposures, int k,
                    const Eigen::Vector3d& point_m);

bool BuildCalibrationData(const ImageSet& set, CalibrationData* data, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_SIGHTINGS_H_
