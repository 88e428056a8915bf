// Telemetry streams (FLIGHT-DATA.md "Telemetry streams"): star-tracker attitude samples,
// GPS/orbit ephemeris samples and the optional Gauss-Markov description of the star
// tracker's correlated error, exactly as the files say (file units, times as written
// and parsed). When a set has them, images.csv carries only the exposure times and the
// measured pose of each exposure is interpolated (ba/telemetry/).
#ifndef BORESIGHT_BA_MODEL_TELEMETRY_H_
#define BORESIGHT_BA_MODEL_TELEMETRY_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ba/geometry/utc_time.h"

namespace boresight {

// Which attitude a stream (or a row of images.csv) carries.
enum class AttitudeFrame { kInertial, kEarthFixed };  // C_IE (GCRS) or C_JE (ITRS)

// attitude.csv: one star-tracker sample.
struct AttitudeSample {
  std::string t_utc;  // as written (ISO 8601, `Z`)
  UtcTime time;       // parsed t_utc
  // C_IE or C_JE of the stream's frame, unit; the reader flips the sign of a sample
  // whose dot product with the previous one is negative (the same rotation), so
  // consecutive samples lie in one hemisphere and can be interpolated.
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d sigma_st_arcsec = Eigen::Vector3d::Zero();  // white noise, E axes
};

struct AttitudeStream {
  AttitudeFrame frame = AttitudeFrame::kInertial;
  std::vector<AttitudeSample> samples;  // strictly increasing time
};

// ephemeris.csv: one GPS/orbit sample, ITRS.
struct EphemerisSample {
  std::string t_utc;
  UtcTime time;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // Earth-fixed; if has_velocity
  double sigma_pos_m = 0.0;                                // per axis
};

struct EphemerisStream {
  bool has_velocity = false;  // the vx_mps, vy_mps, vz_mps columns (Hermite)
  std::vector<EphemerisSample> samples;  // strictly increasing time
};

// attitude_noise.csv: a first-order Gauss-Markov star-tracker error added to the white
// noise: stationary sd per E axis and correlation time.
struct AttitudeNoise {
  Eigen::Vector3d gm_sigma_arcsec = Eigen::Vector3d::Zero();
  double gm_tau_s = 0.0;  // > 0
};

struct Telemetry {
  AttitudeStream attitude;
  EphemerisStream ephemeris;
  std::optional<AttitudeNoise> noise;  // attitude_noise.csv, when present
  // Not a file's: the longest sample interval an exposure may fall in (--max_gap_s), s;
  // 0 = 5 median intervals of each stream.
  double max_gap_s = 0.0;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_TELEMETRY_H_
