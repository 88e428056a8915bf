// Files of `plan` for a geo-referencing scenario: the Cramer-Rao bound of each object's
// position per value of the swept flag (objects_bound.csv, m), and the plot of the
// bound's range over the objects against the swept value (object_sd.dat, object_sd.gp,
// run by gnuplot into object_sd.png). Units: metres; the plan's variances are averaged
// over its draws before the square root.
#ifndef BORESIGHT_IO_PLAN_IO_H_
#define BORESIGHT_IO_PLAN_IO_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace boresight::io {

struct PlannedObject {
  std::string id;
  std::string method;  // "multi", "single", or "" (never bounded: not seen, or seen once)
  int n_images = 0;    // in the first draw that bounded it
  int draws = 0;       // draws that bounded it
  Eigen::Vector3d sd_xyz_m = Eigen::Vector3d::Constant(NAN);  // ECEF X, Y, Z
  Eigen::Vector3d sd_enu_m = Eigen::Vector3d::Constant(NAN);  // east, north, up
};

// One value of the sweep.
struct PlanObjectLine {
  std::string value;  // the swept flag's value ("base" without a sweep)
  int images = 0;
  std::optional<Eigen::Vector3d>
      theta_sd_rad;                    // the calibration prior (none: theta known)
  std::optional<double> focal_sd_rel;  // its focal sd (none: focal known)
  std::vector<PlannedObject> objects;  // in set order

  // Smallest and largest sd over the bounded objects, per axis (NaN when none).
  Eigen::Vector3d XyzMin() const;
  Eigen::Vector3d XyzMax() const;
  Eigen::Vector3d EnuMin() const;
  Eigen::Vector3d EnuMax() const;
  int Bounded() const;  // objects with draws > 0
};

// objects_bound.csv: value, object, method, n_images, draws, sd_x_m .. sd_u_m.
std::string PlanObjectsCsv(const std::vector<PlanObjectLine>& lines);

// object_sd.dat: one line per value: index, value (spaces replaced by '_'), then the
// smallest and largest over the objects of sd X, Y, Z, and the largest sd E, N, U ('?'
// when none).
std::string PlanObjectPlotData(const std::vector<PlanObjectLine>& lines);
// object_sd.gp: the largest (solid) and smallest (dashed) sd X, Y, Z against the value;
// `target_sd_m` > 0 draws the target as a horizontal line.
std::string PlanObjectPlotScript(const std::string& title, const std::string& xlabel,
                                 double target_sd_m);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_PLAN_IO_H_
