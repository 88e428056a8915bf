// Collects the control-point observations with their measured exposure geometry; check
// and object points are left out here, once, for every solver.
#include "ba/calib/sightings.h"

namespace boresight {

Sighting SightingOf(const ImageSet& set, const std::vector<Exposure>& exposures, int k,
                    const Eigen::Vector3d& point_m) {
  const Observation& obs = set.observations[k];
  const Exposure& e = exposures[obs.image];
  Sighting s;
  s.observation = k;
  s.image = obs.image;
  s.camera = set.images[obs.image].camera;
  s.point = obs.point;
  s.col_px = obs.col_px;
  s.row_px = obs.row_px;
  s.sigma_px = obs.sigma_px;
  s.c_je = e.c_je;
  s.position_m = e.position_m;
  s.sigma_st_rad = e.sigma_st_rad;
  s.sigma_pos_m = e.sigma_pos_m;
  s.point_m = point_m;
  return s;
}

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
    const Sighting s =
        SightingOf(set, data->exposures, static_cast<int>(k), data->points_m[obs.point]);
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
