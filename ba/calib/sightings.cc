// Collects the control-point observations with their measured exposure geometry; check
// and object points are left out here, once, for every solver.
#include "ba/calib/sightings.h"

namespace boresight {

bool BuildCalibrationData(const ImageSet& set, CalibrationData* data, std::string* error) {
  data->set = &set;
  if (!ComputeExposures(set, &data->exposures, error)) return false;
  if (!ComputeOrbitPhases(set, data->exposures, &data->phases, error)) return false;
  data->points_m.assign(set.points.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < set.points.size(); ++i)
    if (set.points[i].has_position) data->points_m[i] = set.points[i].EcefM();
  data->sightings.clear();
  data->sightings_of_camera.assign(set.cameras.size(), {});
  for (size_t k = 0; k < set.observations.size(); ++k) {
    const Observation& obs = set.observations[k];
    if (set.points[obs.point].role != PointRole::kControl) continue;
    Sighting s;
    s.observation = static_cast<int>(k);
    s.image = obs.image;
    s.camera = set.images[obs.image].camera;
    s.point = obs.point;
    s.col_px = obs.col_px;
    s.row_px = obs.row_px;
    s.sigma_px = obs.sigma_px;
    s.c_je = data->exposures[obs.image].c_je;
    s.position_m = data->exposures[obs.image].position_m;
    s.sigma_st_rad = data->exposures[obs.image].sigma_st_rad;
    s.sigma_pos_m = data->exposures[obs.image].sigma_pos_m;
    s.point_m = data->points_m[obs.point];
    data->sightings_of_camera[s.camera].push_back(static_cast<int>(data->sightings.size()));
    data->sightings.push_back(s);
  }
  if (data->sightings.empty()) {
    *error = "observations.csv: expected observations of control points (role 'control') "
             "to calibrate from, found none";
    return false;
  }
  return true;
}

}  // namespace boresight
