// `boresight validate` as a user runs it: exit codes 0 / 1 / 2, the one-line error on
// stderr starting with the file's path, the summary on stdout (with telemetry streams,
// their sampling and coverage, line by line).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
using testing::ReadWholeFile;
using testing::ScratchDir;

struct AppRun {
  int exit_code = -1;
  std::string out, err;
};

AppRun RunBoresight(const std::string& args, const ScratchDir& scratch) {
  const std::string out = scratch.path() + "/stdout", err = scratch.path() + "/stderr";
  const std::string command = std::string(BORESIGHT_BINARY) + " " + args + " >" + out +
                              " 2>" + err;
  const int status = std::system(command.c_str());
  AppRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadWholeFile(out);
  run.err = ReadWholeFile(err);
  return run;
}

TEST(ValidateAppTest, GoodSetPrintsASummary) {
  ScratchDir scratch("app_good");
  const AppRun run = RunBoresight("validate --dataset=" + testing::DataDir() + "/good", scratch);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("images: 4"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("off-nadir angle: 0.000 to 2.500 deg"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("points seen in fewer than two images: 2 (O1, O2)"),
            std::string::npos)
      << run.out;
}

// tests/data/good_telemetry: 4 Hz attitude in windows of +-2 s around the exposures (3 s
// gaps between them), 1 Hz ephemeris over all of them, CAM1's clock 12 ms late.
TEST(ValidateAppTest, TelemetrySetSummarisesTheStreams) {
  ScratchDir scratch("app_telemetry");
  const std::string dir = testing::DataDir() + "/good_telemetry";
  const AppRun run = RunBoresight("validate --dataset=" + dir, scratch);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out,
            "image set " + dir + ": OK\n"
            "cameras: 2\n"
            "  CAM1: focal 1.5 m, pixel 6.5 um, sensor 4096 x 3072 px, clock offset 0.012 s "
            "(prior sd 0.002 s)\n"
            "  CAM2: focal 0.75 m, pixel 5.5 um, sensor 2048 x 2048 px\n"
            "images: 4 (poses from the telemetry streams)\n"
            "  time: 2026-06-21T10:15:03.250000Z to 2026-06-21T10:15:24.250000Z (21.000 s)\n"
            "  off-nadir angle: 0.000 to 2.929 deg\n"
            "points: 5 (2 control, 1 check, 2 object, of which 1 with an initial position)\n"
            "observations: 8; per image min 0, median 2.5, max 3\n"
            "points seen in fewer than two images: 2 (O1, O2)\n"
            "eop.csv: 3 rows, 2026-06-20 to 2026-06-22\n"
            "truth/: absent\n"
            "telemetry: attitude.csv and ephemeris.csv\n"
            "  exposures (t_utc + time_offset_s): 2026-06-21T10:15:03.262000Z to "
            "2026-06-21T10:15:24.262000Z (21.000 s)\n"
            "  attitude.csv: 68 samples (Earth-fixed C_JE), 4.000 Hz (median interval 0.250 "
            "s), largest gap 3.000 s, 3 intervals above 5 median intervals\n"
            "    span: 2026-06-21T10:15:01.250000Z to 2026-06-21T10:15:26.250000Z (25.000 s), "
            "exposures outside it: 0\n"
            "    angular rate: 0.0610 to 0.9146 deg/s\n"
            "  ephemeris.csv: 31 samples (with velocity), 1.000 Hz (median interval 1.000 s), "
            "largest gap 1.000 s, 0 intervals above 5 median intervals\n"
            "    span: 2026-06-21T10:14:59.000000Z to 2026-06-21T10:15:29.000000Z (30.000 s), "
            "exposures outside it: 0\n"
            "    speed: 7500.000 to 7500.000 m/s (vx_mps, vy_mps, vz_mps)\n"
            "  attitude_noise.csv: Gauss-Markov sd 1, 1, 5 arcsec, tau 300 s\n");
}

// A stream that misses an exposure reads (each file is well formed), but the set cannot
// be solved: validate refuses it with the interpolation's message, naming the image.
TEST(ValidateAppTest, TelemetrySetRefusesAnExposureOutsideAStream) {
  ScratchDir scratch("app_telemetry_outside");
  const std::string dir = scratch.path() + "/set";
  std::filesystem::copy(testing::DataDir() + "/good_telemetry", dir);
  std::string attitude = ReadWholeFile(dir + "/attitude.csv");
  // Drop the last window (I4's exposure at 10:15:24.262).
  attitude.erase(attitude.find("2026-06-21T10:15:22.250000Z"));
  testing::WriteWholeFile(dir + "/attitude.csv", attitude);
  const AppRun run = RunBoresight("validate --dataset=" + dir, scratch);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, dir +
                         "/images.csv: image 'I4' at 2026-06-21T10:15:24.262000Z (t_utc "
                         "2026-06-21T10:15:24.250000Z + time_offset_s 0.012 s): expected an "
                         "epoch within attitude.csv (2026-06-21T10:15:01.250000Z to "
                         "2026-06-21T10:15:19.250000Z), found one after its last sample (no "
                         "extrapolation)\n");
}

TEST(ValidateAppTest, BadSetExitsOneWithOneLine) {
  ScratchDir scratch("app_bad");
  const std::string dir = scratch.path() + "/set";
  testing::MakeOverlaySet(testing::DataDir() + "/bad/negative_sigma", dir);
  const AppRun run = RunBoresight("validate --dataset=" + dir, scratch);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, dir + "/images.csv:7: column sigma_pos_m: expected a number > 0, "
                           "found '-2'\n");
}

TEST(ValidateAppTest, MissingDatasetIsAUsageError) {
  ScratchDir scratch("app_usage");
  const AppRun run = RunBoresight("validate", scratch);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "boresight validate: missing --dataset=DIR\n");
}

}  // namespace
}  // namespace boresight::io
