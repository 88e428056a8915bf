// Files of `plan`: plan.md, the table of the Cramer-Rao bound per value of the swept flag
// (built line by line, so that a long sweep can print each line as it is computed), of
// the boresight angles (arcsec) or of each object's position (m); and for a
// geo-referencing scenario objects_bound.csv and the plot of the bound's range over the
// objects against the swept value (object_sd.dat, object_sd.gp, run by gnuplot into
// object_sd.png). The plan's variances are averaged over its draws before the square
// root.
#ifndef BORESIGHT_IO_PLAN_IO_H_
#define BORESIGHT_IO_PLAN_IO_H_

#include <string>
#include <vector>

#include "ba/experiment/planner.h"

namespace boresight::io {

// One value of the sweep of a geo-referencing plan.
struct PlanObjectLine {
  std::string value;  // the swept flag's value ("base" without a sweep)
  ObjectsBound bound;
};

// plan.md of a calibration scenario: the title, the model the bound assumes and the
// table's header; `column` heads the first column (the swept flag, or "scenario"), and
// `target_t3_arcsec` > 0 adds a column saying whether t3's bound is below it; `interior`
// adds the interior parameters' bound (a camera with interior orientation).
std::string PlanThetaHeader(const PlanOptions& options, const std::string& column,
                            double target_t3_arcsec, bool interior = false);
// One line of that table.
std::string PlanThetaLine(const std::string& value, const ThetaBound& bound,
                          double target_t3_arcsec);

// plan.md of a campaign with a time-varying boresight (--theta_model): per line the
// bound of each term (theta0 and the orbital terms arcsec, the rate arcsec per day), the
// largest over the angles not held; targets > 0 add whether the rate's and every
// orbital term's largest sd is below them.
std::string PlanThetaModelHeader(const PlanOptions& options, const ThetaModel& model,
                                 const std::string& column, double target_rate_sd,
                                 double target_orbital_sd_arcsec);
std::string PlanThetaModelLine(const std::string& value, const ThetaModelBound& bound,
                               double target_rate_sd, double target_orbital_sd_arcsec);

// plan.md of a geo-referencing scenario: the title, the model in words
// (`calibration_label` says where the calibration's bound comes from), the planned row
// and its scenario flags when there is one (`row` empty: none), and the table's header;
// `target_sd_m` > 0 adds a column saying whether the largest object sd is below it.
std::string PlanObjectsHeader(const PlanOptions& options,
                              const std::string& calibration_label,
                              const std::string& row,
                              const std::vector<std::string>& row_flags,
                              const std::string& column, double target_sd_m);
// One line of that table: per axis the smallest - largest sd over the objects.
std::string PlanObjectsLine(const PlanObjectLine& line, double target_sd_m);

// objects_bound.csv: value, object, method, n_images, draws, sd_x_m .. sd_u_m.
std::string PlanObjectsCsv(const std::vector<PlanObjectLine>& lines);

// object_sd.dat: one line per value: index, value (spaces replaced by '_'), then the
// smallest and largest over the objects of sd X, Y, Z, the largest sd E, N, U, and the
// smallest sd E, N, U ('?' when none).
std::string PlanObjectPlotData(const std::vector<PlanObjectLine>& lines);
// object_sd.gp: the largest (solid) and smallest (dashed) sd east, north, up (m, each
// object's local frame: what a user of a map reads) against the value; `title` names
// the table and row; `target_sd_m` > 0 draws the target as a horizontal line.
std::string PlanObjectPlotScript(const std::string& title, const std::string& xlabel,
                                 double target_sd_m);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_PLAN_IO_H_
