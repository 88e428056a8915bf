// The interior-orientation plots of calibrate, checked through their .dat files against
// computations written out here: the distortion field is zero at the principal point and
// is the Brown-Conrady formula of FLIGHT-DATA.md at a corner, with the calibrated (not
// camera.csv's) principal point and focal length; the residuals before calibration of a
// noise-free set whose only error is the principal point are minus that error (predicted
// - measured), and after a ceres solve they are the solver's; the scripts name their
// files and state the magnification; a set of pinhole cameras gets no plots.
#include "io/interior_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/calib/ceres_calibration.h"
#include "ba/sim/calibration_field.h"
#include "io/gnuplot_runner.h"
#include "io/interior_report.h"
#include "io/number_format.h"
#include "io/plot_util.h"
#include "io/text_file.h"
#include "tests/calib/calib_test_util.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {

using Rows = std::vector<std::vector<double>>;

// The data blocks of a gnuplot .dat (separated by two blank lines), comments skipped,
// '?' as NaN.
std::vector<Rows> Blocks(const std::string& dat) {
  std::vector<Rows> blocks(1);
  std::istringstream in(dat);
  int blank = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2 && !blocks.back().empty()) blocks.emplace_back();
      continue;
    }
    blank = 0;
    if (line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> row;
    for (std::string f; fields >> f;)
      row.push_back(f == "?" ? std::numeric_limits<double>::quiet_NaN() : std::stod(f));
    blocks.back().push_back(row);
  }
  return blocks;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool IsOneTwoFive(double m) {
  const double mantissa = m / std::pow(10.0, std::floor(std::log10(m) + 1e-12));
  return std::fabs(mantissa - 1.0) < 1e-12 || std::fabs(mantissa - 2.0) < 1e-12 ||
         std::fabs(mantissa - 5.0) < 1e-12;
}

// A 1400 x 1000 camera whose grid (15 x 11 points, 100 px apart from the pixel edge
// -0.5) passes through the calibrated principal point (699.5, 499.5); camera.csv has
// another one and another focal length, which the field must not use.
struct FieldCase {
  Camera camera;
  CameraCalibration calibration;
};
FieldCase MakeFieldCase() {
  FieldCase c;
  c.camera.id = "WIDE/1 a";
  c.camera.cols = 1400;
  c.camera.rows = 1000;
  c.camera.pixel_m = 5e-6;
  c.camera.focal_m = 0.01;  // a wide field: +-19 deg across, the corner at r = 0.42
  c.camera.cx_px = 700.0;
  c.camera.cy_px = 500.0;
  c.camera.distortion.k1 = -0.05;
  c.camera.sigma_k1 = 0.01;
  InteriorOrientation calibrated;
  calibrated.cx_px = 699.5;
  calibrated.cy_px = 499.5;
  calibrated.distortion.k1 = -0.048;
  calibrated.distortion.k2 = 0.01;
  calibrated.distortion.k3 = -0.003;
  calibrated.distortion.p1 = 2e-4;
  calibrated.distortion.p2 = -1e-4;
  c.calibration.camera = 0;
  c.calibration.interior = calibrated;
  c.calibration.focal_m = 0.0102;
  return c;
}

TEST(InteriorPlotTest, DistortionIsZeroAtThePrincipalPointAndTheFormulaAtACorner) {
  const FieldCase c = MakeFieldCase();
  const DistortionField field = DistortionFieldOf(c.camera, c.calibration, "ceres");
  const std::vector<Rows> blocks = Blocks(DistortionData(field));
  ASSERT_EQ(blocks.size(), 3u);
  const Rows& grid = blocks[0];
  ASSERT_EQ(grid.size(), 15u * 11u);
  // The principal point block is the calibrated one.
  ASSERT_EQ(blocks[1].size(), 1u);
  EXPECT_EQ(blocks[1][0][0], 699.5);
  EXPECT_EQ(blocks[1][0][1], 499.5);

  // Brown-Conrady written out (FLIGHT-DATA.md): the pinhole pixel p of a direction has
  // x = (p - c) pixel / f; the distorted pixel is c + f xd / pixel.
  const double f = 0.0102, pixel = 5e-6, cx = 699.5, cy = 499.5;
  const double k1 = -0.048, k2 = 0.01, k3 = -0.003, p1 = 2e-4, p2 = -1e-4;
  const auto expected = [&](double col, double row) {
    const double x = (col - cx) * pixel / f, y = (row - cy) * pixel / f;
    const double r2 = x * x + y * y;
    const double radial = 1.0 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
    const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    return Eigen::Vector2d(cx + f * xd / pixel - col, cy + f * yd / pixel - row);
  };
  bool saw_centre = false, saw_corner = false;
  double largest = 0.0;
  for (const std::vector<double>& r : grid) {
    ASSERT_EQ(r.size(), 5u);
    const Eigen::Vector2d e = expected(r[0], r[1]);
    // 1e-9 px: the two computations differ in rounding only (displacements of a few px).
    EXPECT_NEAR(r[2], e.x(), 1e-9) << r[0] << " " << r[1];
    EXPECT_NEAR(r[3], e.y(), 1e-9) << r[0] << " " << r[1];
    EXPECT_NEAR(r[4], std::hypot(r[2], r[3]), 1e-12);
    largest = std::max(largest, r[4]);
    if (r[0] == 699.5 && r[1] == 499.5) {
      saw_centre = true;
      EXPECT_EQ(r[2], 0.0);
      EXPECT_EQ(r[3], 0.0);
    }
    if (r[0] == -0.5 && r[1] == -0.5) {
      saw_corner = true;
      // Barrel distortion pulls the corner towards the centre (down and right).
      EXPECT_GT(r[2], 1.0);
      EXPECT_GT(r[3], 1.0);
    }
  }
  EXPECT_TRUE(saw_centre);
  EXPECT_TRUE(saw_corner);
  EXPECT_GT(largest, 3.0);
  EXPECT_DOUBLE_EQ(field.max_displacement_px, largest);
  // The magnification: a 1-2-5 number that takes the largest arrow to at most the 100 px
  // grid spacing, and more than 100 / 2.5 px (the next 1-2-5 number is at most 2.5 times
  // larger).
  EXPECT_TRUE(IsOneTwoFive(field.magnification)) << field.magnification;
  EXPECT_LE(field.magnification * largest, 100.0 + 1e-9);
  EXPECT_GT(field.magnification * largest, 100.0 / 2.5);
}

TEST(InteriorPlotTest, NoDistortionIsDrawnUnmagnifiedAndSaidSo) {
  FieldCase c = MakeFieldCase();
  c.calibration.interior->distortion = BrownConrady{};
  const DistortionField field = DistortionFieldOf(c.camera, c.calibration, "ceres");
  for (const Eigen::Vector2d& d : field.displacement_px) EXPECT_EQ(d.norm(), 0.0);
  EXPECT_EQ(field.magnification, 1.0);
  const std::string gp = DistortionScript(field);
  EXPECT_TRUE(Contains(gp, "magnified x1; largest 0 px (none to show)")) << gp;
  EXPECT_FALSE(Contains(gp, "set arrow 1")) << gp;  // no scale bar for nothing
}

TEST(InteriorPlotTest, ScriptsNameTheirFilesAndStateTheMagnification) {
  const FieldCase c = MakeFieldCase();
  const DistortionField field = DistortionFieldOf(c.camera, c.calibration, "ceres");
  // The id as a file-name part: '/' and ' ' hex-coded, nothing leaves the directory.
  EXPECT_EQ(DistortionStem(c.camera.id), "distortion_WIDE_2F1_20a");
  EXPECT_EQ(ResidualStem(c.camera.id), "residuals_WIDE_2F1_20a");
  EXPECT_EQ(DistortionStem("CAM_1"), "distortion_CAM_5F1");
  const std::string gp = DistortionScript(field);
  const std::string m = FormatNumber(field.magnification);
  EXPECT_TRUE(Contains(gp, "set output 'distortion_WIDE_2F1_20a.png'")) << gp;
  EXPECT_TRUE(Contains(gp, "plot 'distortion_WIDE_2F1_20a.dat'")) << gp;
  EXPECT_TRUE(Contains(gp, "arrows magnified x" + m + ";")) << gp;
  EXPECT_TRUE(Contains(gp, "(" + m + "*$3):(" + m + "*$4)")) << gp;
  // Rows downwards: the y range runs from below the frame (row 999.5 + a 7 % margin of
  // 1400 px) up to above it.
  EXPECT_TRUE(Contains(gp, "set yrange [1097.5:-98.5]")) << gp;
  // The title quotes the camera id safely (a quote doubled inside single quotes).
  Camera quoted = c.camera;
  quoted.id = "O'Brien";
  EXPECT_TRUE(
      Contains(DistortionScript(DistortionFieldOf(quoted, c.calibration, "ceres")),
               "camera O''Brien (ceres)"));
  // A newline in an id (a quoted CSV field) cannot end a .dat comment and add data.
  quoted.id = "a\n1 2 3 4 5";
  const std::vector<Rows> blocks =
      Blocks(DistortionData(DistortionFieldOf(quoted, c.calibration, "ceres")));
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].size(), 15u * 11u);
}

// A noise-free wide calibration field whose only error is the principal point (no
// boresight angles, exact focal length, the model's distortion).
std::unique_ptr<boresight::testing::SimulatedCase> PrincipalPointOnly() {
  ScenarioOptions o =
      boresight::testing::NoiseFree(CalibrationFieldScenario(FieldCamera::kWide));
  o.marker_grid_n = 6;  // 36 markers in 5 images: enough, and quick
  o.boresight_error = false;
  // Loose priors on the principal point, so that their pull on the estimate (posterior
  // over prior variance) leaves no residual after the solve.
  o.sigma_interior[0] = o.sigma_interior[1] = 100.0;
  o.interior_error_true = Eigen::Matrix<double, 7, 1>::Zero();
  (*o.interior_error_true)[0] = 1.25;
  (*o.interior_error_true)[1] = -0.75;
  return boresight::testing::Simulated(o, 7, 0);
}

TEST(InteriorPlotTest, ResidualsBeforeAreThePrincipalPointErrorAndAfterTheSolvers) {
  const auto c = PrincipalPointOnly();
  const Camera& camera = c->set.cameras.at(0);
  ASSERT_TRUE(camera.HasInterior());
  const InteriorOrientation& truth = c->report.truth.interior;
  // predicted (model cx) - measured (true cx): camera.csv's cx minus the true one.
  const double want_col = camera.cx_px - truth.cx_px,
               want_row = camera.cy_px - truth.cy_px;
  ASSERT_NEAR(want_col, -1.25, 1e-12);
  ASSERT_NEAR(want_row, 0.75, 1e-12);

  CalibrationRun run;
  std::string error;
  ASSERT_TRUE(RunCalibration(c->data, CalibrateOptions{}, &run, &error)) << error;
  ASSERT_EQ(run.results.size(), 1u);
  const CalibrationResult& result = run.results[0];
  ASSERT_TRUE(result.converged) << result.termination;
  const std::vector<InteriorPlots> plots = InteriorPlotsOf(c->data, run);
  ASSERT_EQ(plots.size(), 1u);
  const ResidualField& field = plots[0].residuals;
  EXPECT_EQ(field.solver, "ceres");
  const std::vector<Rows> blocks = Blocks(ResidualData(field));
  ASSERT_EQ(blocks.size(), 2u);
  const Rows& rows = blocks[0];
  ASSERT_EQ(rows.size(), c->data.sightings.size());
  ASSERT_EQ(rows.size(), result.residuals.size());
  double sum_after = 0.0;
  for (size_t k = 0; k < rows.size(); ++k) {
    const std::vector<double>& r = rows[k];
    ASSERT_EQ(r.size(), 8u);
    const Observation& o = c->set.observations.at(static_cast<size_t>(r[0]) - 1);
    EXPECT_EQ(r[1], o.col_px);
    EXPECT_EQ(r[2], o.row_px);
    // 1e-6 px: a noise-free set, the projection differing only by rounding through
    // ECEF metres (about 1e-9 relative of 7e5 m).
    EXPECT_NEAR(r[3], want_col, 1e-6) << k;
    EXPECT_NEAR(r[4], want_row, 1e-6) << k;
    // After: the solver's residual of the same observation, written whole.
    const ObservationResidual& a = result.residuals[k];
    ASSERT_EQ(a.observation + 1, static_cast<int>(r[0]));
    EXPECT_EQ(r[5], a.res_col_px);
    EXPECT_EQ(r[6], a.res_row_px);
    EXPECT_EQ(r[7], 0.0);
    sum_after += r[5] * r[5] + r[6] * r[6];
  }
  EXPECT_NEAR(field.rms_before_px, std::hypot(want_col, want_row), 1e-6);
  EXPECT_NEAR(field.rms_after_px, std::sqrt(sum_after / rows.size()), 1e-12);
  // The solve recovers the principal point of a noise-free set: nothing left (1e-3 px
  // against the 1.5 px before, for the solver's tolerance).
  EXPECT_LT(field.rms_after_px, 1e-3);
  // One magnification for both panels, taking the largest (before) residual to at most
  // 8 % of the frame's longer side.
  EXPECT_TRUE(IsOneTwoFive(field.magnification));
  EXPECT_LE(field.magnification * std::hypot(want_col, want_row),
            0.08 * std::max(camera.cols, camera.rows) * (1.0 + 1e-6));
  const std::string gp = ResidualScript(field);
  const std::string m = FormatNumber(field.magnification);
  EXPECT_TRUE(Contains(gp, "set output '" + ResidualStem(camera.id) + ".png'")) << gp;
  EXPECT_TRUE(Contains(gp, "set multiplot layout 1,2")) << gp;
  EXPECT_TRUE(Contains(gp, "arrows magnified x" + m + " in both panels")) << gp;
  EXPECT_TRUE(Contains(gp, m + "*$4):(" + m + "*$5)")) << gp;  // before
  EXPECT_TRUE(Contains(gp, m + "*$6):(" + m + "*$7)")) << gp;  // after, same factor
  EXPECT_TRUE(Contains(gp, "before calibration")) << gp;
  EXPECT_TRUE(Contains(gp, "RMS 1.46 px")) << gp;  // hypot(1.25, 0.75) = 1.4577

  // The distortion panel uses the solver's interior and focal length.
  const DistortionField& d = plots[0].distortion;
  ASSERT_TRUE(result.cameras[0].interior.has_value());
  EXPECT_EQ(d.interior.cx_px, result.cameras[0].interior->cx_px);
  EXPECT_EQ(d.focal_m, result.cameras[0].focal_m);
  EXPECT_NEAR(d.interior.cx_px, truth.cx_px, 1e-3);
}

TEST(InteriorPlotTest, SmallAfterResidualsGetAThirdPanelAndRejectedOnesStayOutOfTheRms) {
  const auto c = PrincipalPointOnly();
  CalibrationRun run;
  std::string error;
  ASSERT_TRUE(RunCalibration(c->data, CalibrateOptions{}, &run, &error)) << error;
  // After residuals of 0.05 px (a rotating pattern), one of them rejected at 5 px.
  CalibrationResult result = run.results.at(0);
  ASSERT_GT(result.residuals.size(), 10u);
  for (size_t k = 0; k < result.residuals.size(); ++k) {
    const double a = 0.1 * static_cast<double>(k);
    result.residuals[k].res_col_px = 0.05 * std::cos(a);
    result.residuals[k].res_row_px = 0.05 * std::sin(a);
  }
  result.residuals[3].res_col_px = 5.0;
  result.residuals[3].res_row_px = 0.0;
  result.residuals[3].outlier = true;
  const ResidualField field = ResidualFieldOf(c->data, 0, result);
  const size_t n = result.residuals.size();
  EXPECT_EQ(field.n_after, static_cast<int>(n - 1));
  EXPECT_EQ(field.n_before, static_cast<int>(n - 1));
  EXPECT_NEAR(field.rms_after_px, 0.05, 1e-12);
  EXPECT_NEAR(field.largest_after_px, 0.05, 1e-12);
  // The common factor is set by the before residuals (1.46 px); the third panel's by
  // the after ones, 29 times smaller: 8 % of the frame over 0.05 px, rounded down.
  const double frame = std::max(c->set.cameras[0].cols, c->set.cameras[0].rows);
  EXPECT_EQ(field.magnification, Nice125Below(0.08 * frame / field.largest_before_px));
  EXPECT_EQ(field.after_magnification, Nice125Below(0.08 * frame / 0.05));
  EXPECT_GE(field.after_magnification, 5.0 * field.magnification);
  const std::string gp = ResidualScript(field);
  const std::string m = FormatNumber(field.magnification),
                    z = FormatNumber(field.after_magnification);
  EXPECT_TRUE(Contains(gp, "set multiplot layout 1,3")) << gp;
  EXPECT_TRUE(
      Contains(gp, "x" + m + " in the first two panels (one scale, to compare them), x" +
                       z + " in the third"))
      << gp;
  EXPECT_TRUE(Contains(gp, z + "*$6):(" + z + "*$7)")) << gp;
  EXPECT_TRUE(Contains(gp, "not the scale of the other two (rejected ones not drawn)"))
      << gp;
  // The rejected one in red in the first two panels only.
  size_t red = 0;
  for (size_t at = gp.find("rejected by ceres"); at != std::string::npos;
       at = gp.find("rejected by ceres", at + 1))
    ++red;
  EXPECT_EQ(red, 2u) << gp;
  const std::vector<Rows> blocks = Blocks(ResidualData(field));
  ASSERT_EQ(blocks[0].size(), n);
  EXPECT_EQ(blocks[0][3][7], 1.0);
  EXPECT_EQ(blocks[0][3][5], 5.0);
  // gnuplot, when there, draws it (the script's every branch: three panels, rejected).
  if (GnuplotAvailable()) {
    testing::ScratchDir dir("residual_zoom");
    const std::string stem = ResidualStem(field.camera_id);
    ASSERT_TRUE(
        WriteTextFile(dir.path() + "/" + stem + ".dat", ResidualData(field), &error));
    ASSERT_TRUE(WriteTextFile(dir.path() + "/" + stem + ".gp", gp, &error));
    EXPECT_TRUE(RunGnuplot(dir.path(), stem + ".gp"));
    EXPECT_GT(std::filesystem::file_size(dir.path() + "/" + stem + ".png"), 1000u);
  }
}

TEST(InteriorPlotTest, WritesFilesAndAReportLinePerCamera) {
  const auto c = PrincipalPointOnly();
  CalibrationRun run;
  std::string error;
  ASSERT_TRUE(RunCalibration(c->data, CalibrateOptions{}, &run, &error)) << error;
  const std::vector<InteriorPlots> plots = InteriorPlotsOf(c->data, run);
  testing::ScratchDir dir("interior_plots");
  InteriorPlotOutput out;
  ASSERT_TRUE(WriteInteriorPlots(dir.path(), plots, 1, false, &out, &error)) << error;
  const std::string id = FileNamePart(c->set.cameras[0].id);
  EXPECT_EQ(out.files, (std::vector<std::string>{
                           "distortion_" + id + ".dat", "distortion_" + id + ".gp",
                           "residuals_" + id + ".dat", "residuals_" + id + ".gp"}));
  for (const std::string& f : out.files)
    EXPECT_TRUE(std::filesystem::exists(dir.path() + "/" + f)) << f;
  ASSERT_EQ(out.report_lines.size(), 1u);
  EXPECT_TRUE(Contains(out.report_lines[0],
                       "Plots (gnuplot was not found: data and scripts only"))
      << out.report_lines[0];
  EXPECT_TRUE(Contains(out.report_lines[0], "`gnuplot distortion_" + id + ".gp`"));
  // With gnuplot (when there) the PNGs are drawn and the line names them.
  if (GnuplotAvailable()) {
    testing::ScratchDir drawn("interior_plots_png");
    InteriorPlotOutput png;
    ASSERT_TRUE(WriteInteriorPlots(drawn.path(), plots, 1, true, &png, &error)) << error;
    ASSERT_EQ(png.files.size(), 6u);
    EXPECT_EQ(png.files[4], "distortion_" + id + ".png");
    EXPECT_EQ(png.files[5], "residuals_" + id + ".png");
    for (const std::string& f : png.files)
      EXPECT_GT(std::filesystem::file_size(drawn.path() + "/" + f), 100u) << f;
    EXPECT_TRUE(Contains(png.report_lines[0], "Plots: `distortion_" + id + ".png`, the "))
        << png.report_lines[0];
    EXPECT_TRUE(Contains(png.report_lines[0], "; `residuals_" + id + ".png`, the "))
        << png.report_lines[0];
  }
  // The report's interior section carries the line.
  EXPECT_TRUE(Contains(InteriorReportMarkdown(c->set, run, out.report_lines),
                       out.report_lines[0]));
}

TEST(InteriorPlotTest, APinholeSetGetsNoPlots) {
  const auto c = boresight::testing::Simulated(
      boresight::testing::NoiseFree(boresight::testing::Table1()), 3, 0);
  ASSERT_FALSE(c->set.cameras[0].HasInterior());
  CalibrationRun run;
  std::string error;
  ASSERT_TRUE(RunCalibration(c->data, CalibrateOptions{}, &run, &error)) << error;
  const std::vector<InteriorPlots> plots = InteriorPlotsOf(c->data, run);
  EXPECT_TRUE(plots.empty());
  testing::ScratchDir dir("pinhole_plots");
  InteriorPlotOutput out;
  ASSERT_TRUE(WriteInteriorPlots(dir.path(), plots, 1, true, &out, &error)) << error;
  EXPECT_TRUE(out.files.empty());
  EXPECT_EQ(out.report_lines, std::vector<std::string>(1));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace boresight::io
