// --theta_model_csv (see theta_model_flags.h).
#include "apps/theta_model_flags.h"

#include <filesystem>

#include "io/theta_model_read.h"

DEFINE_string(
    theta_model_csv, "",
    "georef, rpc: theta_model.csv of `calibrate --theta_model=...` (with "
    "theta_model_covariance.csv beside it): theta at each image from the model, "
    "not calibration.csv's theta0 as a constant");

namespace boresight::app {
namespace {

bool ReadOrNote(const ImageSet& set, const std::string& calibration_path,
                std::vector<CameraCalibrationInput>* calibration,
                std::vector<std::string>* warnings, std::string* error) {
  if (!FLAGS_theta_model_csv.empty())
    return io::ReadThetaModelInputs(FLAGS_theta_model_csv, set, calibration, warnings,
                                    error);
  const std::filesystem::path beside =
      std::filesystem::path(calibration_path).parent_path() / "theta_model.csv";
  std::error_code ec;
  if (std::filesystem::exists(beside, ec))
    warnings->push_back(
        beside.string() + " lies beside the calibration: its time-varying " +
        "theta is not applied (theta0 is, as a constant) unless given as " +
        "--theta_model_csv=" + beside.string());
  return true;
}

}  // namespace

bool ApplyThetaModelFlag(const ImageSet& set, const std::string& calibration_path,
                         std::vector<CameraCalibrationInput>* calibration,
                         std::vector<std::string>* warnings, std::string* error,
                         std::vector<std::string>* said) {
  const size_t before = warnings->size();
  const bool ok = ReadOrNote(set, calibration_path, calibration, warnings, error);
  if (said != nullptr)
    said->insert(said->end(), warnings->begin() + static_cast<long>(before),
                 warnings->end());
  return ok;
}

}  // namespace boresight::app
