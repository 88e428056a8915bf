// Distortion-field and residual plots of calibrate (see interior_plot.h). Numbers in the
// .dat files are written whole (shortest round trip); titles round them for reading.
#include "io/interior_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "ba/calib/problem_terms.h"
#include "io/gnuplot_runner.h"
#include "io/number_format.h"
#include "io/plot_util.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

std::string N(double v) { return std::isfinite(v) ? FormatNumber(v) : "?"; }

// Text in a .dat comment line: a control character (a newline in a quoted CSV id) as
// '?', so that the comment cannot end early and become data.
std::string InComment(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

std::string F(const char* fmt, double v) { return FormatWith(fmt, v); }

// A gnuplot string of two lines ('a'."\n".'b': single quotes keep the text inert).
std::string TwoLines(const std::string& a, const std::string& b) {
  return GnuplotString(a) + ".\"\\n\"." + GnuplotString(b);
}

// The margin around the frame (px): room for arrows that reach past its edges.
double Margin(int cols, int rows) { return std::round(0.07 * std::max(cols, rows)); }

// The axes of a frame of cols x rows pixels: equal scale, row increasing downwards, the
// frame's outer pixel edges with a margin.
void FrameAxes(int cols, int rows, std::ostringstream& g) {
  const double margin = Margin(cols, rows);
  g << "set size ratio -1\n"
    << "set xrange [" << N(-0.5 - margin) << ":" << N(cols - 0.5 + margin) << "]\n"
    << "set yrange [" << N(rows - 0.5 + margin) << ":" << N(-0.5 - margin)
    << "]  # reversed: row 0 at the top, as images are viewed\n"
    << "set xlabel 'column, px'\nset ylabel 'row, px (downwards)'\n";
}

// A scale bar just above the plot's top border at the frame's left edge, outside the
// plot so that no arrow runs over it: an arrow of `length_px` (a 1-2-5 number near the
// largest arrow) drawn at `magnification`, labelled with its length in pixels.
void ScaleBar(int cols, int rows, double length_px, double magnification,
              std::ostringstream& g) {
  const double pad = 0.01 * std::max(cols, rows);  // between the arrow and its label
  const double drawn = magnification * length_px;
  g << "set arrow 1 from first -0.5, graph 1.025 rto first " << N(drawn)
    << ", first 0 head filled size screen 0.006,25 lw 2 lc rgb 'black' front\n"
    << "set label 1 "
    << GnuplotString("scale: " + N(length_px) + " px (x" + N(magnification) + ")")
    << " at first " << N(-0.5 + drawn + pad) << ", graph 1.025 left front\n";
}

// The frame's outline through its outer pixel edges, as a gnuplot data block.
void FrameOutline(int cols, int rows, std::ostringstream& d) {
  const double c = cols - 0.5, r = rows - 0.5;
  d << "-0.5 -0.5\n"
    << N(c) << " -0.5\n"
    << N(c) << " " << N(r) << "\n-0.5 " << N(r) << "\n-0.5 -0.5\n";
}

const CalibrationResult* PlottedResult(const CalibrationRun& run) {
  for (const CalibrationResult& r : run.results)
    if (r.solver == "ceres") return &r;
  return run.results.empty() ? nullptr : &run.results.front();
}

// Below a milli-pixel a displacement or residual is the rounding of a model without one
// (a camera with no distortion, a noise-free set), not something to magnify into view.
constexpr double kNegligiblePx = 1e-3;

constexpr char kArrow[] = "with vectors head filled size screen 0.004,25 lw 1.2";

}  // namespace

DistortionField DistortionFieldOf(const Camera& camera,
                                  const CameraCalibration& calibration,
                                  const std::string& solver, int grid_cols) {
  DistortionField f;
  f.camera_id = camera.id;
  f.solver = solver;
  f.cols = camera.cols;
  f.rows = camera.rows;
  f.interior = calibration.interior.value_or(InteriorOf(camera));
  f.focal_m = calibration.focal_m > 0.0 ? calibration.focal_m : camera.focal_m;
  f.pixel_m = camera.pixel_m;
  const int nc = std::max(2, grid_cols);
  const int nr = std::max(
      2, static_cast<int>(std::lround((nc - 1) * static_cast<double>(camera.rows) /
                                      std::max(1, camera.cols))) +
             1);
  const double f_px = f.focal_m / f.pixel_m;
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c) {
      const Eigen::Vector2d p(-0.5 + static_cast<double>(camera.cols) * c / (nc - 1),
                              -0.5 + static_cast<double>(camera.rows) * r / (nr - 1));
      // Normalised undistorted coordinates of the direction whose pinhole pixel is p;
      // the distorted pixel is c + f_px xd, so the displacement is f_px (xd - x).
      const Eigen::Vector2d x((p.x() - f.interior.cx_px) / f_px,
                              (p.y() - f.interior.cy_px) / f_px);
      const Eigen::Vector2d d = f_px * f.interior.distortion.Displacement(x);
      f.pinhole_px.push_back(p);
      f.displacement_px.push_back(d);
      f.max_displacement_px = std::max(f.max_displacement_px, d.norm());
    }
  const double spacing = std::min(static_cast<double>(camera.cols) / (nc - 1),
                                  static_cast<double>(camera.rows) / (nr - 1));
  if (f.max_displacement_px >= kNegligiblePx && spacing > 0.0)
    f.magnification = Nice125Below(spacing / f.max_displacement_px);
  return f;
}

ResidualField ResidualFieldOf(const CalibrationData& data, int camera,
                              const CalibrationResult& result) {
  const Camera& cam = data.set->cameras[camera];
  ResidualField f;
  f.camera_id = cam.id;
  f.solver = result.solver;
  f.cols = cam.cols;
  f.rows = cam.rows;
  std::map<int, const ObservationResidual*> after;
  for (const ObservationResidual& r : result.residuals) after[r.observation] = &r;
  double sum_before = 0.0, sum_after = 0.0;
  if (camera < static_cast<int>(data.sightings_of_camera.size()))
    for (int k : data.sightings_of_camera[camera]) {
      const Sighting& s = data.sightings[k];
      ResidualArrow a;
      a.observation = s.observation;
      a.measured_px = Eigen::Vector2d(s.col_px, s.row_px);
      ObservationResidual r;
      if (PixelResidual(data, s, Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero(), s.point_m, &r))
        a.before_px = Eigen::Vector2d(r.res_col_px, r.res_row_px);
      const auto it = after.find(s.observation);
      if (it != after.end()) {
        a.after_px = Eigen::Vector2d(it->second->res_col_px, it->second->res_row_px);
        a.outlier = it->second->outlier;
      }
      if (!a.outlier) {
        if (a.before_px) {
          ++f.n_before;
          sum_before += a.before_px->squaredNorm();
          f.largest_before_px = std::max(f.largest_before_px, a.before_px->norm());
        }
        if (a.after_px) {
          ++f.n_after;
          sum_after += a.after_px->squaredNorm();
          f.largest_after_px = std::max(f.largest_after_px, a.after_px->norm());
        }
      }
      f.arrows.push_back(a);
    }
  if (f.n_before > 0) f.rms_before_px = std::sqrt(sum_before / f.n_before);
  if (f.n_after > 0) f.rms_after_px = std::sqrt(sum_after / f.n_after);
  const double reach = 0.08 * std::max(cam.cols, cam.rows);
  const double largest = std::max(f.largest_before_px, f.largest_after_px);
  if (largest >= kNegligiblePx && std::isfinite(largest))
    f.magnification = Nice125Below(reach / largest);
  if (f.largest_after_px >= kNegligiblePx && std::isfinite(f.largest_after_px)) {
    const double zoom = Nice125Below(reach / f.largest_after_px);
    if (zoom >= 5.0 * f.magnification) f.after_magnification = zoom;
  }
  return f;
}

std::string DistortionStem(const std::string& camera_id) {
  return "distortion_" + FileNamePart(camera_id);
}
std::string ResidualStem(const std::string& camera_id) {
  return "residuals_" + FileNamePart(camera_id);
}

std::string DistortionData(const DistortionField& f) {
  const BrownConrady& k = f.interior.distortion;
  std::ostringstream d;
  d << "# Lens distortion of camera " << InComment(f.camera_id) << " (" << f.solver
    << "): distorted pixel - pinhole pixel of the same direction, px\n"
    << "# cx_px " << N(f.interior.cx_px) << " cy_px " << N(f.interior.cy_px)
    << " focal_m " << N(f.focal_m) << " pixel_m " << N(f.pixel_m) << " k1 " << N(k.k1)
    << " k2 " << N(k.k2) << " k3 " << N(k.k3) << " p1 " << N(k.p1) << " p2 " << N(k.p2)
    << "\n"
    << "# sensor " << f.cols << " x " << f.rows << " px; magnification "
    << N(f.magnification) << "; largest displacement " << N(f.max_displacement_px)
    << " px\n"
    << "# index 0, per grid point: col_px row_px dcol_px drow_px norm_px\n";
  for (size_t i = 0; i < f.pinhole_px.size(); ++i)
    d << N(f.pinhole_px[i].x()) << " " << N(f.pinhole_px[i].y()) << " "
      << N(f.displacement_px[i].x()) << " " << N(f.displacement_px[i].y()) << " "
      << N(f.displacement_px[i].norm()) << "\n";
  d << "\n\n# index 1: the principal point cx_px cy_px\n"
    << N(f.interior.cx_px) << " " << N(f.interior.cy_px) << "\n"
    << "\n\n# index 2: the frame's outline (outer pixel edges) col_px row_px\n";
  FrameOutline(f.cols, f.rows, d);
  return d.str();
}

std::string DistortionScript(const DistortionField& f) {
  const std::string stem = DistortionStem(f.camera_id);
  const std::string m = N(f.magnification);
  const BrownConrady& k = f.interior.distortion;
  std::ostringstream g;
  g << "# gnuplot script: the calibrated lens distortion of camera "
    << GnuplotString(f.camera_id) << " over its frame (run: gnuplot " << stem << ".gp)\n"
    << "set terminal pngcairo size 1150,860 noenhanced font 'sans,10'\n"
    << "set output '" << stem << ".png'\n"
    << "set title "
    << TwoLines("camera " + f.camera_id + " (" + f.solver +
                    "): lens distortion, distorted - pinhole pixel, arrows magnified x" +
                    m + "; largest " + F("%.3g", f.max_displacement_px) + " px" +
                    (f.max_displacement_px < kNegligiblePx ? " (none to show)" : ""),
                "cx " + F("%.2f", f.interior.cx_px) + " px, cy " +
                    F("%.2f", f.interior.cy_px) + " px, f " + F("%.6g", f.focal_m * 1e3) +
                    " mm, k1 " + F("%.4g", k.k1) + ", k2 " + F("%.4g", k.k2) + ", k3 " +
                    F("%.4g", k.k3) + ", p1 " + F("%.3g", k.p1) + ", p2 " +
                    F("%.3g", k.p2))
    << " offset 0,1.5  # a line for the scale bar under it\n"
    << "set key outside right top vertical\nset tmargin 6\n";
  FrameAxes(f.cols, f.rows, g);
  if (f.max_displacement_px >= kNegligiblePx)
    ScaleBar(f.cols, f.rows, Nice125Below(f.max_displacement_px), f.magnification, g);
  g << "plot '" << stem << ".dat' index 2 using 1:2 with lines lw 1.5 lc rgb 'black' "
    << "title 'frame (outer pixel edges)', \\\n"
    << "     '' index 0 using 1:2:(" << m << "*$3):(" << m << "*$4) " << kArrow
    << " lc rgb '#1060c0' title 'distortion x" << m << "', \\\n"
    << "     '' index 0 using 1:2 with points pt 7 ps 0.4 lc rgb 'black' "
    << "title 'grid point (pinhole pixel)', \\\n"
    << "     '' index 1 using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '#d02020' "
    << "title 'principal point'\n";
  return g.str();
}

std::string ResidualData(const ResidualField& f) {
  std::ostringstream d;
  d << "# Control-point residuals of camera " << InComment(f.camera_id)
    << " (predicted - measured, px) at the measured pixels: before calibration (model "
       "camera) and after ("
    << f.solver << ")\n"
    << "# sensor " << f.cols << " x " << f.rows << " px; magnification "
    << N(f.magnification) << "; RMS |residual| before " << N(f.rms_before_px) << " px (n "
    << f.n_before << "), after " << N(f.rms_after_px) << " px (n " << f.n_after
    << "), outliers excluded\n"
    << "# observation col_px row_px before_dcol_px before_drow_px after_dcol_px "
       "after_drow_px outlier\n";
  for (const ResidualArrow& a : f.arrows) {
    d << a.observation + 1 << " " << N(a.measured_px.x()) << " " << N(a.measured_px.y());
    for (const std::optional<Eigen::Vector2d>& v : {a.before_px, a.after_px})
      d << " " << (v ? N(v->x()) : "?") << " " << (v ? N(v->y()) : "?");
    d << " " << (a.outlier ? 1 : 0) << "\n";
  }
  d << "\n\n# index 1: the frame's outline (outer pixel edges) col_px row_px\n";
  FrameOutline(f.cols, f.rows, d);
  return d.str();
}

std::string ResidualScript(const ResidualField& f) {
  const std::string stem = ResidualStem(f.camera_id);
  const std::string m = N(f.magnification);
  const bool zoom = f.after_magnification > 0.0;
  const bool outliers = std::any_of(f.arrows.begin(), f.arrows.end(),
                                    [](const ResidualArrow& a) { return a.outlier; });
  std::ostringstream g;
  g << "# gnuplot script: the control-point residuals of camera "
    << GnuplotString(f.camera_id) << " before and after calibration (run: gnuplot "
    << stem << ".gp)\n"
    << "set terminal pngcairo size " << (zoom ? "2100,800" : "1500,800")
    << " noenhanced font 'sans,10'\n"
    << "set output '" << stem << ".png'\n"
    << "set datafile missing '?'\nset key below\n"
    << "set tmargin 6\nset bmargin 9  # the same in every panel: frames of one size\n";
  FrameAxes(f.cols, f.rows, g);
  g << "set multiplot layout 1," << (zoom ? 3 : 2) << " title "
    << GnuplotString("camera " + f.camera_id +
                     ": control-point residuals (predicted - measured) at the measured "
                     "pixels, arrows magnified x" +
                     m +
                     (zoom ? " in the first two panels (one scale, to compare them), x" +
                                 N(f.after_magnification) + " in the third"
                           : " in both panels"))
    << "\n";
  // One panel: the residual columns (4:5 before, 6:7 after) at magnification `mag`.
  // `title`: a gnuplot string expression.
  const auto panel = [&](const std::string& title, int col, double mag, double largest,
                         bool rejected) {
    // Written through a stream: GCC 12 warns (-Wrestrict, falsely) on "$" + to_string.
    std::ostringstream c, r;
    c << '$' << col;
    r << '$' << col + 1;
    const std::string k = N(mag), dc = c.str(), dr = r.str();
    g << "set title " << title << " offset 0,1.5  # a line for the scale bar under it\n";
    if (largest >= kNegligiblePx) ScaleBar(f.cols, f.rows, Nice125Below(largest), mag, g);
    g << "plot '" << stem << ".dat' index 1 using 1:2 with lines lw 1.5 lc rgb 'black' "
      << "title 'frame', \\\n"
      << "     '' index 0 using 2:3:($8 > 0.5 ? NaN : " << k << "*" << dc << "):(" << k
      << "*" << dr << ") " << kArrow << " lc rgb '#1060c0' title 'residual x" << k << "'";
    if (outliers && rejected)
      g << ", \\\n     '' index 0 using 2:3:($8 > 0.5 ? " << k << "*" << dc << " : NaN):("
        << k << "*" << dr << ") " << kArrow << " lc rgb '#d02020' title 'rejected by "
        << f.solver << " (not in the RMS) x" << k << "'";
    g << "\n";
  };
  const std::string after = "after calibration (" + f.solver + "): RMS " +
                            F("%.3g", f.rms_after_px) + " px, n " +
                            std::to_string(f.n_after);
  const double common = std::max(f.largest_before_px, f.largest_after_px);
  panel(
      GnuplotString("before calibration (model camera: theta 0, model focal length, "
                    "camera.csv interior): RMS " +
                    F("%.3g", f.rms_before_px) + " px, n " + std::to_string(f.n_before)),
      4, f.magnification, common, true);
  panel(GnuplotString(after), 6, f.magnification, common, true);
  if (zoom)
    panel(TwoLines(after, "magnified x" + N(f.after_magnification) +
                              ", not the scale of the other two" +
                              (outliers ? " (rejected ones not drawn)" : "")),
          6, f.after_magnification, f.largest_after_px, false);
  g << "unset multiplot\n";
  return g.str();
}

std::vector<InteriorPlots> InteriorPlotsOf(const CalibrationData& data,
                                           const CalibrationRun& run) {
  std::vector<InteriorPlots> out;
  const CalibrationResult* result = PlottedResult(run);
  if (result == nullptr) return out;
  for (const CameraCalibration& cal : result->cameras) {
    const Camera& camera = data.set->cameras[cal.camera];
    if (!camera.HasInterior()) continue;
    InteriorPlots p;
    p.camera = cal.camera;
    p.distortion = DistortionFieldOf(camera, cal, result->solver);
    p.residuals = ResidualFieldOf(data, cal.camera, *result);
    out.push_back(std::move(p));
  }
  return out;
}

bool WriteInteriorPlots(const std::string& dir, const std::vector<InteriorPlots>& plots,
                        int n_cameras, bool run_gnuplot, InteriorPlotOutput* out,
                        std::string* error) {
  out->report_lines.assign(std::max(0, n_cameras), std::string());
  out->files.clear();
  for (const InteriorPlots& p : plots) {
    const std::string ds = DistortionStem(p.distortion.camera_id);
    const std::string rs = ResidualStem(p.residuals.camera_id);
    const std::pair<std::string, std::string> files[] = {
        {ds + ".dat", DistortionData(p.distortion)},
        {ds + ".gp", DistortionScript(p.distortion)},
        {rs + ".dat", ResidualData(p.residuals)},
        {rs + ".gp", ResidualScript(p.residuals)}};
    for (const auto& [name, content] : files) {
      if (!WriteTextFile(dir + "/" + name, content, error)) return false;
      out->files.push_back(name);
    }
    const std::string distortion =
        "the calibrated distortion field (arrows x" + N(p.distortion.magnification) + ")";
    const std::string residuals =
        "the control-point residuals before and after calibration (arrows x" +
        N(p.residuals.magnification) +
        (p.residuals.after_magnification > 0.0
             ? "; after alone x" + N(p.residuals.after_magnification)
             : std::string()) +
        ")";
    std::string line;
    if (!run_gnuplot) {
      line = "Plots (gnuplot was not found: data and scripts only; `gnuplot " + ds +
             ".gp` draws `" + ds + ".png`): `" + ds + ".dat`/`.gp`, " + distortion +
             "; `" + rs + ".dat`/`.gp`, " + residuals + ".";
    } else {
      const auto drawn = [&dir, out](const std::string& stem) {
        if (!RunGnuplot(dir, stem + ".gp"))
          return "`" + stem + ".gp` (gnuplot failed on it)";
        out->files.push_back(stem + ".png");
        return "`" + stem + ".png`";
      };
      const std::string d_png = drawn(ds), r_png = drawn(rs);
      line =
          "Plots: " + d_png + ", " + distortion + "; " + r_png + ", " + residuals + ".";
    }
    if (p.camera >= 0 && p.camera < n_cameras) out->report_lines[p.camera] = line;
  }
  return true;
}

}  // namespace boresight::io
