// Where the camera looks. Pitch of a line of sight: the angle from the geodetic nadir of
// the spacecraft to the line of sight, measured in the along-track plane (the
// cross-track component is ignored), positive when looking forward (ahead of the
// spacecraft along its Earth-relative velocity), so pitch falls as the spacecraft passes.
// The aimed camera frame K: k3 from the aim point to the camera (look direction -k3),
// k1 the Earth-relative velocity projected normal to k3 (image columns run along
// track), k2 = k3 x k1.
#ifndef BORESIGHT_BA_SIM_POINTING_H_
#define BORESIGHT_BA_SIM_POINTING_H_

#include <Eigen/Core>
#include <functional>
#include <string>

#include "ba/sim/orbit.h"

namespace boresight {

// Pitch (rad) of the point `target_j` seen from `state`.
double PitchTo(const EarthFixedState& state, const Eigen::Vector3d& target_j);

// C_JK (v_J = C_JK v_K) of a camera at `state` whose optical axis passes through
// `aim_j`.
Eigen::Matrix3d CameraAimedAt(const EarthFixedState& state, const Eigen::Vector3d& aim_j);

// Offset from the orbit's epoch (s) at which `target_j` is seen at `pitch_rad`, by
// bisection over [-window_s, window_s] (pitch is monotone there for |pitch| well below
// the horizon angle, ~65 deg from 670 km). `state_at(dt)` gives the state at t0 + dt.
bool SolveTimeForPitch(const std::function<EarthFixedState(double)>& state_at,
                       const Eigen::Vector3d& target_j, double pitch_rad, double window_s,
                       double* dt_s, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_POINTING_H_
