// Scene layout. Offsets are taken in the tangent plane at the target and dropped onto
// the ellipsoid (a 1.4 km offset falls 0.15 m below it); distances along the ground thus
// differ from the nominal ones by ~1e-7 relative, far below every error source.
#include "ba/sim/ground_points.h"

#include <Eigen/Geometry>
#include <cstdio>

namespace boresight {

std::string PointId(char prefix, int number) {
  // snprintf rather than "M" + std::to_string(n): GCC 12 warns falsely (-Wrestrict) on
  // the latter.
  char id[16];
  std::snprintf(id, sizeof(id), "%c%d", prefix, number);
  return id;
}

Geodetic TrackFrame::PointAt(const TrackOffset& offset) const {
  const Eigen::Vector3d tangent =
      origin_j + offset.along_m * along_j + offset.cross_m * cross_j;
  Geodetic g = GeodeticFromEcef(tangent);
  g.h_m = offset.h_m;
  return g;
}

TrackFrame MakeTrackFrame(const Geodetic& target, const Eigen::Vector3d& velocity_j) {
  TrackFrame f;
  f.target = Geodetic{target.lat_rad, target.lon_rad, 0.0};
  f.origin_j = EcefFromGeodetic(f.target);
  const Eigen::Vector3d up = EcefFromEnu(target.lat_rad, target.lon_rad).col(2);
  f.along_j = (velocity_j - velocity_j.dot(up) * up).normalized();
  f.cross_j = f.along_j.cross(up);  // forward x up = right
  return f;
}

std::vector<ScenePoint> LayOutScene(const ScenarioOptions& o, const TrackFrame& frame) {
  std::vector<ScenePoint> points;
  if (o.marker_list.empty() && o.marker_grid_n == 0) {
    for (int i = 0; i < o.n_markers; ++i) {
      const double along = (i - 0.5 * (o.n_markers - 1)) * o.marker_separation_m;
      points.push_back({PointId('M', static_cast<int>(i) + 1), PointRole::kControl,
                        frame.PointAt({along, 0.0, o.marker_h_m})});
    }
  } else if (o.marker_list.empty()) {
    const int m = o.marker_grid_n, rows = o.MarkerGridRows();
    const double step = m > 1 ? o.marker_grid_side_m / (m - 1) : 0.0;
    const double half = m > 1 ? 0.5 * o.marker_grid_side_m : 0.0;
    const double cross_step = rows > 1 ? o.MarkerGridCrossM() / (rows - 1) : 0.0;
    const double cross_half = rows > 1 ? 0.5 * o.MarkerGridCrossM() : 0.0;
    for (int c = 0; c < m; ++c)
      for (int r = 0; r < rows; ++r) {
        const double level = ((c + 2 * r) % 5) / 4.0 - 0.5;
        const TrackOffset offset{-half + c * step, -cross_half + r * cross_step,
                                 o.marker_h_m + o.marker_relief_m * level};
        points.push_back(
            {PointId('M', c * rows + r + 1), PointRole::kControl, frame.PointAt(offset)});
      }
  } else {
    for (size_t i = 0; i < o.marker_list.size(); ++i)
      points.push_back(
          {PointId('M', static_cast<int>(i) + 1), PointRole::kControl, o.marker_list[i]});
  }
  const int n = o.object_grid_n, rows = n > 0 ? o.ObjectGridRows() : 0;
  const double step = n > 1 ? o.object_grid_side_m / (n - 1) : 0.0;
  const double half = n > 1 ? 0.5 * o.object_grid_side_m : 0.0;
  const double cross_step = rows > 1 ? o.ObjectGridCrossM() / (rows - 1) : 0.0;
  const double cross_half = rows > 1 ? 0.5 * o.ObjectGridCrossM() : 0.0;
  points.reserve(points.size() + static_cast<size_t>(n) * rows + o.check_points.size());
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < rows; ++r) {  // Fortran order: the row index runs fastest
      const TrackOffset offset{o.object_offset_along_m - half + c * step,
                               o.object_offset_cross_m - cross_half + r * cross_step,
                               o.object_h_m};
      points.push_back(
          {PointId('O', c * rows + r + 1), PointRole::kObject, frame.PointAt(offset)});
    }
  }
  for (size_t i = 0; i < o.check_points.size(); ++i)
    points.push_back({PointId('C', static_cast<int>(i) + 1), PointRole::kCheck,
                      frame.PointAt(o.check_points[i])});
  return points;
}

}  // namespace boresight
