// Solvers as categories (no line joins them: they are different estimators of one
// quantity); numbers through FormatNumber so the files are byte-identical run to run.
#include "io/calibration_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ba/model/units.h"
#include "io/gnuplot_runner.h"
#include "io/number_format.h"
#include "io/plot_util.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

const CameraCalibration* CameraOf(const CalibrationResult& r, int camera) {
  for (const CameraCalibration& c : r.cameras)
    if (c.camera == camera) return &c;
  return nullptr;
}

const Truth::CameraTruth* TruthOf(const ImageSet& set, int camera) {
  if (!set.truth) return nullptr;
  for (const Truth::CameraTruth& t : set.truth->cameras)
    if (set.CameraIndex(t.camera_id) == camera) return &t;
  return nullptr;
}

}  // namespace

std::string AnglesStem(const std::string& camera_id) {
  return "angles_" + FileNamePart(camera_id);
}

std::string AnglesData(const ImageSet& set, const CalibrationRun& run, int camera) {
  std::ostringstream d;
  int index = 0;
  for (const CalibrationResult& r : run.results) {
    const CameraCalibration* c = CameraOf(r, camera);
    if (c == nullptr) continue;
    if (index == 0)
      d << "# camera " << set.cameras[camera].id
        << ": per solver index solver t1 sd1 t2 sd2 t3 sd3, arcsec "
           "('?' = held or no sd)\n";
    d << ++index << " " << r.solver;
    for (int i = 0; i < 3; ++i) {
      if (c->held[i]) {
        d << " ? ?";
        continue;
      }
      d << " " << FormatNumber(c->theta_rad[i] * kRadToArcsec);
      if (c->covariance_rad2)
        d << " "
          << FormatNumber(std::sqrt(std::max(0.0, (*c->covariance_rad2)(i, i))) *
                          kRadToArcsec);
      else
        d << " ?";
    }
    d << "\n";
  }
  return d.str();
}

std::string AnglesScript(const std::string& camera_id, const CalibrationRun& run,
                         const Eigen::Vector3d* truth_arcsec) {
  const std::string stem = AnglesStem(camera_id);
  // With a theta model the ceres point is theta0, theta at the first exposure.
  std::string model;
  for (const CalibrationResult& r : run.results)
    if (!r.theta_model.IsConstant())
      model = " (" + r.solver +
              ": theta0 of --theta_model=" + ThetaModelName(r.theta_model) +
              ", at the first exposure)";
  std::ostringstream g;
  g << "# gnuplot script: each solver's boresight angles of camera "
    << GnuplotString(camera_id) << " (run: gnuplot " << stem << ".gp)\n"
    << "set terminal pngcairo size 1200,450 noenhanced font 'sans,10'\n"
    << "set output '" << stem << ".png'\n"
    << "set datafile missing '?'\nset grid ytics\nset key off\n"
    << "set xrange [0.5:" << run.results.size() + 0.5 << "]\nset offsets 0, 0, 0.1, 0.1\n"
    << "set ylabel 'arcsec'\n"
    << "set multiplot layout 1,3 title "
    << GnuplotString("camera " + camera_id + ": boresight angles by solver" + model +
                     ", +-1 sd where the solver gives one" +
                     (truth_arcsec ? "; dashed: the truth (truth/)" : ""))
    << "\n";
  for (int i = 0; i < 3; ++i) {
    const int col = 3 + 2 * i;
    g << "set title 't" << i + 1 << "'\n";
    g << "plot '" << stem << ".dat' using 1:" << col << ":" << col + 1
      << ":xtic(2) with yerrorbars pt 7 ps 1.2 lc rgb '#1060c0', \\\n"
      << "     '' using 1:" << col << " with points pt 7 ps 1.2 lc rgb '#1060c0'";
    // The truth as a constant function: the autoscaled range then holds it too.
    if (truth_arcsec)
      g << ", \\\n     " << FormatNumber((*truth_arcsec)[i])
        << " with lines dt 2 lw 2 lc rgb '#d02020'";
    g << "\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

bool WriteAnglesPlots(const std::string& dir, const ImageSet& set,
                      const CalibrationRun& run, bool run_gnuplot,
                      std::vector<std::string>* files, std::string* report_line,
                      std::string* error) {
  report_line->clear();
  std::string names;
  for (size_t cam = 0; cam < set.cameras.size(); ++cam) {
    const int c = static_cast<int>(cam);
    const std::string data = AnglesData(set, run, c);
    if (data.empty()) continue;
    const std::string stem = AnglesStem(set.cameras[cam].id);
    Eigen::Vector3d truth;
    const Truth::CameraTruth* t = TruthOf(set, c);
    if (t) truth = Eigen::Vector3d(t->t1_arcsec, t->t2_arcsec, t->t3_arcsec);
    if (!WriteTextFile(dir + "/" + stem + ".dat", data, error) ||
        !WriteTextFile(dir + "/" + stem + ".gp",
                       AnglesScript(set.cameras[cam].id, run, t ? &truth : nullptr),
                       error))
      return false;
    files->push_back(stem + ".dat");
    files->push_back(stem + ".gp");
    const std::string name = DrawnPlotName(dir, stem, run_gnuplot, files);
    names += (names.empty() ? "" : ", ") + name;
  }
  if (!names.empty())
    *report_line =
        "Each solver's angles with their sd" +
        std::string(set.truth ? " and the truth" : "") + ": " + names +
        (run_gnuplot ? "" : " (gnuplot was not found: data and scripts only)") + ".";
  return true;
}

}  // namespace boresight::io
