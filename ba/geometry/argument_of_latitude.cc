// Argument of latitude from the orbit normal and the node (see argument_of_latitude.h).
#include "ba/geometry/argument_of_latitude.h"

#include <Eigen/Geometry>
#include <cmath>

namespace boresight {

bool ArgumentOfLatitude(const Eigen::Vector3d& r_i, const Eigen::Vector3d& ahead_i,
                        double* u_rad) {
  const Eigen::Vector3d h = r_i.cross(ahead_i);
  if (!(h.norm() > 1e-12 * r_i.norm() * ahead_i.norm())) return false;
  const Eigen::Vector3d normal = h.normalized();
  const Eigen::Vector3d node = Eigen::Vector3d::UnitZ().cross(normal);  // ascending node
  if (!(node.norm() > 1e-9)) return false;
  const Eigen::Vector3d n = node.normalized();
  const double u = std::atan2(r_i.dot(normal.cross(n)), r_i.dot(n));
  *u_rad = u < 0.0 ? u + 2.0 * M_PI : u;
  return true;
}

}  // namespace boresight
