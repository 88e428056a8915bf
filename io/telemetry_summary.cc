// The rate comes from the median interval, not the mean: a stream with a few long gaps
// (a star tracker blinded by the Sun) keeps its nominal rate, and the gaps are counted
// apart.
#include "io/telemetry_summary.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ba/geometry/utc_time.h"

namespace boresight::io {
namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The sampling of a stream whose samples have .t_utc and .time, in increasing time.
template <typename Sample>
StreamSampling Sampling(const std::vector<Sample>& samples,
                        const std::vector<UtcTime>& exposures) {
  StreamSampling s;
  s.num_samples = static_cast<int>(samples.size());
  if (samples.empty()) return s;
  std::vector<double> intervals;
  for (size_t k = 1; k < samples.size(); ++k)
    intervals.push_back(SecondsBetween(samples[k - 1].time, samples[k].time));
  s.median_interval_s = Median(intervals);
  for (const double dt : intervals) {
    s.largest_interval_s = std::max(s.largest_interval_s, dt);
    s.num_long_intervals += dt > kLongIntervalFactor * s.median_interval_s;
  }
  s.first_t_utc = samples.front().t_utc;
  s.last_t_utc = samples.back().t_utc;
  s.span_s = SecondsBetween(samples.front().time, samples.back().time);
  for (const UtcTime& t : exposures) {
    s.num_exposures_outside += SecondsBetween(samples.front().time, t) < 0.0 ||
                               SecondsBetween(t, samples.back().time) < 0.0;
  }
  return s;
}

// The angle of the rotation q0^-1 q1, in [0, pi] whatever the signs of q0 and q1.
double AngleBetween(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1) {
  const Eigen::Quaterniond d = q0.conjugate() * q1;
  // atan2 of the vector and scalar parts keeps precision at small angles.
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace

TelemetrySummary SummarizeTelemetry(const ImageSet& set) {
  TelemetrySummary s;
  const Telemetry& telemetry = *set.telemetry;

  std::vector<UtcTime> exposures;
  for (const Image& im : set.images) {
    const double offset =
        im.camera >= 0 && im.camera < static_cast<int>(set.cameras.size())
            ? set.cameras[im.camera].time_offset_s
            : 0.0;
    exposures.push_back(AddSeconds(im.time, offset));
  }
  s.num_exposures = static_cast<int>(exposures.size());
  if (!exposures.empty()) {
    const auto earlier = [](const UtcTime& a, const UtcTime& b) {
      return SecondsBetween(a, b) > 0.0;
    };
    const auto [first, last] =
        std::minmax_element(exposures.begin(), exposures.end(), earlier);
    s.first_exposure_utc = FormatIsoUtc(*first, 6);
    s.last_exposure_utc = FormatIsoUtc(*last, 6);
    s.exposure_span_s = SecondsBetween(*first, *last);
  }

  const std::vector<AttitudeSample>& attitude = telemetry.attitude.samples;
  s.attitude_frame = telemetry.attitude.frame;
  s.attitude = Sampling(attitude, exposures);
  std::vector<double> rates;
  for (size_t k = 1; k < attitude.size(); ++k) {
    rates.push_back(AngleBetween(attitude[k - 1].q, attitude[k].q) /
                    SecondsBetween(attitude[k - 1].time, attitude[k].time));
  }
  if (!rates.empty()) {
    const auto [lo, hi] = std::minmax_element(rates.begin(), rates.end());
    s.min_rate_rad_s = *lo;
    s.max_rate_rad_s = *hi;
  }

  const EphemerisStream& ephemeris = telemetry.ephemeris;
  s.ephemeris = Sampling(ephemeris.samples, exposures);
  s.speed_from_velocity = ephemeris.has_velocity;
  std::vector<double> speeds;
  const auto& samples = ephemeris.samples;
  for (size_t k = 0; k < samples.size(); ++k) {
    if (ephemeris.has_velocity) {
      speeds.push_back(samples[k].velocity_mps.norm());
    } else if (k > 0) {
      speeds.push_back((samples[k].position_m - samples[k - 1].position_m).norm() /
                       SecondsBetween(samples[k - 1].time, samples[k].time));
    }
  }
  if (!speeds.empty()) {
    const auto [lo, hi] = std::minmax_element(speeds.begin(), speeds.end());
    s.min_speed_mps = *lo;
    s.max_speed_mps = *hi;
  }
  s.noise = telemetry.noise;
  return s;
}

}  // namespace boresight::io
