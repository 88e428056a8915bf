// h_m is the WGS 84 conversion of h_crs made on read: their difference is the vertical
// part of the transformation at each point, with no second PROJ call per point.
#include "io/crs_summary.h"

#include <algorithm>
#include <memory>

#include "io/crs_transform.h"
#include "io/number_format.h"

namespace boresight::io {

bool CrsSummaryText(const ImageSet& set, std::string* text, std::string* error) {
  text->clear();
  if (set.crs.empty()) return true;
  const std::unique_ptr<CrsTransform> crs = CrsTransform::Create(set.crs, "", error);
  if (!crs) return false;
  *text = "reference systems: points.csv in crs.txt '" + set.crs + "' (" + crs->name() +
          "), converted to WGS 84 (EPSG:4979) by '" + crs->operation() + "'; " +
          (crs->has_vertical() ? "h_crs is a height of its vertical system"
                               : "h_crs is an ellipsoidal height (no vertical system)") +
          "\n";
  double lo = 0, hi = 0;
  int n = 0;
  for (const Point& p : set.points) {
    if (!p.crs_xyh) continue;
    const double d = p.h_m - p.crs_xyh->z();
    lo = n == 0 ? d : std::min(lo, d);
    hi = n == 0 ? d : std::max(hi, d);
    ++n;
  }
  if (n == 0)
    *text += "  geoid undulation (h_m - h_crs): no point with a position\n";
  else
    *text += "  geoid undulation (h_m - h_crs) at the " + std::to_string(n) +
             " point(s) with a position: " + FormatWith("%.3f", lo) + " to " +
             FormatWith("%.3f", hi) + " m\n";
  return true;
}

}  // namespace boresight::io
