// The shared spec entries (see spec_entries.h).
#include "ba/calib/spec_entries.h"

#include "ba/calib/calibration_result.h"
#include "ba/calib/problem_terms.h"

namespace boresight {

static_assert(kInteriorParameters == kInteriorSize, "one interior block, one order");

CameraSpec CameraEntry(const ImageSet& set, int c, const Eigen::Vector3i& held,
                       bool estimate_focal, const InteriorSelection& interior) {
  const Camera& cam = set.cameras[c];
  CameraSpec camera;
  camera.source = c;
  camera.pinhole = PinholeOf(cam);
  camera.held = held;
  const double sigma_rel = cam.sigma_focal_rel;
  if (estimate_focal && sigma_rel > 0.0) camera.focal_sigma_rel = sigma_rel;
  // [dcx, dcy] start at 0 (corrections to cx, cy), the coefficients at their values.
  camera.interior = InteriorBlockOf(cam);
  camera.interior_mean = camera.interior;
  const Eigen::Matrix<double, 7, 1> sigma = cam.InteriorSigmas();
  for (int j = 0; j < kInteriorSize; ++j)
    camera.interior_sigma[j] = interior.selected[j] && sigma[j] > 0.0 ? sigma[j] : 0.0;
  // The clock correction dt starts at 0: the exposures were interpolated at t_utc +
  // time_offset_s, the model offset.
  if (cam.sigma_time_offset_s > 0.0) camera.clock_sigma_s = cam.sigma_time_offset_s;
  return camera;
}

ImageSpec ImageEntry(const ImageSet& set, const std::vector<Exposure>& exposures, int i,
                     bool estimate_attitude, bool estimate_position) {
  const Exposure& exposure = exposures[i];
  ImageSpec im;
  im.source = i;
  im.name = set.images[i].id;
  im.pose = PoseOf(exposure);
  if (estimate_attitude && exposure.sigma_st_rad.minCoeff() > 0.0)
    im.attitude_sigma_rad = exposure.sigma_st_rad;
  if (estimate_position && exposure.sigma_pos_m > 0.0)
    im.position_sigma_m = exposure.sigma_pos_m;
  return im;
}

void AddCameraAndImageEntries(const ImageSet& set, const std::vector<Exposure>& exposures,
                              const std::vector<Eigen::Vector3i>& held, bool estimate_focal,
                              const InteriorSelection& interior, bool estimate_attitudes,
                              bool estimate_positions, ProblemSpec* spec) {
  for (size_t c = 0; c < set.cameras.size(); ++c)
    spec->cameras.push_back(CameraEntry(set, static_cast<int>(c),
                                        HeldAngles(held, static_cast<int>(c)), estimate_focal,
                                        interior));
  for (size_t i = 0; i < set.images.size(); ++i)
    spec->images.push_back(ImageEntry(set, exposures, static_cast<int>(i), estimate_attitudes,
                                      estimate_positions));
}

PointSpec MarkerEntry(const ImageSet& set, int k, const Eigen::Vector3d& catalogue_m,
                      bool estimate) {
  const Point& point = set.points[k];
  PointSpec p;
  p.source = k;
  p.name = point.id;
  p.position_m = catalogue_m;
  if (estimate && point.sigma_e_m && point.sigma_n_m && point.sigma_u_m) {
    const Geodetic g = point.GeodeticRad();
    p.kind = PointSpec::Kind::kPrior;
    p.prior_mean_m = catalogue_m;
    p.prior_lat_rad = g.lat_rad;
    p.prior_lon_rad = g.lon_rad;
    p.prior_sigma_enu_m = Eigen::Vector3d(*point.sigma_e_m, *point.sigma_n_m, *point.sigma_u_m);
  }
  return p;
}

}  // namespace boresight
