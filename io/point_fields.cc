// Empty position fields for objects without an initial approximation; sigmas as read.
#include "io/point_fields.h"

namespace boresight::io {

std::vector<std::string> PointInputColumns(bool crs) {
  if (crs)
    return {"point_id", "role",      "x_crs",     "y_crs",
            "h_crs",    "sigma_e_m", "sigma_n_m", "sigma_u_m"};
  return {"point_id", "role",      "lat_deg",   "lon_deg",
          "h_m",      "sigma_e_m", "sigma_n_m", "sigma_u_m"};
}

void WritePointWgs84Fields(const Point& p, CsvWriter* out) {
  if (p.has_position) {
    out->Number(p.lat_deg);
    out->Number(p.lon_deg);
    out->Number(p.h_m);
  } else {
    out->Empty();
    out->Empty();
    out->Empty();
  }
}

void WritePointInputFields(const Point& p, CsvWriter* out, bool crs) {
  out->Id(p.id);
  out->Text(PointRoleName(p.role));
  if (!crs) {
    WritePointWgs84Fields(p, out);
  } else if (p.has_position && p.crs_xyh) {
    for (int i = 0; i < 3; ++i) out->Number((*p.crs_xyh)[i]);
  } else {
    out->Empty();
    out->Empty();
    out->Empty();
  }
  out->OptionalNumber(p.sigma_e_m);
  out->OptionalNumber(p.sigma_n_m);
  out->OptionalNumber(p.sigma_u_m);
}

}  // namespace boresight::io
