// Plan's files (see plan_io.h).
#include "io/plan_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "ba/model/units.h"
#include "io/csv_writer.h"
#include "io/experiment_io.h"
#include "io/gnuplot_runner.h"
#include "io/number_format.h"

namespace boresight::io {

namespace {

std::optional<double> Finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::string DatNumber(double v) { return std::isfinite(v) ? FormatNumber(v) : "?"; }

std::string Fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

std::string RangeCell(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "-";
  return FormatArcsec(lo) + " - " + FormatArcsec(hi);
}

// The measurement model of the object bound, for the output.
std::string ObjectModelText(const PlanOptions& options,
                            const std::string& calibration_label) {
  std::ostringstream m;
  m << "Model: per object, the problem georef solves for it (ba/georef/locate.h) at the "
       "truth, its position marginalised over the rest. Included: the collinearity of "
       "the object's observations (every whitened residual N(0, 1); pixel rounding as a "
       "Gaussian of variance p^2/12); per image the star-tracker attitude and GPS "
       "position "
    << (options.nuisance ? "unknown with their priors" : "known exactly")
    << "; for objects seen in one image, on the ellipsoid, a height prior of sd "
    << FormatArcsec(options.height_sigma_m)
    << " m at their true height (a height bias, e.g. objects 40 m above the surface the "
       "method assumes, is not a variance and is not in the bound); theta "
    << (options.theta == PlanTheta::kCalibration
            ? "unknown with the covariance of the calibration's bound (" +
                  calibration_label + ")"
            : std::string("known exactly"))
    << "; the focal length "
    << (options.focal == PlanFocal::kCalibration
            ? "with the sd of the calibration's bound "
              "(exact when it does not estimate it)"
        : options.focal == PlanFocal::kPrior
            ? "with the camera's prior sd sigma_focal_rel (a calibration that does not "
              "estimate it)"
            : "known exactly")
    << ". Theta and focal enter as independent priors, as georef applies a calibration "
       "(their correlation is dropped). Objects are bounded one at a time; their errors "
       "are correlated through theta, the focal length and each image's errors. Averaged "
       "as variances over "
    << options.draws << " geometries (seed " << options.seed
    << "); cells: smallest - largest over the objects of the per-object sd.";
  return m.str();
}

}  // namespace

std::string PlanThetaHeader(const PlanOptions& options, const std::string& column,
                            double target_t3_arcsec, bool interior) {
  std::ostringstream t;
  t << "## Cramer-Rao bound of the boresight angles, arcsec (1 sigma)\n\n"
    << "Model: the calibration's collinearity residuals and priors at the truth, "
    << "nuisance " << (options.nuisance ? "unknown with its prior" : "known exactly")
    << "; every whitened residual N(0, 1), pixel rounding as a Gaussian of variance "
       "p^2/12; averaged as variances over "
    << options.draws << " geometries (seed " << options.seed << ").\n\n";
  if (interior)
    t << "Interior orientation: the bound of the principal point (px) and the "
         "Brown-Conrady coefficients, each estimated with its camera.csv prior (the "
         "prior's sd where the data add nothing); 'held' where camera.csv gives none.\n\n";
  t << "| " << column << " | images | sightings | sd t1 | sd t2 | sd t3 |"
    << (interior ? " sd cx | sd cy | sd k1 | sd k2 | sd k3 | sd p1 | sd p2 |" : "")
    << (target_t3_arcsec > 0 ? " t3 below target |" : "") << "\n|---|---|---|---|---|---|"
    << (interior ? "---|---|---|---|---|---|---|" : "")
    << (target_t3_arcsec > 0 ? "---|" : "") << "\n";
  return t.str();
}

std::string PlanThetaLine(const std::string& value, const ThetaBound& bound,
                          double target_t3_arcsec) {
  const Eigen::Vector3d sd = bound.sd_rad * kRadToArcsec;
  std::ostringstream t;
  t << "| " << value << " | " << bound.images << " | " << bound.sightings << " | "
    << Fixed3(sd[0]) << " | " << Fixed3(sd[1]) << " | " << Fixed3(sd[2]) << " |";
  if (bound.has_interior)
    for (int j = 0; j < 7; ++j)
      t << " " << (bound.interior_sd[j] > 0.0 ? Fixed3(bound.interior_sd[j]) : "held") << " |";
  if (target_t3_arcsec > 0) t << (sd[2] < target_t3_arcsec ? " yes |" : " no |");
  t << "\n";
  return t.str();
}

std::string PlanThetaModelHeader(const PlanOptions& options, const ThetaModel& model,
                                 const std::string& column, double target_rate_sd,
                                 double target_orbital_sd_arcsec) {
  std::ostringstream t;
  t << "## Cramer-Rao bound of a time-varying boresight, --theta_model="
    << ThetaModelName(model) << " (1 sigma)\n\n"
    << "Model: the calibration's collinearity residuals and priors at the truth with "
       "theta(t) = theta0 + rate (t - t0) + sum_k [a_k cos(k u) + b_k sin(k u)], "
       "nuisance "
    << (options.nuisance ? "unknown with its prior" : "known exactly")
    << "; averaged as variances over " << options.draws << " campaigns (seed "
    << options.seed
    << "). Each cell: the largest sd over t1, t2, t3 (arcsec; the rate "
       "arcsec per day), then t1 / t2 / t3.\n\n";
  std::vector<std::string> terms = model.TermNames();
  terms.insert(terms.begin(), "theta0");
  t << "| " << column << " | images | sightings |";
  for (const std::string& term : terms) t << " sd " << term << " |";
  if (target_rate_sd > 0) t << " rate below target |";
  if (target_orbital_sd_arcsec > 0) t << " orbital below target |";
  t << "\n|---|---|---|";
  for (size_t j = 0; j < terms.size(); ++j) t << "---|";
  if (target_rate_sd > 0) t << "---|";
  if (target_orbital_sd_arcsec > 0) t << "---|";
  t << "\n";
  return t.str();
}

std::string PlanThetaModelLine(const std::string& value, const ThetaModelBound& bound,
                               double target_rate_sd, double target_orbital_sd_arcsec) {
  std::ostringstream t;
  t << "| " << value << " | " << bound.images << " | " << bound.sightings << " |";
  double rate = 0.0, orbital = 0.0;
  for (size_t j = 0; j < bound.terms.size(); ++j) {
    const Eigen::Vector3d sd = bound.sd.segment<3>(3 * j) * kRadToArcsec;
    t << " " << FormatWith("%.4g", sd.maxCoeff()) << " (" << FormatWith("%.3g", sd[0])
      << " / " << FormatWith("%.3g", sd[1]) << " / " << FormatWith("%.3g", sd[2])
      << ") |";
    if (bound.terms[j] == "rate_per_day") rate = sd.maxCoeff();
    if (bound.terms[j].rfind("cos", 0) == 0 || bound.terms[j].rfind("sin", 0) == 0)
      orbital = std::max(orbital, sd.maxCoeff());
  }
  if (target_rate_sd > 0) t << (rate < target_rate_sd ? " yes |" : " no |");
  if (target_orbital_sd_arcsec > 0)
    t << (orbital < target_orbital_sd_arcsec ? " yes |" : " no |");
  t << "\n";
  return t.str();
}

std::string PlanObjectsHeader(const PlanOptions& options,
                              const std::string& calibration_label,
                              const std::string& row,
                              const std::vector<std::string>& row_flags,
                              const std::string& column, double target_sd_m) {
  std::ostringstream t;
  t << "## Cramer-Rao bound of the objects' positions, m (1 sigma)\n\n"
    << ObjectModelText(options, calibration_label) << "\n\n";
  if (!row.empty()) {
    t << "Row " << row << (row_flags.empty() ? "" : ":");
    for (const std::string& f : row_flags) t << " " << f;
    t << "\n\n";
  }
  t << "| " << column
    << " | images | objects | theta prior sd, arcsec | focal prior sd | sd X | sd Y "
       "| sd Z | sd E | sd N | sd U |"
    << (target_sd_m > 0 ? " largest sd below target |" : "")
    << "\n|---|---|---|---|---|---|---|---|---|---|---|"
    << (target_sd_m > 0 ? "---|" : "") << "\n";
  return t.str();
}

std::string PlanObjectsLine(const PlanObjectLine& line, double target_sd_m) {
  const ObjectsBound& b = line.bound;
  int multi = 0, single = 0;
  for (const PlannedObject& o : b.objects) {
    multi += o.method == "multi";
    single += o.method == "single";
  }
  std::string objects_cell = std::to_string(b.Bounded());
  if (multi > 0) objects_cell += " multi";
  if (single > 0) objects_cell += multi > 0 ? "/single" : " single";
  if (b.Bounded() < static_cast<int>(b.objects.size()))
    objects_cell += " (of " + std::to_string(b.objects.size()) + ")";
  const Eigen::Vector3d lo = b.XyzMin(), hi = b.XyzMax(), elo = b.EnuMin(),
                        ehi = b.EnuMax();
  std::ostringstream t;
  t << "| " << line.value << " | " << b.images << " | " << objects_cell << " | "
    << (b.theta_sd_rad ? FormatTriple(*b.theta_sd_rad * kRadToArcsec)
                       : std::string("known"))
    << " | " << (b.focal_sd_rel ? Fixed3(*b.focal_sd_rel) : std::string("known"));
  for (int i = 0; i < 3; ++i) t << " | " << RangeCell(lo[i], hi[i]);
  for (int i = 0; i < 3; ++i) t << " | " << RangeCell(elo[i], ehi[i]);
  t << " |";
  if (target_sd_m > 0) t << (hi.maxCoeff() < target_sd_m ? " yes |" : " no |");
  t << "\n";
  return t.str();
}

std::string PlanObjectsCsv(const std::vector<PlanObjectLine>& lines) {
  CsvWriter out("objects_bound.csv",
                {"value", "object", "method", "n_images", "draws", "sd_x_m", "sd_y_m",
                 "sd_z_m", "sd_e_m", "sd_n_m", "sd_u_m"});
  for (const PlanObjectLine& line : lines)
    for (const PlannedObject& o : line.bound.objects) {
      out.Text(line.value);
      out.Id(o.id);
      out.Text(o.method);
      out.Integer(o.n_images);
      out.Integer(o.draws);
      for (int i = 0; i < 3; ++i) out.OptionalNumber(Finite(o.sd_xyz_m[i]));
      for (int i = 0; i < 3; ++i) out.OptionalNumber(Finite(o.sd_enu_m[i]));
      out.EndRow();
    }
  return out.content();
}

std::string PlanObjectPlotData(const std::vector<PlanObjectLine>& lines) {
  std::ostringstream d;
  d << "# Cramer-Rao bound of the objects' sd, m, per value of the swept flag: index "
       "value "
       "sd_x_min sd_x_max sd_y_min sd_y_max sd_z_min sd_z_max sd_e_max sd_n_max sd_u_max "
       "sd_e_min sd_n_min sd_u_min ('?' = none)\n";
  for (size_t k = 0; k < lines.size(); ++k) {
    std::string value = lines[k].value.empty() ? "base" : lines[k].value;
    std::replace(value.begin(), value.end(), ' ', '_');
    const Eigen::Vector3d lo = lines[k].bound.XyzMin(), hi = lines[k].bound.XyzMax(),
                          enu = lines[k].bound.EnuMax(), enu_lo = lines[k].bound.EnuMin();
    d << k + 1 << " " << value;
    for (int i = 0; i < 3; ++i) d << " " << DatNumber(lo[i]) << " " << DatNumber(hi[i]);
    for (int i = 0; i < 3; ++i) d << " " << DatNumber(enu[i]);
    for (int i = 0; i < 3; ++i) d << " " << DatNumber(enu_lo[i]);
    d << "\n";
  }
  return d.str();
}

std::string PlanObjectPlotScript(const std::string& title, const std::string& xlabel,
                                 double target_sd_m) {
  auto quoted = [](const std::string& s) { return GnuplotString(s); };
  std::ostringstream g;
  g << "# gnuplot script: the bound of the objects' sd against the swept value (run: "
       "gnuplot "
       "object_sd.gp)\n"
    << "set terminal png size 960,560 noenhanced\nset output 'object_sd.png'\n"
    << "set datafile missing '?'\nset grid\nset key outside right\n"
    << "set title " << quoted(title) << "\n"
    << "set xlabel " << quoted(xlabel)
    << "\nset ylabel 'Cramer-Rao bound of the sd, m (east, north, up of each object)'\n"
    << "set yrange [0:*]\nset offsets 0.3, 0.3, 0, 0\n"
    << "plot 'object_sd.dat' using 1:9:xtic(2) with linespoints lc 1 pt 7 "
       "title 'east, largest', \\\n"
    << "     '' using 1:12 with linespoints lc 1 dt 2 pt 6 title 'east, smallest', \\\n"
    << "     '' using 1:10 with linespoints lc 2 pt 5 title 'north, largest', \\\n"
    << "     '' using 1:13 with linespoints lc 2 dt 2 pt 4 title 'north, smallest', \\\n"
    << "     '' using 1:11 with linespoints lc 3 pt 9 title 'up, largest', \\\n"
    << "     '' using 1:14 with linespoints lc 3 dt 2 pt 8 title 'up, smallest'";
  if (target_sd_m > 0)
    g << ", \\\n     " << FormatNumber(target_sd_m)
      << " with lines lc 0 dt 3 lw 2 title 'target'";
  g << "\n";
  return g.str();
}

}  // namespace boresight::io
