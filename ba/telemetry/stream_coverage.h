// Where an epoch lies relative to a stream's sample times (strictly increasing seconds):
// inside its span, before or after it, or in an interval longer than the allowed gap.
// The reader refuses exposures that are not inside; interpolators are only asked there,
// so extrapolation never happens silently. Epochs exactly on a sample are inside.
#ifndef BORESIGHT_BA_TELEMETRY_STREAM_COVERAGE_H_
#define BORESIGHT_BA_TELEMETRY_STREAM_COVERAGE_H_

#include <string>
#include <vector>

namespace boresight {

struct Coverage {
  enum class Kind { kInside, kBefore, kAfter, kInGap } kind = Kind::kInside;
  int lower = -1;      // index of the last sample at or before t (kInside, kInGap)
  double gap_s = 0.0;  // kInGap: the length of the interval holding t
};

// What every interpolator requires of its times: at least 2, finite, strictly
// increasing. False with *error ("expected ..., found ...", naming the first bad index).
bool CheckSampleTimes(const std::vector<double>& t_s, std::string* error);

// The median of the sample intervals (s): the stream's nominal spacing, robust to a few
// gaps (FLIGHT-DATA.md's default --max_gap_s is 5 of these). Requires >= 2 samples
// (returns 0 otherwise); with an even number of intervals, the mean of the middle two.
double MedianInterval(const std::vector<double>& t_s);

// kBefore when t < front (or t is NaN), kAfter when t > back; kInGap when t lies strictly
// inside an interval longer than max_gap_s (s); kInside otherwise, also exactly on a
// sample whatever the intervals beside it. An empty stream gives kBefore. Binary search.
Coverage FindCoverage(const std::vector<double>& t_s, double t, double max_gap_s);

// The interval [t_k, t_k+1] an interpolator evaluates at t: k of the last sample at or
// before t, clamped to [0, n - 2] so that t = back uses the last interval (n >= 2).
int IntervalIndex(const std::vector<double>& t_s, double t);

}  // namespace boresight

#endif  // BORESIGHT_BA_TELEMETRY_STREAM_COVERAGE_H_
