// The frame in pixel coordinates with row 0 at the top, as images are viewed; numbers in
// the scripts through FormatNumber, so that the files are byte-identical run after run.
#include "io/residual_vector_plot.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "io/gnuplot_runner.h"
#include "io/number_format.h"
#include "io/plot_util.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

std::string N(double v) { return FormatNumber(v); }

constexpr char kArrow[] = "with vectors head filled size screen 0.004,25 lw 1.2";

}  // namespace

std::string ResidualVectorStem(const std::string& camera_id) {
  return "residual_vectors_" + FileNamePart(camera_id);
}

std::vector<ResidualVectorPlot> ResidualVectorPlotsOf(const ImageSet& set,
                                                      const CalibrationResult& result) {
  // Per camera, per image: the residuals in observation order.
  std::map<int, std::map<int, std::vector<const ObservationResidual*>>> by_camera;
  for (const ObservationResidual& r : result.residuals) {
    const Observation& o = set.observations[r.observation];
    by_camera[set.images[o.image].camera][o.image].push_back(&r);
  }
  std::vector<ResidualVectorPlot> plots;
  for (const auto& [camera, by_image] : by_camera) {
    const Camera& cam = set.cameras[camera];
    ResidualVectorPlot p;
    p.camera = camera;
    p.camera_id = cam.id;
    p.solver = result.solver;
    p.cols = cam.cols;
    p.rows = cam.rows;
    for (const auto& [image, residuals] : by_image) {
      p.images.push_back(image);
      double sum = 0.0;
      int used = 0;
      for (const ObservationResidual* r : residuals) {
        if (r->outlier) continue;
        const double norm = std::hypot(r->res_col_px, r->res_row_px);
        p.largest_px = std::max(p.largest_px, norm);
        sum += norm * norm;
        ++used;
      }
      p.used.push_back(used);
      p.rms_px.push_back(used > 0 ? std::sqrt(sum / used) : 0.0);
    }
    const double longest = 0.15 * std::max(cam.cols, cam.rows);
    p.magnification =
        p.largest_px > 0.0 ? std::max(1.0, Nice125Below(longest / p.largest_px)) : 1.0;
    std::ostringstream d;
    d << "# camera " << cam.id << ", solver " << result.solver
      << ": per image (one index each, in the order of the plot's panels) the control "
         "residuals, columns: col_px row_px res_col_px res_row_px outlier (0/1); the "
         "last index is the frame's outline\n";
    for (const auto& [image, residuals] : by_image) {
      d << "# image " << set.images[image].id << "\n";
      for (const ObservationResidual* r : residuals) {
        const Observation& o = set.observations[r->observation];
        d << N(o.col_px) << " " << N(o.row_px) << " " << N(r->res_col_px) << " "
          << N(r->res_row_px) << " " << (r->outlier ? 1 : 0) << "\n";
      }
      d << "\n\n";
    }
    const double c = cam.cols - 0.5, rr = cam.rows - 0.5;
    d << "# frame\n-0.5 -0.5\n"
      << N(c) << " -0.5\n"
      << N(c) << " " << N(rr) << "\n-0.5 " << N(rr) << "\n-0.5 -0.5\n";
    p.data = d.str();
    plots.push_back(p);
  }
  return plots;
}

std::string ResidualVectorScript(const ImageSet& set, const ResidualVectorPlot& p) {
  const std::string stem = ResidualVectorStem(p.camera_id);
  const std::string k = N(p.magnification);
  const int n = static_cast<int>(p.images.size());
  const bool panels = n <= kMaxPanels;
  const int layout_cols = panels ? static_cast<int>(std::ceil(std::sqrt(n))) : 1;
  const int layout_rows = panels ? (n + layout_cols - 1) / layout_cols : 1;
  const double margin = 0.03 * std::max(p.cols, p.rows);
  // Panels 420 px wide, as tall as the frame's shape needs (and room for the labels);
  // the canvas at least as wide as the two title lines.
  const int panel_height =
      110 + static_cast<int>(std::lround(330.0 * p.rows / std::max(1, p.cols)));
  const int width = std::max(420 * layout_cols + 80, 760);
  std::ostringstream g;
  g << "# gnuplot script: the control residuals of camera " << GnuplotString(p.camera_id)
    << " per image (run: gnuplot " << stem << ".gp)\n"
    << "set terminal pngcairo size " << width << "," << panel_height * layout_rows + 120
    << " noenhanced font 'sans,9'\n"
    << "set output '" << stem << ".png'\n"
    << "set size ratio -1\nset key off\n"
    << "set xrange [" << N(-0.5 - margin) << ":" << N(p.cols - 0.5 + margin) << "]\n"
    << "set yrange [" << N(p.rows - 0.5 + margin) << ":" << N(-0.5 - margin)
    << "]  # reversed: row 0 at the top\n"
    << "set xlabel 'column, px'\nset ylabel 'row, px'\n"
    << "set multiplot layout " << layout_rows << "," << layout_cols << " title "
    << GnuplotString("camera " + p.camera_id + ", " + p.solver +
                     ": control residuals after calibration, arrows x" + k)
    << ".\"\\n\"."
    << GnuplotString("(predicted - measured at the measured pixels; largest " +
                     FormatWith("%.3g", p.largest_px) + " px; blue used, red rejected)")
    << "\n";
  const int frame = n;  // the outline's index
  auto plot = [&](const std::string& title, const std::string& index,
                  const char* colour) {
    g << "set title " << GnuplotString(title) << "\n"
      << "plot '" << stem << ".dat' index " << frame
      << " using 1:2 with lines lw 1.2 lc rgb 'black', \\\n"
      << "     '' index " << index << " using 1:2:($5 > 0.5 ? NaN : " << k << "*$3):("
      << k << "*$4) " << kArrow << " lc rgb '" << colour << "', \\\n"
      << "     '' index " << index << " using 1:2:($5 > 0.5 ? " << k << "*$3 : NaN):("
      << k << "*$4) " << kArrow << " lc rgb '#d02020'\n";
  };
  if (panels) {
    for (int i = 0; i < n; ++i)
      plot(set.images[p.images[i]].id + ": RMS |res| " + FormatWith("%.3g", p.rms_px[i]) +
               " px over " + std::to_string(p.used[i]) + " used",
           std::to_string(i), "#1060c0");
  } else {
    plot(std::to_string(n) + " images together (report.md has the per-image table)",
         "0:" + std::to_string(n - 1), "#1060c0");
  }
  g << "unset multiplot\n";
  return g.str();
}

bool WriteResidualVectorPlots(const std::string& dir, const ImageSet& set,
                              const std::vector<ResidualVectorPlot>& plots,
                              bool run_gnuplot, std::vector<std::string>* files,
                              std::string* report_line, std::string* error) {
  report_line->clear();
  std::string drawn;
  for (const ResidualVectorPlot& p : plots) {
    const std::string stem = ResidualVectorStem(p.camera_id);
    if (!WriteTextFile(dir + "/" + stem + ".dat", p.data, error) ||
        !WriteTextFile(dir + "/" + stem + ".gp", ResidualVectorScript(set, p), error))
      return false;
    files->push_back(stem + ".dat");
    files->push_back(stem + ".gp");
    const std::string name = DrawnPlotName(dir, stem, run_gnuplot, files);
    drawn += (drawn.empty() ? "" : ", ") + name + " (camera " + p.camera_id +
             ", arrows x" + N(p.magnification) + ")";
  }
  if (!drawn.empty())
    *report_line = "Per-image residual vectors over the frame: " + drawn +
                   (run_gnuplot ? "" : "; gnuplot was not found: data and scripts only") +
                   ".";
  return true;
}

}  // namespace boresight::io
