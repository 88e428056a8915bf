// A circular Keplerian orbit built in the inertial frame I (GCRS) and read out in the
// Earth-fixed frame J (ITRS) through the same ERFA chain the reader uses (C_JI(t) of
// ba/geometry/earth_orientation.h). It is placed so that at the epoch t0 the spacecraft
// is at a chosen geodetic height straight above the target (its geodetic nadir point).
// Times are offsets from t0 in SI seconds; positions m, velocities m/s.
#ifndef BORESIGHT_BA_SIM_ORBIT_H_
#define BORESIGHT_BA_SIM_ORBIT_H_

#include <Eigen/Core>
#include <string>

#include "ba/geometry/earth_orientation.h"
#include "ba/geometry/utc_time.h"
#include "ba/geometry/wgs84.h"

namespace boresight {

constexpr double kEarthGm = 3.986004418e14;  // WGS 84 GM, m^3/s^2

struct CircularOrbit {
  UtcTime epoch;          // t0
  double radius_m = 0.0;  // geocentric radius
  double inclination_rad = 0.0;
  double raan_rad = 0.0;           // right ascension of the ascending node (GCRS)
  double arg_latitude0_rad = 0.0;  // argument of latitude at t0
  double mean_motion_rad_s = 0.0;  // sqrt(GM / r^3)

  // Position and velocity in I at t0 + dt_s.
  void InertialState(double dt_s, Eigen::Vector3d* r_i, Eigen::Vector3d* v_i) const;
};

// The orbit whose spacecraft is at geodetic (target.lat, target.lon, altitude_m) at
// `epoch`: the node and argument of latitude are solved in closed form from that point
// expressed in I (Earth rotation enters through C_JI(epoch), so no iteration is needed).
// `ascending`: the pass goes north (argument of latitude in (-90, 90) deg). Fails when
// the target latitude is beyond what the inclination reaches.
bool PlaceOrbitOverTarget(const UtcTime& epoch, const EarthOrientation& eop,
                          const Geodetic& target, double altitude_m,
                          double inclination_rad, bool ascending, CircularOrbit* orbit,
                          std::string* error);

// Spacecraft position in J and its velocity relative to the rotating Earth
// (v_J = C_JI v_I - omega x r_J) at the UTC instant `time`.
struct EarthFixedState {
  Eigen::Matrix3d c_ji = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r_j = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_j = Eigen::Vector3d::Zero();
};
EarthFixedState StateAt(const CircularOrbit& orbit, const UtcTime& time,
                        const EarthOrientation& eop);

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_ORBIT_H_
