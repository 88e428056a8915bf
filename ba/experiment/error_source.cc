// The error budget's sources (see error_source.h).
#include "ba/experiment/error_source.h"

#include <cmath>
#include <utility>
#include <vector>

namespace boresight {

namespace {

const std::vector<std::pair<ErrorSource, std::string>>& SourceNames() {
  static const std::vector<std::pair<ErrorSource, std::string>> names = {
      {ErrorSource::kAll, "all"},
      {ErrorSource::kStar, "only:star"},
      {ErrorSource::kGps, "only:gps"},
      {ErrorSource::kResolution, "only:resolution"},
      {ErrorSource::kMarkers, "only:markers"},
      {ErrorSource::kFocal, "only:focal"},
      {ErrorSource::kLinearisation, "only:linearisation"},
  };
  return names;
}

}  // namespace

bool ParseErrorSource(const std::string& text, ErrorSource* source) {
  for (const auto& [s, name] : SourceNames())
    if (name == text) {
      *source = s;
      return true;
    }
  return false;
}

std::string ErrorSourceName(ErrorSource source) {
  for (const auto& [s, name] : SourceNames())
    if (s == source) return name;
  return "?";
}

std::optional<BoundSource> BoundSourceOf(ErrorSource source) {
  switch (source) {
    case ErrorSource::kStar: return BoundSource::kStarTracker;
    case ErrorSource::kGps: return BoundSource::kGps;
    case ErrorSource::kResolution: return BoundSource::kPixels;
    case ErrorSource::kMarkers: return BoundSource::kMarkers;
    case ErrorSource::kFocal: return BoundSource::kFocal;
    case ErrorSource::kAll:
    case ErrorSource::kLinearisation: break;
  }
  return std::nullopt;
}

void ApplyErrorSource(ErrorSource source, ScenarioOptions* o) {
  if (source == ErrorSource::kAll) return;
  const double sigma_px =
      std::sqrt((o->rounding ? 1.0 / 12.0 : 0.0) + o->centroid_sigma_px * o->centroid_sigma_px);
  o->star_tracker_error = source == ErrorSource::kStar;
  o->gps_error = source == ErrorSource::kGps;
  o->marker_error = source == ErrorSource::kMarkers;
  o->focal_error = source == ErrorSource::kFocal;
  if (source != ErrorSource::kResolution) {
    o->rounding = false;
    o->centroid_sigma_px = 0.0;
    if (sigma_px > 0.0) o->sigma_px_floor = sigma_px;
  }
  o->outlier_fraction = 0.0;
}

std::optional<Eigen::Vector3d> PaperBudgetSdArcsec(ErrorSource source) {
  switch (source) {
    case ErrorSource::kStar: return Eigen::Vector3d(0.3, 0.2, 2.8);
    case ErrorSource::kResolution: return Eigen::Vector3d(NAN, NAN, 85.0);
    case ErrorSource::kMarkers: return Eigen::Vector3d(NAN, NAN, 28.0);
    case ErrorSource::kLinearisation: return Eigen::Vector3d(0.9, 0.7, 159.0);
    default: return std::nullopt;
  }
}

}  // namespace boresight
