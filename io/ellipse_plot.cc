// Error-ellipse files of the geo-referencing experiment (see ellipse_plot.h).
#include "io/ellipse_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ba/geometry/wgs84.h"
#include "ba/model/units.h"
#include "io/gnuplot_runner.h"
#include "io/number_format.h"
#include "io/plot_util.h"

namespace boresight::io {

namespace {

std::string N(double v) { return std::isfinite(v) ? FormatNumber(v) : "?"; }

}  // namespace

void AddObjectEllipses(const std::string& row, const std::vector<RunRecord>& records,
                       const std::vector<Eigen::Vector3d>& objects_m,
                       const Eigen::Vector3d& origin_m,
                       std::vector<ObjectEllipses>* out) {
  const RunRecord* first = nullptr;
  for (const RunRecord& r : records)
    if (r.ok && !r.georef.empty()) {
      first = &r;
      break;
    }
  if (first == nullptr) return;
  const Geodetic target = GeodeticFromEcef(origin_m);
  const Eigen::Matrix3d target_enu = EcefFromEnu(target.lat_rad, target.lon_rad);
  for (size_t s = 0; s < first->georef.size(); ++s) {
    ObjectEllipses set;
    set.row = row;
    set.solver = first->georef[s].solver;
    const size_t n_objects = std::min(first->georef[s].error_m.size(), objects_m.size());
    double spacing = INFINITY, reach = 0.0;
    for (size_t j = 0; j < n_objects; ++j) {
      const Geodetic g = GeodeticFromEcef(objects_m[j]);
      const Eigen::Matrix3d enu = EcefFromEnu(g.lat_rad, g.lon_rad);
      std::vector<Eigen::Vector2d> errors;
      for (const RunRecord& r : records)
        if (r.ok && s < r.georef.size() && j < r.georef[s].error_m.size())
          errors.push_back((enu.transpose() * r.georef[s].error_m[j]).head<2>());
      set.position_en_m.push_back(
          (target_enu.transpose() * (objects_m[j] - origin_m)).head<2>());
      set.ellipse.push_back(ErrorEllipseOf(errors));
      const ErrorEllipse& e = set.ellipse.back();
      if (std::isfinite(e.semi_major_m))
        reach = std::max(reach, e.mean_m.norm() + kEllipse95Scale * e.semi_major_m);
      for (size_t i = 0; i < j; ++i)
        spacing = std::min(spacing, (set.position_en_m[i] - set.position_en_m[j]).norm());
    }
    // The magnified ellipses reach at most 40 % of the grid spacing (1 without a grid).
    if (std::isfinite(spacing) && spacing > 0 && reach > 0)
      set.magnification = Nice125Below(0.4 * spacing / reach);
    out->push_back(std::move(set));
  }
}

std::string EllipseData(const std::vector<ObjectEllipses>& sets) {
  std::ostringstream d;
  d << "# Horizontal error ellipses of the objects over the runs (m, east/north at each "
       "object; angle of the major axis from east towards north, deg): object east_m "
       "north_m n mean_e_m mean_n_m sd_e_m sd_n_m corr_en a1_m b1_m angle_deg a95_m "
       "b95_m\n";
  for (size_t b = 0; b < sets.size(); ++b) {
    const ObjectEllipses& s = sets[b];
    if (b > 0) d << "\n\n";
    d << "# block " << b << ": row " << s.row << " solver " << s.solver
      << " magnification " << FormatNumber(s.magnification) << "\n";
    for (size_t j = 0; j < s.ellipse.size(); ++j) {
      const ErrorEllipse& e = s.ellipse[j];
      const double sd_e = std::sqrt(e.covariance_m2(0, 0)),
                   sd_n = std::sqrt(e.covariance_m2(1, 1));
      d << j + 1 << " " << N(s.position_en_m[j].x()) << " " << N(s.position_en_m[j].y())
        << " " << e.n << " " << N(e.mean_m.x()) << " " << N(e.mean_m.y()) << " "
        << N(sd_e) << " " << N(sd_n) << " " << N(e.covariance_m2(0, 1) / (sd_e * sd_n))
        << " " << N(e.semi_major_m) << " " << N(e.semi_minor_m) << " "
        << N(e.angle_rad * kRadToDeg) << " " << N(kEllipse95Scale * e.semi_major_m) << " "
        << N(kEllipse95Scale * e.semi_minor_m) << "\n";
    }
  }
  return d.str();
}

std::string EllipsePngName(const ObjectEllipses& set) {
  // The solver is one of georef's fixed names (multi, single_ceres, single_fuzzy).
  return "ellipses_" + FileNamePart(set.row) + "_" + set.solver + ".png";
}

std::string EllipseScript(const std::vector<ObjectEllipses>& sets,
                          const std::string& title) {
  std::ostringstream g;
  g << "# gnuplot script: the objects' 95 % horizontal error ellipses of "
    << GnuplotString(title) << ", one PNG per row and solver (run: gnuplot ellipses.gp)\n"
    << "set terminal png size 900,820 noenhanced\nset datafile missing '?'\nset grid\n"
    << "set size ratio -1\nset style ellipse units xy\nset key below\n"
    << "set xlabel 'east of the target, m'\nset ylabel 'north of the target, m'\n"
    << "set offsets graph 0.08, graph 0.08, graph 0.08, graph 0.08\n";
  for (size_t b = 0; b < sets.size(); ++b) {
    const ObjectEllipses& s = sets[b];
    const std::string m = FormatNumber(s.magnification);
    g << "\nset output '" << EllipsePngName(s) << "'\n"
      << "set title "
      << GnuplotString(title + ", row " + s.row + ", " + s.solver +
                       ": 95 % ellipses of the horizontal error, magnified x" + m)
      << "\n"
      << "plot 'ellipses.dat' index " << b << " using ($2+" << m << "*$5):($3+" << m
      << "*$6):(2*" << m << "*$13):(2*" << m << "*$14):12 with ellipses lw 2 lc 1 "
      << "title '95 % ellipse about the mean error (x" << m << ")', \\\n"
      << "     '' index " << b
      << " using 2:3 with points pt 1 lc 0 title 'object (truth)', \\\n"
      << "     '' index " << b
      << " using 2:3:(sprintf('O%d', $1)) with labels offset 0,-1.2 "
         "notitle\n";
  }
  return g.str();
}

}  // namespace boresight::io
