// Circular orbit in GCRS; placement over the target by spherical trigonometry of the
// target direction in I at t0.
#include "ba/sim/orbit.h"

#include <Eigen/Geometry>
#include <cmath>

namespace boresight {

void CircularOrbit::InertialState(double dt_s, Eigen::Vector3d* r_i,
                                  Eigen::Vector3d* v_i) const {
  const double u = arg_latitude0_rad + mean_motion_rad_s * dt_s;
  const double cu = std::cos(u), su = std::sin(u);
  const double co = std::cos(raan_rad), so = std::sin(raan_rad);
  const double ci = std::cos(inclination_rad), si = std::sin(inclination_rad);
  // Perifocal-free form: r = R (cos u P + sin u Q), P the node direction, Q 90 deg on.
  const Eigen::Vector3d p(co, so, 0.0);
  const Eigen::Vector3d q(-so * ci, co * ci, si);
  *r_i = radius_m * (cu * p + su * q);
  *v_i = radius_m * mean_motion_rad_s * (-su * p + cu * q);
}

bool PlaceOrbitOverTarget(const UtcTime& epoch, const EarthOrientation& eop,
                          const Geodetic& target, double altitude_m,
                          double inclination_rad, bool ascending, CircularOrbit* orbit,
                          std::string* error) {
  const Geodetic above{target.lat_rad, target.lon_rad, altitude_m};
  const Eigen::Vector3d r_j = EcefFromGeodetic(above);
  const Eigen::Vector3d r_i = CelestialToTerrestrial(epoch, eop).transpose() * r_j;
  const double radius = r_i.norm();
  const Eigen::Vector3d d = r_i / radius;
  const double si = std::sin(inclination_rad);
  // z = sin(u) sin(i): the orbit reaches the target's declination only if |z| <= sin i.
  if (std::abs(d.z()) > std::abs(si) * (1.0 - 1e-12)) {
    *error =
        "expected a target the orbit can pass over (|declination| < inclination), "
        "found declination " +
        std::to_string(std::asin(d.z()) * 180.0 / M_PI) + " deg";
    return false;
  }
  const double u_rise = std::asin(d.z() / si);
  const double u = ascending ? u_rise : M_PI - u_rise;
  // In-plane: (d.x, d.y) = Rot(raan) (cos u, sin u cos i).
  const double raan = std::atan2(d.y(), d.x()) -
                      std::atan2(std::sin(u) * std::cos(inclination_rad), std::cos(u));
  orbit->epoch = epoch;
  orbit->radius_m = radius;
  orbit->inclination_rad = inclination_rad;
  orbit->raan_rad = std::remainder(raan, 2.0 * M_PI);
  orbit->arg_latitude0_rad = u;
  orbit->mean_motion_rad_s = std::sqrt(kEarthGm / (radius * radius * radius));
  return true;
}

EarthFixedState StateAt(const CircularOrbit& orbit, const UtcTime& time,
                        const EarthOrientation& eop) {
  Eigen::Vector3d r_i, v_i;
  orbit.InertialState(SecondsBetween(orbit.epoch, time), &r_i, &v_i);
  EarthFixedState s;
  s.c_ji = CelestialToTerrestrial(time, eop);
  s.r_j = s.c_ji * r_i;
  // d/dt (C_JI r_I) = C_JI v_I + (dC_JI/dt) r_I, and dC_JI/dt = -Phi(omega_J) C_JI.
  s.v_j = s.c_ji * v_i - EarthRotationRateItrs(eop).cross(s.r_j);
  return s;
}

}  // namespace boresight
