// The theta model's plots (see theta_model_plot.h).
#include "io/theta_model_plot.h"

#include <cmath>
#include <sstream>

#include "ba/calib/theta_coefficients.h"
#include "ba/model/units.h"
#include "io/gnuplot_runner.h"
#include "io/number_format.h"
#include "io/plot_util.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

const char* kAngle[3] = {"t1", "t2", "t3"};
constexpr int kBandSamples = 101;
constexpr int kHarmonicSamples = 181;

std::string N(double v) { return std::isfinite(v) ? FormatNumber(v) : "NaN"; }

// Index in [theta0; terms] of term `name` (-1 when the model has none).
int TermIndex(const ThetaModel& model, const std::string& name) {
  const std::vector<std::string> names = model.TermNames();
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return static_cast<int>(j + 1);
  return -1;
}

// Gradients of the drift part (theta0 + rate d) and of the harmonic part at u, per
// angle, over the coefficient vector.
Eigen::VectorXd DriftGradient(const ThetaModel& m, int n, int a, double days) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  g[a] = 1.0;
  const int rate = TermIndex(m, "rate_per_day");
  if (rate > 0) g[3 * rate + a] = days;
  return g;
}
Eigen::VectorXd HarmonicGradient(const ThetaModel& m, int n, int a, double u) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for (int k = 1; k <= m.harmonics; ++k) {
    g[3 * TermIndex(m, "cos" + std::to_string(k)) + a] = std::cos(k * u);
    g[3 * TermIndex(m, "sin" + std::to_string(k)) + a] = std::sin(k * u);
  }
  return g;
}

// The simulated truth's coefficients in the estimated model's order (zero where the
// truth has no such term); false without truth/theta_model.csv for the camera.
bool TrueCoefficients(const ImageSet& set, const ThetaModel& m,
                      const std::string& camera_id, Eigen::VectorXd* c) {
  if (!set.truth) return false;
  *c = Eigen::VectorXd::Zero(3 * (1 + m.TermCount()));
  bool any = false;
  for (const Truth::ThetaTermTruth& t : set.truth->theta_terms) {
    if (t.camera_id != camera_id) continue;
    const int j = t.term == "theta0" ? 0 : TermIndex(m, t.term);
    if (j < 0) continue;
    c->segment<3>(3 * j) = t.arcsec * kArcsecToRad;
    any = true;
  }
  return any;
}

std::string Span(const CalibrationData& data, double* days) {
  *days = 0.0;
  for (const OrbitPhase& p : data.phases) *days = std::max(*days, p.days);
  return FormatWith("%.4g", *days);
}

}  // namespace

std::string ThetaTimeStem(const std::string& id) {
  return "theta_time_" + FileNamePart(id);
}
std::string ThetaUStem(const std::string& id) { return "theta_u_" + FileNamePart(id); }

std::string ThetaPlotData(const CalibrationData& data, const CalibrateOptions& options,
                          const CalibrationRun& run, const CameraCalibration& cal) {
  const ThetaModel& m = options.ceres.theta_model;
  const ImageSet& set = *data.set;
  const Eigen::VectorXd c = ThetaCoefficients(cal);
  const int n = static_cast<int>(c.size());
  const Eigen::MatrixXd cov = cal.theta_model_covariance_rad2
                                  ? *cal.theta_model_covariance_rad2
                                  : Eigen::MatrixXd::Zero(n, n);
  double span = 0.0;
  Span(data, &span);
  std::ostringstream d;
  d << "# theta model " << ThetaModelName(m) << " of camera "
    << set.cameras[cal.camera].id << ", arcsec (days since the first exposure, u deg)\n";
  d << "# index 0: days, then per angle the drift part theta0 + rate d and its sd\n";
  for (int s = 0; s < kBandSamples; ++s) {
    const double days = span * s / (kBandSamples - 1);
    d << N(days);
    for (int a = 0; a < 3; ++a) {
      const Eigen::VectorXd g = DriftGradient(m, n, a, days);
      d << " " << N(g.dot(c) * kRadToArcsec) << " "
        << N(std::sqrt(std::max(0.0, g.dot(cov * g))) * kRadToArcsec);
    }
    d << "\n";
  }
  d << "\n\n# index 1: each exposure: days u_deg and the model's t1 t2 t3\n";
  for (size_t i = 0; i < set.images.size(); ++i) {
    if (set.images[i].camera != cal.camera) continue;
    const OrbitPhase& p = data.phases[i];
    const Eigen::Vector3d t =
        m.Evaluate(cal.theta_rad, cal.theta_terms_rad, p.days, p.u_rad);
    d << N(p.days) << " " << (p.has_u ? N(p.u_rad * kRadToDeg) : "NaN");
    for (int a = 0; a < 3; ++a) d << " " << N(t[a] * kRadToArcsec);
    d << "\n";
  }
  d << "\n\n# index 2: each pass alone (constant theta): days u_deg t1 t2 t3 sd1 sd2 "
       "sd3, "
       "then t - the model's drift part at its days (o1 o2 o3)\n";
  bool any = false;
  if (static_cast<size_t>(cal.camera) < run.pass_estimates.size())
    for (const PassEstimate& pass : run.pass_estimates[cal.camera]) {
      if (!pass.ok) continue;
      any = true;
      d << N(pass.days) << " " << (pass.has_u ? N(pass.u_rad * kRadToDeg) : "NaN");
      for (int a = 0; a < 3; ++a) d << " " << N(pass.theta_rad[a] * kRadToArcsec);
      for (int a = 0; a < 3; ++a)
        d << " "
          << (pass.covariance_rad2
                  ? N(std::sqrt(std::max(0.0, (*pass.covariance_rad2)(a, a))) *
                      kRadToArcsec)
                  : "0");
      for (int a = 0; a < 3; ++a)
        d << " "
          << N((pass.theta_rad[a] - DriftGradient(m, n, a, pass.days).dot(c)) *
               kRadToArcsec);
      d << "\n";
    }
  if (!any) d << "NaN NaN NaN NaN NaN NaN NaN NaN NaN NaN NaN\n";
  d << "\n\n# index 3: the harmonic part over u: u_deg, per angle the value and its sd\n";
  for (int s = 0; s < kHarmonicSamples; ++s) {
    const double u = 2.0 * M_PI * s / (kHarmonicSamples - 1);
    d << N(u * kRadToDeg);
    for (int a = 0; a < 3; ++a) {
      const Eigen::VectorXd g = HarmonicGradient(m, n, a, u);
      d << " " << N(g.dot(c) * kRadToArcsec) << " "
        << N(std::sqrt(std::max(0.0, g.dot(cov * g))) * kRadToArcsec);
    }
    d << "\n";
  }
  Eigen::VectorXd truth;
  if (TrueCoefficients(set, m, set.cameras[cal.camera].id, &truth)) {
    d << "\n\n# index 4: the true drift part: days t1 t2 t3\n";
    for (int s = 0; s < kBandSamples; ++s) {
      const double days = span * s / (kBandSamples - 1);
      d << N(days);
      for (int a = 0; a < 3; ++a)
        d << " " << N(DriftGradient(m, n, a, days).dot(truth) * kRadToArcsec);
      d << "\n";
    }
    d << "\n\n# index 5: the true harmonic part: u_deg t1 t2 t3\n";
    for (int s = 0; s < kHarmonicSamples; ++s) {
      const double u = 2.0 * M_PI * s / (kHarmonicSamples - 1);
      d << N(u * kRadToDeg);
      for (int a = 0; a < 3; ++a)
        d << " " << N(HarmonicGradient(m, n, a, u).dot(truth) * kRadToArcsec);
      d << "\n";
    }
  }
  return d.str();
}

namespace {

std::string Script(const CalibrationData& data, const CalibrateOptions& options,
                   const CameraCalibration& cal, bool over_u) {
  const ImageSet& set = *data.set;
  const ThetaModel& m = options.ceres.theta_model;
  const std::string id = set.cameras[cal.camera].id;
  const std::string stem = over_u ? ThetaUStem(id) : ThetaTimeStem(id);
  const std::string dat = "theta_" + FileNamePart(id) + ".dat";
  Eigen::VectorXd truth;
  const bool has_truth = TrueCoefficients(set, m, id, &truth);
  double span = 0.0;
  const std::string span_text = Span(data, &span);
  std::ostringstream g;
  g << "# gnuplot script: the boresight of camera " << GnuplotString(id)
    << (over_u ? " against the argument of latitude" : " over the campaign")
    << " (run: gnuplot " << stem << ".gp)\n"
    << "set terminal pngcairo size 1000,1050 noenhanced font 'sans,10'\n"
    << "set output '" << stem << ".png'\n"
    << "set multiplot layout 3,1 title "
    << GnuplotString("camera " + id + ", --theta_model=" + ThetaModelName(m) +
                     (over_u ? ": the orbit-periodic part against u"
                             : ": theta over " + span_text + " days") +
                     " (arcsec, 1-sigma)")
    << "\nset key outside right top vertical\nset grid\nset lmargin 12\nset rmargin 38\n";
  if (over_u)
    g << "set xrange [0:360]\nset xtics 45\n";
  else
    g << "set xrange [0:" << FormatWith("%.6g", std::max(span, 1e-6) * 1.02) << "]\n";
  for (int a = 0; a < 3; ++a) {
    const std::string axis = kAngle[a];
    if (a == 1) g << "unset key  # the top panel's key names every curve\n";
    g << "set ylabel '" << axis << " (arcsec)'\n";
    g << "set xlabel '"
      << (a == 2 ? (over_u ? "argument of latitude u (deg)"
                           : "days since the first exposure")
                 : "")
      << "'\n";
    if (cal.held[a]) {
      g << "set label 1 '" << axis << " held at 0' at graph 0.5,0.5 center\n"
        << "plot [0:1] [-1:1] NaN notitle\nunset label 1\n";
      continue;
    }
    if (!over_u) {
      const int b = 2 + 2 * a, s = 3 + 2 * a, e = 3 + a;
      g << "plot '" << dat << "' index 0 using 1:($" << b << "-$" << s << "):($" << b
        << "+$" << s << ") with filledcurves fc rgb '#c8dcf0' title '1-sigma band', \\\n"
        << "     '' index 0 using 1:" << b << " with lines lw 2 lc rgb '#1060c0' title "
        << "'theta0 + rate (t - t0)', \\\n"
        << "     '' index 1 using 1:" << e
        << " with points pt 7 ps 0.35 lc rgb '#606060' "
        << "title 'model at each exposure', \\\n"
        << "     '' index 2 using 1:" << e << ":" << e + 3
        << " with yerrorbars pt 7 ps 0.9 "
        << "lc rgb '#d02020' title 'each pass alone'";
      if (has_truth)
        g << ", \\\n     '' index 4 using 1:" << 2 + a
          << " with lines dt 2 lw 1.5 lc rgb "
          << "'black' title 'true drift part'";
      g << "\n";
    } else {
      const int h = 2 + 2 * a, s = 3 + 2 * a, o = 9 + a, e = 6 + a;
      g << "plot '" << dat << "' index 3 using 1:($" << h << "-$" << s << "):($" << h
        << "+$" << s << ") with filledcurves fc rgb '#c8dcf0' title '1-sigma band', \\\n"
        << "     '' index 3 using 1:" << h << " with lines lw 2 lc rgb '#1060c0' title "
        << "'fitted harmonics', \\\n"
        << "     '' index 2 using 2:" << o << ":" << e << " with yerrorbars pt 7 ps 0.9 "
        << "lc rgb '#d02020' title 'each pass less the drift part'";
      if (has_truth)
        g << ", \\\n     '' index 5 using 1:" << 2 + a
          << " with lines dt 2 lw 1.5 lc rgb "
          << "'black' title 'true harmonics'";
      g << "\n";
    }
  }
  g << "unset multiplot\n";
  return g.str();
}

}  // namespace

std::string ThetaTimeScript(const CalibrationData& data, const CalibrateOptions& options,
                            const CameraCalibration& cal) {
  return Script(data, options, cal, false);
}

std::string ThetaUScript(const CalibrationData& data, const CalibrateOptions& options,
                         const CameraCalibration& cal) {
  return Script(data, options, cal, true);
}

bool WriteThetaModelPlots(const std::string& dir, const CalibrationData& data,
                          const CalibrateOptions& options, const CalibrationRun& run,
                          bool run_gnuplot, std::vector<std::string>* files,
                          std::vector<std::string>* report_lines, std::string* error) {
  const ThetaModel& m = options.ceres.theta_model;
  if (m.IsConstant() || run.results.empty()) return true;
  for (const CameraCalibration& cal : run.results.front().cameras) {
    const std::string id = data.set->cameras[cal.camera].id;
    const std::string dat = "theta_" + FileNamePart(id) + ".dat";
    std::vector<std::pair<std::string, std::string>> scripts = {
        {ThetaTimeStem(id), ThetaTimeScript(data, options, cal)}};
    if (m.harmonics > 0)
      scripts.push_back({ThetaUStem(id), ThetaUScript(data, options, cal)});
    if (!WriteTextFile(dir + "/" + dat, ThetaPlotData(data, options, run, cal), error))
      return false;
    files->push_back(dat);
    std::string line = "- " + id + ": ";
    for (size_t k = 0; k < scripts.size(); ++k) {
      const auto& [stem, text] = scripts[k];
      if (!WriteTextFile(dir + "/" + stem + ".gp", text, error)) return false;
      files->push_back(stem + ".gp");
      const bool drawn = run_gnuplot && RunGnuplot(dir, stem + ".gp");
      if (drawn) files->push_back(stem + ".png");
      line +=
          (k > 0 ? "; " : "") + std::string("`") + stem +
          (drawn ? ".png`" : ".gp` (not drawn: no gnuplot)") +
          (k == 0 ? " theta over the campaign" : " the orbit-periodic part against u");
    }
    report_lines->push_back(line);
  }
  return true;
}

}  // namespace boresight::io
