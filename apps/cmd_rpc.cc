// `boresight rpc --dataset=DIR --calibration=FILE --out=DIR`: the RPC export alone for a
// set already calibrated (FLIGHT-DATA.md "Outputs for the next tools"): each image's
// calibrated camera (calibration.csv as georef reads it, at the measured poses) fitted
// as an RPC00B model over the height range of its points +- --rpc_height_margin_m,
// written as rpc/<image_id>_RPC.TXT with report.md (the fit errors) into --out (atomic).
// Exit 0 ok, 1 bad data, 2 bad usage.
#include <gflags/gflags.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/geodata_flags.h"
#include "apps/telemetry_flags.h"
#include "apps/theta_model_flags.h"
#include "ba/georef/georef.h"
#include "io/applied_theta_model_report.h"
#include "io/calibration_io.h"
#include "io/geodata_export.h"
#include "io/georef_io.h"
#include "io/image_set_io.h"
#include "io/output_dir.h"
#include "io/text_file.h"

DECLARE_string(calibration);  // apps/cmd_georef.cc: the same file, read the same way

namespace boresight::app {
namespace {

constexpr char kName[] = "rpc";

int RunRpcCommand() {
  if (FLAGS_dataset.empty()) return UsageError(kName, "missing --dataset=DIR");
  if (FLAGS_calibration.empty()) return UsageError(kName, "missing --calibration=FILE");
  if (FLAGS_out.empty()) return UsageError(kName, "missing --out=DIR");
  std::error_code ec;
  if (std::filesystem::exists(FLAGS_out, ec))
    return UsageError(
        kName, "--out: expected a directory that does not exist yet, found " + FLAGS_out);
  ImageSet set;
  std::string error;
  std::vector<io::CameraCalibrationRecord> records;
  std::vector<CameraCalibrationInput> calibration;
  std::vector<std::string> warnings;
  GeorefContext context;
  if (!ReadDatasetWithFlags(FLAGS_dataset, &set, &error) ||
      !io::ReadCalibrationCsv(FLAGS_calibration, &records, &error) ||
      !io::CalibrationInputsFromRecords(set, records, FLAGS_calibration, &calibration,
                                        &warnings, &error) ||
      !ApplyThetaModelFlag(set, FLAGS_calibration, &calibration, &warnings, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  io::ApplyCalibratedClockOffsets(records, &set);
  if (!MakeGeorefContext(set, calibration, &context, &error)) {
    std::cerr << FLAGS_dataset << "/" << error << "\n";
    return kExitBadData;
  }
  warnings.insert(warnings.end(), context.warnings.begin(), context.warnings.end());
  io::OutputDir dir;
  io::RpcExport rpc;
  if (!dir.Open(FLAGS_out, &error) ||
      !io::WriteRpcDirectory(context, nullptr, FLAGS_rpc_height_margin_m, "measured",
                             true, 1, dir.path(), &rpc, &error)) {
    std::cerr << "boresight rpc: " << error << "\n";
    return kExitBadData;
  }
  std::string report = "# RPC export\n\nSet `" + FLAGS_dataset + "`, calibration `" +
                       FLAGS_calibration + "`.\n\n";
  if (!warnings.empty()) {
    report += "Calibration warnings:\n\n";
    for (const std::string& w : warnings) report += "- " + w + "\n";
    report += "\n";
  }
  report +=
      io::AppliedThetaModelSection(set, context.calibration, FLAGS_theta_model_csv) +
      io::RpcReportSection(set, rpc);
  if (!io::WriteTextFile(dir.path() + "/report.md", report, &error) ||
      !dir.Commit(&error)) {
    std::cerr << "boresight rpc: " << error << "\n";
    return kExitBadData;
  }
  for (const std::string& w : warnings)
    std::cerr << "boresight rpc: warning: " << w << "\n";
  for (const std::string& w : rpc.warnings)
    std::cerr << "boresight rpc: warning: " << w << "\n";
  double worst = 0.0;
  for (const ImageRpc& r : rpc.images) worst = std::max(worst, r.check.max_px);
  std::cout << "fitted " << rpc.images.size()
            << " RPC model(s); largest check-grid error " << worst << " px\n";
  std::cout << "wrote " << FLAGS_out << "/{rpc/,report.md}\n";
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "each image's calibrated camera as a GDAL RPC00B model (rpc/), alone",
    .usage = "boresight rpc --dataset=DIR --calibration=FILE --out=DIR "
             "[--rpc_height_margin_m=M] [--theta_model_csv=FILE]",
    .flag_files = {"apps/telemetry_flags.cc", "apps/theta_model_flags.cc"},
    .common_flags = {"dataset", "out", "calibration", "rpc_height_margin_m"},
    .run = RunRpcCommand,
});

}  // namespace
}  // namespace boresight::app
