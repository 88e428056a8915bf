// The calibration's spec (see calibration_spec.h): the set's entries (spec_entries.h)
// and its control sightings as the measurements.
#include "ba/calib/calibration_spec.h"

#include "ba/calib/direction_equations.h"
#include "ba/calib/spec_entries.h"
#include "ba/calib/star_tracker_correlation.h"

namespace boresight {

ProblemSpec CalibrationSpec(const CalibrationData& data, const CeresCalibrationOptions& options) {
  const ImageSet& set = *data.set;
  ProblemSpec spec;
  spec.model = options.model;
  spec.robust = options.robust;
  spec.robust_scale_px = options.robust_scale_px;
  // The direction model (paper eq. 1) has no interior block: its cameras are pinholes.
  const InteriorSelection interior = options.model == MeasurementModel::kDirection
                                         ? InteriorSelection{{}}
                                         : options.estimate_interior;
  AddCameraAndImageEntries(set, data.exposures, options.held, options.estimate_focal,
                           interior, options.estimate_attitudes, options.estimate_positions,
                           &spec);
  for (size_t c = 0; c < options.held_clock.size() && c < spec.cameras.size(); ++c)
    if (options.held_clock[c]) spec.cameras[c].clock_sigma_s.reset();
  if (options.correlate_star_tracker) CorrelateStarTrackerErrors(set, data.exposures, &spec);
  if (!options.theta_model.IsConstant()) {
    spec.theta_terms = options.theta_model.TermNames();
    for (size_t i = 0; i < spec.images.size(); ++i)
      spec.images[i].theta_basis =
          options.theta_model.Basis(data.phases[i].days, data.phases[i].u_rad);
  }
  for (size_t k = 0; k < set.points.size(); ++k)
    spec.points.push_back(
        MarkerEntry(set, static_cast<int>(k), data.points_m[k], options.estimate_points));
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
