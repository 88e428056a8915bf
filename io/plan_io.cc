// Plan's object files (see plan_io.h).
#include "io/plan_io.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/csv_writer.h"
#include "io/gnuplot_runner.h"
#include "io/number_format.h"

namespace boresight::io {

namespace {

std::optional<double> Finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

// Per axis, the smallest (sign +1) or largest (-1) finite value over the bounded objects.
Eigen::Vector3d Extreme(const std::vector<PlannedObject>& objects, bool enu,
                        bool smallest) {
  Eigen::Vector3d out = Eigen::Vector3d::Constant(NAN);
  for (const PlannedObject& o : objects) {
    if (o.draws == 0) continue;
    const Eigen::Vector3d& v = enu ? o.sd_enu_m : o.sd_xyz_m;
    for (int i = 0; i < 3; ++i)
      if (std::isfinite(v[i]) &&
          (!std::isfinite(out[i]) || (smallest ? v[i] < out[i] : v[i] > out[i])))
        out[i] = v[i];
  }
  return out;
}

std::string DatNumber(double v) { return std::isfinite(v) ? FormatNumber(v) : "?"; }

}  // namespace

Eigen::Vector3d PlanObjectLine::XyzMin() const { return Extreme(objects, false, true); }
Eigen::Vector3d PlanObjectLine::XyzMax() const { return Extreme(objects, false, false); }
Eigen::Vector3d PlanObjectLine::EnuMin() const { return Extreme(objects, true, true); }
Eigen::Vector3d PlanObjectLine::EnuMax() const { return Extreme(objects, true, false); }
int PlanObjectLine::Bounded() const {
  return static_cast<int>(
      std::count_if(objects.begin(), objects.end(),
                    [](const PlannedObject& o) { return o.draws > 0; }));
}

std::string PlanObjectsCsv(const std::vector<PlanObjectLine>& lines) {
  CsvWriter out("objects_bound.csv",
                {"value", "object", "method", "n_images", "draws", "sd_x_m", "sd_y_m",
                 "sd_z_m", "sd_e_m", "sd_n_m", "sd_u_m"});
  for (const PlanObjectLine& line : lines)
    for (const PlannedObject& o : line.objects) {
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
       "('?' = none)\n";
  for (size_t k = 0; k < lines.size(); ++k) {
    std::string value = lines[k].value.empty() ? "base" : lines[k].value;
    std::replace(value.begin(), value.end(), ' ', '_');
    const Eigen::Vector3d lo = lines[k].XyzMin(), hi = lines[k].XyzMax(),
                          enu = lines[k].EnuMax();
    d << k + 1 << " " << value;
    for (int i = 0; i < 3; ++i) d << " " << DatNumber(lo[i]) << " " << DatNumber(hi[i]);
    for (int i = 0; i < 3; ++i) d << " " << DatNumber(enu[i]);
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
    << "set xlabel " << quoted(xlabel) << "\nset ylabel 'Cramer-Rao bound of sd, m'\n"
    << "set yrange [0:*]\nset offsets 0.3, 0.3, 0, 0\n"
    << "plot 'object_sd.dat' using 1:4:xtic(2) with linespoints lc 1 pt 7 title 'X, "
       "largest', "
       "\\\n"
    << "     '' using 1:3 with linespoints lc 1 dt 2 pt 6 title 'X, smallest', \\\n"
    << "     '' using 1:6 with linespoints lc 2 pt 5 title 'Y, largest', \\\n"
    << "     '' using 1:5 with linespoints lc 2 dt 2 pt 4 title 'Y, smallest', \\\n"
    << "     '' using 1:8 with linespoints lc 3 pt 9 title 'Z, largest', \\\n"
    << "     '' using 1:7 with linespoints lc 3 dt 2 pt 8 title 'Z, smallest'";
  if (target_sd_m > 0)
    g << ", \\\n     " << FormatNumber(target_sd_m)
      << " with lines lc 0 dt 3 lw 2 title 'target'";
  g << "\n";
  return g.str();
}

}  // namespace boresight::io
