// The adjustment's spec and starting values (see adjust_spec.h). A single-image object
// starts on the height source through the same closed-form intersection georef uses.
#include "ba/georef/adjust_spec.h"

#include <set>

#include "ba/calib/spec_entries.h"
#include "ba/calib/star_tracker_correlation.h"
#include "ba/estimation/outlier_rejection.h"
#include "ba/georef/line_of_sight.h"

namespace boresight {

bool AdjustOptions::IsValid(std::string* why) const {
  if (!solver.IsValid(why)) return false;
  if (!RejectionSettings{reject_sigma, max_reject_rounds}.IsValid(why)) return false;
  if (!(robust_scale_px > 0.0)) {
    *why = "robust_scale_px must be > 0";
    return false;
  }
  if (!(height.sigma_m > 0.0)) {
    *why = "the height sigma must be > 0";
    return false;
  }
  for (const Eigen::Vector3i& h : held)
    if (h.sum() == 3) {
      *why = "all three angles of a camera are held: nothing to estimate";
      return false;
    }
  return true;
}

bool AdjustmentStartOf(const ImageSet& set, const std::vector<Exposure>& exposures,
                       const HeightSource& height, AdjustmentStart* start,
                       std::string* error) {
  const size_t np = set.points.size();
  start->point_m.assign(np, Eigen::Vector3d::Zero());
  start->height.assign(np, std::nullopt);
  start->n_images.assign(np, 0);
  start->observations.assign(np, {});
  for (size_t i = 0; i < set.observations.size(); ++i)
    start->observations[set.observations[i].point].push_back(static_cast<int>(i));
  std::vector<CameraCalibrationInput> model(set.cameras.size());
  for (size_t c = 0; c < set.cameras.size(); ++c) model[c].focal_m = set.cameras[c].focal_m;
  for (size_t k = 0; k < np; ++k) {
    const Point& p = set.points[k];
    std::set<int> images;
    for (int o : start->observations[k]) images.insert(set.observations[o].image);
    start->n_images[k] = static_cast<int>(images.size());
    if (p.role != PointRole::kObject) {
      if (p.has_position) start->point_m[k] = p.EcefM();
      continue;
    }
    if (start->observations[k].empty()) continue;
    std::vector<LineOfSight> lines;
    if (!MakeLinesOfSight(set, exposures, model, start->observations[k], &lines, error))
      return false;
    std::string why;
    if (start->n_images[k] >= 2 && IntersectLines(lines, &start->point_m[k], &why)) continue;
    double h = 0.0, sigma = 0.0;
    if (!SurfacePoint(set, height, static_cast<int>(k), lines.front(), &start->point_m[k],
                      &h, &sigma, error))
      return false;
    start->height[k] = HeightConstraint{h, sigma};
  }
  return true;
}

ProblemSpec AdjustmentSpec(const ImageSet& set, const std::vector<Exposure>& exposures,
                           const AdjustOptions& options, const AdjustmentStart& start) {
  ProblemSpec spec;
  spec.robust = options.robust;
  spec.robust_scale_px = options.robust_scale_px;
  AddCameraAndImageEntries(set, exposures, options.held, options.estimate_focal,
                           options.estimate_interior, options.estimate_attitudes,
                           options.estimate_positions, &spec);
  CorrelateStarTrackerErrors(set, exposures, &spec);
  if (!options.theta_model.IsConstant()) {
    spec.theta_terms = options.theta_model.TermNames();
    for (size_t i = 0; i < spec.images.size(); ++i)
      spec.images[i].theta_basis =
          options.theta_model.Basis(start.phases.at(i).days, start.phases.at(i).u_rad);
  }
  for (size_t k = 0; k < set.points.size(); ++k) {
    const Point& point = set.points[k];
    // Markers as everywhere; objects free, with the height prior of a single image.
    PointSpec p = MarkerEntry(set, static_cast<int>(k), start.point_m[k],
                              point.role == PointRole::kControl && options.estimate_points);
    if (point.role == PointRole::kObject) {
      p.kind = PointSpec::Kind::kFree;
      p.height = start.height[k];
    }
    spec.points.push_back(p);
  }
  for (size_t i = 0; i < set.observations.size(); ++i) {
    const Observation& o = set.observations[i];
    const Point& p = set.points[o.point];
    if (p.role == PointRole::kCheck) continue;  // never in the adjustment
    if (p.role == PointRole::kControl && !p.has_position) continue;
    MeasurementSpec m;
    m.camera = set.images[o.image].camera;
    m.image = o.image;
    m.point = o.point;
    m.pixel = PixelObservation{o.col_px, o.row_px, o.sigma_px};
    m.observation = static_cast<int>(i);
    spec.measurements.push_back(m);
  }
  return spec;
}

}  // namespace boresight
