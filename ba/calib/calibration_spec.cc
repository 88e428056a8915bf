// The calibration's spec (see calibration_spec.h). A sigma of zero in the set means
// "known exactly": that block is held, never given an infinite weight.
#include "ba/calib/calibration_spec.h"

#include "ba/calib/direction_equations.h"
#include "ba/calib/problem_terms.h"

namespace boresight {

ProblemSpec CalibrationSpec(const CalibrationData& data, const CeresCalibrationOptions& options) {
  const ImageSet& set = *data.set;
  ProblemSpec spec;
  spec.model = options.model;
  spec.robust = options.robust;
  spec.robust_scale_px = options.robust_scale_px;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    CameraSpec camera;
    camera.source = static_cast<int>(c);
    camera.pinhole = PinholeOf(set.cameras[c]);
    camera.held = HeldAngles(options.held, static_cast<int>(c));
    const double sigma_rel = set.cameras[c].sigma_focal_rel;
    if (options.estimate_focal && sigma_rel > 0.0) camera.focal_sigma_rel = sigma_rel;
    spec.cameras.push_back(camera);
  }
  for (size_t i = 0; i < set.images.size(); ++i) {
    const Image& image = set.images[i];
    ImageSpec im;
    im.source = static_cast<int>(i);
    im.name = image.id;
    im.pose = PoseOf(data.exposures[i]);
    if (options.estimate_attitudes && image.SigmaStRad().minCoeff() > 0.0)
      im.attitude_sigma_rad = image.SigmaStRad();
    if (options.estimate_positions && image.sigma_pos_m > 0.0)
      im.position_sigma_m = image.sigma_pos_m;
    spec.images.push_back(im);
  }
  for (size_t k = 0; k < set.points.size(); ++k) {
    const Point& point = set.points[k];
    PointSpec p;
    p.source = static_cast<int>(k);
    p.name = point.id;
    p.position_m = data.points_m[k];
    if (options.estimate_points && point.sigma_e_m && point.sigma_n_m && point.sigma_u_m) {
      const Geodetic g = point.GeodeticRad();
      p.kind = PointSpec::Kind::kPrior;
      p.prior_mean_m = data.points_m[k];
      p.prior_lat_rad = g.lat_rad;
      p.prior_lon_rad = g.lon_rad;
      p.prior_sigma_enu_m = Eigen::Vector3d(*point.sigma_e_m, *point.sigma_n_m, *point.sigma_u_m);
    }
    spec.points.push_back(p);
  }
  for (size_t k = 0; k < data.sightings.size(); ++k) {
    const Sighting& s = data.sightings[k];
    MeasurementSpec m;
    m.camera = s.camera;
    m.image = s.image;
    m.point = s.point;
    m.pixel = PixelObservation{s.col_px, s.row_px, s.sigma_px};
    m.observation = s.observation;
    if (options.model == MeasurementModel::kDirection)
      m.direction_sigma_rad = DirectionSigma(set, s);
    m.excluded = k < options.excluded_sightings.size() && options.excluded_sightings[k];
    spec.measurements.push_back(m);
  }
  return spec;
}

}  // namespace boresight
