// The argument of latitude u of a spacecraft: the angle in its orbit plane from the
// ascending node to its position, in the direction of motion, from an inertial (GCRS)
// position and any vector of the plane ahead of it (the velocity, or the position a
// little later). It is the phase of orbit-periodic effects (thermal deformation follows
// the sun angle, which repeats with u on a sun-synchronous orbit).
#ifndef BORESIGHT_BA_GEOMETRY_ARGUMENT_OF_LATITUDE_H_
#define BORESIGHT_BA_GEOMETRY_ARGUMENT_OF_LATITUDE_H_

#include <Eigen/Core>

namespace boresight {

// u in [0, 2 pi) rad of position r_i with `ahead_i` in the orbit plane on the side of
// the motion (r_i x ahead_i along the orbit normal). False when the two are parallel or
// the orbit is equatorial (its node is undefined: normal within 1e-9 rad of the pole).
bool ArgumentOfLatitude(const Eigen::Vector3d& r_i, const Eigen::Vector3d& ahead_i,
                        double* u_rad);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOMETRY_ARGUMENT_OF_LATITUDE_H_
