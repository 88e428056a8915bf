// The ground scene: markers on the ground track, the object grid, check points, laid out
// in the ground-track frame at the target (along = the Earth-relative ground-track
// direction at the epoch, cross = to its right, both horizontal at the target) and set
// on the WGS 84 ellipsoid at their stated heights. Positions are the truth (ECEF, m).
#ifndef BORESIGHT_BA_SIM_GROUND_POINTS_H_
#define BORESIGHT_BA_SIM_GROUND_POINTS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ba/model/image_set.h"
#include "ba/sim/scenario.h"

namespace boresight {

struct TrackFrame {
  Geodetic target;                                     // h = 0
  Eigen::Vector3d origin_j = Eigen::Vector3d::Zero();  // target on the ellipsoid, ECEF
  Eigen::Vector3d along_j = Eigen::Vector3d::UnitX();  // unit, horizontal, forward
  Eigen::Vector3d cross_j = Eigen::Vector3d::UnitY();  // unit, horizontal, to the right

  // The point at `offset` (tangent-plane offset, then put at height h_m above the
  // ellipsoid below it).
  Geodetic PointAt(const TrackOffset& offset) const;
};

// The frame at `target` whose along axis is `velocity_j` (Earth-relative) made
// horizontal.
TrackFrame MakeTrackFrame(const Geodetic& target, const Eigen::Vector3d& velocity_j);

struct ScenePoint {
  std::string id;
  PointRole role = PointRole::kControl;
  Geodetic geodetic;  // true position; the height is exactly the stated one
};

// "M3", "O7", "C1": a point id of `prefix` and a 1-based number.
std::string PointId(char prefix, int number);

// Markers M1.., objects O1.. (Fortran order), check points C1.., in that order.
std::vector<ScenePoint> LayOutScene(const ScenarioOptions& options,
                                    const TrackFrame& frame);

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_GROUND_POINTS_H_
