// `boresight camera`: a camera.csv from an OpenCV calibration (--from_opencv), or an
// OpenCV calibration file from a camera.csv and, optionally, the interior orientation a
// calibration estimated (--to_opencv). OpenCV's K is in pixels, so the pixel pitch comes
// from --pixel_m on import and from camera.csv on export. Conventions and limits:
// docs/camera-import.md. Either way the one output file appears whole or not at all.
#include <gflags/gflags.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "ba/model/camera_model.h"
#include "ba/model/image_set.h"
#include "io/calibration_io.h"
#include "io/csv_table.h"
#include "io/field_readers.h"
#include "io/image_set_io.h"
#include "io/number_format.h"
#include "io/opencv_camera.h"
#include "io/output_dir.h"

DECLARE_double(pixel_m);          // apps/scenario_flags.cc
DECLARE_double(sigma_focal_rel);  // apps/scenario_flags.cc
DECLARE_string(calibration);      // apps/cmd_georef.cc

DEFINE_string(from_opencv, "",
              "OpenCV calibration to import (cv::FileStorage YAML or JSON: image_width, "
              "image_height, camera_matrix, distortion_coefficients); writes --out");
DEFINE_string(to_opencv, "",
              "OpenCV calibration file to write (.yaml, .yml or .json) from --dataset's "
              "camera.csv and, with --calibration, the estimated interior orientation");
DEFINE_string(camera_id, "",
              "--from_opencv: the id written (default CAM1); --to_opencv: the camera to "
              "export (default: camera.csv's only camera)");
DEFINE_double(qw_ek, 1.0, "--from_opencv: model C_EK* quaternion, scalar part");
DEFINE_double(qx_ek, 0.0, "--from_opencv: model C_EK* quaternion, x");
DEFINE_double(qy_ek, 0.0, "--from_opencv: model C_EK* quaternion, y");
DEFINE_double(qz_ek, 0.0, "--from_opencv: model C_EK* quaternion, z");
DEFINE_double(sigma_cx_px, 0.0, "--from_opencv: prior sigma of cx, px (0 = known)");
DEFINE_double(sigma_cy_px, 0.0, "--from_opencv: prior sigma of cy, px (0 = known)");
DEFINE_double(sigma_k1, 0.0, "--from_opencv: prior sigma of k1 (0 = known)");
DEFINE_double(sigma_k2, 0.0, "--from_opencv: prior sigma of k2 (0 = known)");
DEFINE_double(sigma_k3, 0.0, "--from_opencv: prior sigma of k3 (0 = known)");
DEFINE_double(sigma_p1, 0.0, "--from_opencv: prior sigma of p1 (0 = known)");
DEFINE_double(sigma_p2, 0.0, "--from_opencv: prior sigma of p2 (0 = known)");

namespace boresight::app {
namespace {

constexpr char kName[] = "camera";

bool Given(const char* flag) {
  return !gflags::GetCommandLineFlagInfoOrDie(flag).is_default;
}

// The first of `flags` given on the command line, or "".
std::string FirstGiven(const std::vector<const char*>& flags) {
  for (const char* f : flags)
    if (Given(f)) return f;
  return "";
}

// A flag's value for a message: non-finite values too (FormatNumber takes finite ones).
std::string Shown(double value) {
  return std::isfinite(value) ? io::FormatNumber(value) : std::to_string(value);
}

// The prior sigmas camera.csv carries, each from its flag.
struct Prior {
  const char* flag;
  const double* value;
  double Camera::*field;
};
const Prior kPriors[] = {
    {"sigma_focal_rel", &FLAGS_sigma_focal_rel, &Camera::sigma_focal_rel},
    {"sigma_cx_px", &FLAGS_sigma_cx_px, &Camera::sigma_cx_px},
    {"sigma_cy_px", &FLAGS_sigma_cy_px, &Camera::sigma_cy_px},
    {"sigma_k1", &FLAGS_sigma_k1, &Camera::sigma_k1},
    {"sigma_k2", &FLAGS_sigma_k2, &Camera::sigma_k2},
    {"sigma_k3", &FLAGS_sigma_k3, &Camera::sigma_k3},
    {"sigma_p1", &FLAGS_sigma_p1, &Camera::sigma_p1},
    {"sigma_p2", &FLAGS_sigma_p2, &Camera::sigma_p2},
};

// Flags of one direction only; given with the other they would be silently unused.
const std::vector<const char*> kImportOnly = {
    "out",      "pixel_m",  "sigma_focal_rel", "qw_ek",       "qx_ek",
    "qy_ek",    "qz_ek",    "sigma_cx_px",     "sigma_cy_px", "sigma_k1",
    "sigma_k2", "sigma_k3", "sigma_p1",        "sigma_p2"};
const std::vector<const char*> kExportOnly = {"dataset", "calibration"};

int FromOpenCv() {
  if (const std::string f = FirstGiven(kExportOnly); !f.empty())
    return UsageError(kName, "--" + f +
                                 ": expected it only with --to_opencv, found it "
                                 "with --from_opencv");
  if (FLAGS_out.empty()) return UsageError(kName, "missing --out=camera.csv");
  if (!Given("pixel_m"))
    return UsageError(kName,
                      "missing --pixel_m=M (the pixel pitch, m: OpenCV's K is in "
                      "pixels, focal_m = fx * pixel_m)");
  // --pixel_m and the prior sigmas are within their ranges (apps/flag_ranges.cc).
  const Eigen::Quaterniond q(FLAGS_qw_ek, FLAGS_qx_ek, FLAGS_qy_ek, FLAGS_qz_ek);
  // As camera.csv's reader: a unit quaternion to 1e-6, normalised.
  if (!(std::fabs(q.norm() - 1.0) <= io::kQuaternionNormTolerance))
    return UsageError(kName,
                      "--qw_ek, --qx_ek, --qy_ek, --qz_ek: expected a unit "
                      "quaternion (norm within 1e-6 of 1), found norm " +
                          Shown(q.norm()));

  io::OpenCvCamera opencv;
  std::string error;
  if (!io::ReadOpenCvCamera(FLAGS_from_opencv, &opencv, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  Camera camera = io::CameraFromOpenCv(opencv, FLAGS_pixel_m);
  camera.id = FLAGS_camera_id.empty() ? "CAM1" : FLAGS_camera_id;
  camera.q_ek = q.normalized();
  for (const Prior& p : kPriors) camera.*p.field = *p.value;
  // camera.csv's reader refuses such a camera; refused here with the OpenCV file named.
  std::string why;
  if (!DistortionInvertibleOverFrame(camera, &why)) {
    std::cerr << FLAGS_from_opencv
              << ": expected a distortion with a unique inverse over the frame, found "
              << why << "\n";
    return kExitBadData;
  }
  std::string text;
  // Every number is finite by now: only the id can fail (a comma, a quote).
  if (!io::CameraCsvText({camera}, FLAGS_out, &text, &error))
    return UsageError(kName, "--camera_id: " + error);
  if (!io::WriteNewFile(FLAGS_out, text, &error)) {
    std::cerr << "boresight " << kName << ": " << error << "\n";
    return kExitBadData;
  }
  std::cout << FLAGS_out << ": camera " << camera.id << " from " << FLAGS_from_opencv
            << ": focal_m " << io::FormatNumber(camera.focal_m) << " (fx "
            << io::FormatNumber(opencv.f_px) << " px), " << camera.cols << " x "
            << camera.rows << " px, principal point (" << io::FormatNumber(camera.cx_px)
            << ", " << io::FormatNumber(camera.cy_px) << ") px, "
            << camera.distortion.Describe() << "\n";
  return kExitOk;
}

// The format cv::FileStorage would choose for the name: by its extension.
bool FormatOf(const std::string& file, io::OpenCvFormat* format) {
  auto ends = [&](const std::string& tail) {
    return file.size() > tail.size() &&
           file.compare(file.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends(".json")) {
    *format = io::OpenCvFormat::kJson;
    return true;
  }
  *format = io::OpenCvFormat::kYaml;
  return ends(".yaml") || ends(".yml");
}

std::string Ids(const std::vector<Camera>& cameras) {
  std::string ids;
  for (const Camera& c : cameras) ids += (ids.empty() ? "" : ", ") + c.id;
  return ids;
}

int ToOpenCv() {
  if (const std::string f = FirstGiven(kImportOnly); !f.empty())
    return UsageError(kName, "--" + f +
                                 ": expected it only with --from_opencv, found it "
                                 "with --to_opencv");
  if (FLAGS_dataset.empty())
    return UsageError(kName,
                      "missing --dataset=DIR (its camera.csv gives the pixel pitch "
                      "and the sensor size)");
  const std::string& file = FLAGS_to_opencv;
  io::OpenCvFormat format;
  if (!FormatOf(file, &format))
    return UsageError(kName,
                      "--to_opencv: expected a file name ending in .yaml, .yml or "
                      ".json, found " +
                          file);
  std::error_code ec;
  if (std::filesystem::symlink_status(file, ec).type() !=
      std::filesystem::file_type::not_found)
    return UsageError(
        kName, "--to_opencv: expected a file that does not exist yet, found " + file);
  const std::string camera_csv = io::JoinPath(FLAGS_dataset, "camera.csv");
  std::vector<Camera> cameras;
  std::string error;
  if (!io::ReadCameraCsv(camera_csv, &cameras, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  const Camera* camera = nullptr;
  for (const Camera& c : cameras)
    if (c.id == FLAGS_camera_id || (FLAGS_camera_id.empty() && cameras.size() == 1))
      camera = &c;
  if (camera == nullptr) {
    if (FLAGS_camera_id.empty())
      return UsageError(kName, "missing --camera_id=ID: " + camera_csv + " has " +
                                   std::to_string(cameras.size()) + " cameras (" +
                                   Ids(cameras) + ")");
    return UsageError(kName, "--camera_id: expected a camera of " + camera_csv + " (" +
                                 Ids(cameras) + "), found " + io::Quote(FLAGS_camera_id));
  }
  double focal_m = camera->focal_m;
  InteriorOrientation interior = InteriorOf(*camera);
  if (!FLAGS_calibration.empty()) {
    std::vector<io::CameraCalibrationRecord> records;
    if (!io::ReadCalibrationCsv(FLAGS_calibration, &records, &error)) {
      std::cerr << error << "\n";
      return kExitBadData;
    }
    const io::CameraCalibrationRecord* record = nullptr;
    for (const auto& r : records)
      if (r.camera_id == camera->id) record = &r;
    if (record == nullptr) {
      std::cerr << FLAGS_calibration << ": expected a row for camera "
                << io::Quote(camera->id) << ", found none\n";
      return kExitBadData;
    }
    // A calibration of a pinhole set has no interior columns: the camera's own stand.
    focal_m = record->focal_m;
    if (record->interior) interior = *record->interior;
    Camera calibrated = WithInterior(*camera, interior);
    calibrated.focal_m = focal_m;
    std::string why;
    if (!DistortionInvertibleOverFrame(calibrated, &why)) {
      std::cerr << FLAGS_calibration
                << ": expected a calibrated distortion with a unique "
                << "inverse over the frame, found " << why << "\n";
      return kExitBadData;
    }
  }
  const io::OpenCvCamera opencv = io::OpenCvFromCamera(*camera, focal_m, interior);
  if (!io::WriteNewFile(file, io::OpenCvCameraText(opencv, format), &error)) {
    std::cerr << "boresight " << kName << ": " << error << "\n";
    return kExitBadData;
  }
  std::cout << file << ": camera " << camera->id << " ("
            << (FLAGS_calibration.empty() ? "model of " + camera_csv
                                          : "calibrated, " + FLAGS_calibration)
            << "): fx = fy = " << io::FormatNumber(opencv.f_px) << " px, "
            << opencv.image_width << " x " << opencv.image_height
            << " px, principal point (" << io::FormatNumber(opencv.cx_px) << ", "
            << io::FormatNumber(opencv.cy_px) << ") px, " << opencv.distortion.Describe()
            << "\n";
  return kExitOk;
}

int RunCamera() {
  const bool from = !FLAGS_from_opencv.empty(), to = !FLAGS_to_opencv.empty();
  if (from && to)
    return UsageError(kName,
                      "--from_opencv, --to_opencv: expected one of them, found both");
  if (!from && !to)
    return UsageError(kName, "missing --from_opencv=FILE or --to_opencv=FILE");
  return from ? FromOpenCv() : ToOpenCv();
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "import an OpenCV camera calibration as camera.csv, or export one "
               "(docs/camera-import.md)",
    .usage = "boresight camera --from_opencv=FILE --pixel_m=M --out=camera.csv "
             "[--camera_id=ID] [--qw_ek=W --qx_ek=X --qy_ek=Y --qz_ek=Z] "
             "[--sigma_focal_rel=S] [--sigma_cx_px=S ... --sigma_p2=S]\n"
             "       boresight camera --to_opencv=FILE.yaml|FILE.json --dataset=DIR "
             "[--calibration=calibration.csv] [--camera_id=ID]\n"
             "(--to_opencv reads only DIR/camera.csv: the pixel pitch, sensor size and "
             "model; with --calibration, its focal_m and, when present, cx_px .. p2)",
    .flag_files = {"apps/cmd_camera.cc"},
    .common_flags = {"out", "dataset", "pixel_m", "sigma_focal_rel", "calibration"},
    .flag_defaults = {{"pixel_m", "0"}, {"sigma_focal_rel", "0"}},
    .out_is_file = true,
    .run = RunCamera,
});

}  // namespace
}  // namespace boresight::app
