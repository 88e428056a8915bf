// residual_vectors_<camera>.{dat,gp} (and .png when gnuplot runs): each image's control
// residuals (predicted - measured, after calibration, of the solver residuals.csv holds)
// as arrows at their measured pixels over the camera's frame, one panel per image, all
// at one 1-2-5 magnification so that the panels compare; rejected ones in red. Every
// calibration gets it, pinhole or not: the per-image picture of report.md's per-image
// table. More than kMaxPanels images share one panel, coloured by image.
#ifndef BORESIGHT_IO_RESIDUAL_VECTOR_PLOT_H_
#define BORESIGHT_IO_RESIDUAL_VECTOR_PLOT_H_

#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/model/image_set.h"

namespace boresight::io {

constexpr int kMaxPanels = 12;

struct ResidualVectorPlot {
  int camera = -1;
  std::string camera_id, solver;
  int cols = 0, rows = 0;
  std::vector<int> images;     // the camera's images with residuals, in set order
  std::vector<int> used;       // per image: residuals not rejected
  std::vector<double> rms_px;  // per image: RMS |residual| of the used ones
  double largest_px = 0.0;     // largest |residual| of the used ones
  double magnification = 1.0;  // arrows drawn this many times their length
  std::string data;            // the .dat: per image one index block, then the frame
};

// One plot per camera of `result` with residuals; the largest arrow drawn about 15 % of
// the frame's larger side (at least x1: residuals are never drawn shorter than they are).
std::vector<ResidualVectorPlot> ResidualVectorPlotsOf(const ImageSet& set,
                                                      const CalibrationResult& result);
std::string ResidualVectorStem(const std::string& camera_id);
std::string ResidualVectorScript(const ImageSet& set, const ResidualVectorPlot& plot);

// Writes every plot's .dat and .gp into `dir` (and its .png with run_gnuplot), the
// names written appended to *files; *report_line: one line for report.md naming them.
bool WriteResidualVectorPlots(const std::string& dir, const ImageSet& set,
                              const std::vector<ResidualVectorPlot>& plots,
                              bool run_gnuplot, std::vector<std::string>* files,
                              std::string* report_line, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_RESIDUAL_VECTOR_PLOT_H_
