// The objects' error ellipses of a geo-referencing experiment (Tables 3-4): per row,
// georef solver and object, the horizontal (east, north) scatter of the runs' errors of
// objects.csv as a 1-sigma and a 95 % ellipse (ba/stats/error_ellipse.h), written as
// ellipses.dat (one gnuplot data block per row and solver) and ellipses.gp, which draws
// each block into ellipses_<row>_<solver>.png: every object at its true place east and
// north of the target, its 95 % ellipse around its mean error, both magnified by one
// stated factor so that the ellipses show at the scale of the object grid.
#ifndef BORESIGHT_IO_ELLIPSE_PLOT_H_
#define BORESIGHT_IO_ELLIPSE_PLOT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ba/experiment/series.h"
#include "ba/stats/error_ellipse.h"

namespace boresight::io {

struct ObjectEllipses {
  std::string row, solver;
  std::vector<Eigen::Vector2d>
      position_en_m;                  // per object: true, east/north of the target
  std::vector<ErrorEllipse> ellipse;  // per object (set order, O1 first)
  double magnification = 1.0;         // a 1-2-5 number
};

// Appends one ObjectEllipses per georef solver of `records` (the runs of one row; only
// ok runs count). `objects_m`: the objects' true ECEF positions in set order;
// `origin_m`: the target (ECEF), whose east/north axes place the objects; each error is
// taken to east/north at its own object.
void AddObjectEllipses(const std::string& row, const std::vector<RunRecord>& records,
                       const std::vector<Eigen::Vector3d>& objects_m,
                       const Eigen::Vector3d& origin_m, std::vector<ObjectEllipses>* out);

// ellipses.dat: per block a comment line (row, solver, magnification), then one line per
// object: object east_m north_m n mean_e_m mean_n_m sd_e_m sd_n_m corr_en a1_m b1_m
// angle_deg a95_m b95_m (1-sigma and 95 % semi-axes; '?' when under 2 runs); blocks are
// separated by two blank lines (gnuplot's `index`).
std::string EllipseData(const std::vector<ObjectEllipses>& sets);
// ellipses.gp: one PNG per block, ellipses_<row>_<solver>.png.
std::string EllipseScript(const std::vector<ObjectEllipses>& sets,
                          const std::string& title);
// The PNG of one block: the row with characters outside [A-Za-z0-9-] as _XX (hex), so
// that different rows never share a file, then the solver's fixed name.
std::string EllipsePngName(const ObjectEllipses& set);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_ELLIPSE_PLOT_H_
