// Coverage by binary search over the sample times; the median by nth_element.
#include "ba/telemetry/stream_coverage.h"

#include <algorithm>
#include <cmath>

namespace boresight {

bool CheckSampleTimes(const std::vector<double>& t_s, std::string* error) {
  if (t_s.size() < 2) {
    *error = "expected at least 2 samples, found " + std::to_string(t_s.size());
    return false;
  }
  for (size_t k = 0; k < t_s.size(); ++k) {
    if (!std::isfinite(t_s[k])) {
      *error = "expected finite sample times, found " + std::to_string(t_s[k]) +
               " at sample " + std::to_string(k);
      return false;
    }
    if (k > 0 && !(t_s[k] > t_s[k - 1])) {
      *error = "expected strictly increasing sample times, found " +
               std::to_string(t_s[k]) + " s at sample " + std::to_string(k) + " after " +
               std::to_string(t_s[k - 1]) + " s";
      return false;
    }
  }
  return true;
}

double MedianInterval(const std::vector<double>& t_s) {
  if (t_s.size() < 2) return 0.0;
  std::vector<double> dt(t_s.size() - 1);
  for (size_t k = 0; k + 1 < t_s.size(); ++k) dt[k] = t_s[k + 1] - t_s[k];
  const size_t mid = dt.size() / 2;
  std::nth_element(dt.begin(), dt.begin() + mid, dt.end());
  const double upper = dt[mid];
  if (dt.size() % 2 == 1) return upper;
  // Even count: the lower middle is the largest of the elements before mid.
  const double lower = *std::max_element(dt.begin(), dt.begin() + mid);
  return 0.5 * (lower + upper);
}

Coverage FindCoverage(const std::vector<double>& t_s, double t, double max_gap_s) {
  Coverage c;
  if (t_s.empty() || !(t >= t_s.front())) {
    c.kind = Coverage::Kind::kBefore;
    return c;
  }
  if (t > t_s.back()) {
    c.kind = Coverage::Kind::kAfter;
    return c;
  }
  // The first sample after t; the one before it is at or before t (t >= front).
  const auto after = std::upper_bound(t_s.begin(), t_s.end(), t);
  c.lower = static_cast<int>(after - t_s.begin()) - 1;
  if (after == t_s.end() || t_s[c.lower] == t) return c;  // on a sample: inside
  const double interval = *after - t_s[c.lower];
  if (interval > max_gap_s) {
    c.kind = Coverage::Kind::kInGap;
    c.gap_s = interval;
  }
  return c;
}

int IntervalIndex(const std::vector<double>& t_s, double t) {
  const int n = static_cast<int>(t_s.size());
  const int after =
      static_cast<int>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
  return std::clamp(after - 1, 0, n - 2);
}

}  // namespace boresight
