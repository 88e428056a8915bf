// What `boresight validate` says of a set's telemetry streams: per stream its sampling
// (rate from the median interval, largest gap, intervals longer than 5 median ones) and
// its span against the exposures' (t_utc + the camera's time_offset_s), the attitude's
// angular rate and the ephemeris' speed. Plain statistics of the samples: no
// interpolation (that is ba/telemetry/'s). SI units (rad/s, m/s, s).
#ifndef BORESIGHT_IO_TELEMETRY_SUMMARY_H_
#define BORESIGHT_IO_TELEMETRY_SUMMARY_H_

#include <optional>
#include <string>

#include "ba/model/image_set.h"
#include "ba/model/telemetry.h"

namespace boresight::io {

// An interval longer than this many median intervals is counted as a gap (the default
// --max_gap_s of FLIGHT-DATA.md: an exposure there cannot be interpolated).
constexpr double kLongIntervalFactor = 5.0;

struct StreamSampling {
  int num_samples = 0;
  double median_interval_s = 0.0;  // mean of the two middle ones for an even count
  double largest_interval_s = 0.0;
  int num_long_intervals = 0;           // > kLongIntervalFactor * median_interval_s
  std::string first_t_utc, last_t_utc;  // as written
  double span_s = 0.0;
  int num_exposures_outside = 0;  // exposure epochs before the first or after the last
};

struct TelemetrySummary {
  // The exposure epochs t_utc + time_offset_s of the camera (its model clock offset),
  // earliest and latest, printed with 6 decimals.
  int num_exposures = 0;
  std::string first_exposure_utc, last_exposure_utc;
  double exposure_span_s = 0.0;

  AttitudeFrame attitude_frame = AttitudeFrame::kInertial;
  StreamSampling attitude;
  // Rotation angle between consecutive samples over their interval.
  double min_rate_rad_s = 0.0, max_rate_rad_s = 0.0;

  StreamSampling ephemeris;
  bool speed_from_velocity = false;  // |v| of each sample; else |dp| / dt of intervals
  double min_speed_mps = 0.0, max_speed_mps = 0.0;

  std::optional<AttitudeNoise> noise;
};

// The summary of set.telemetry, which must be set; each image's camera index must be
// resolved (as ReadImageSet leaves them).
TelemetrySummary SummarizeTelemetry(const ImageSet& set);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_TELEMETRY_SUMMARY_H_
