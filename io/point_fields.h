// The input columns of a points.csv row (point_id, role, lat_deg, lon_deg, h_m,
// sigma_e_m, sigma_n_m, sigma_u_m; for a set with crs.txt x_crs, y_crs, h_crs in place
// of the three WGS 84 ones), written the same way by the image-set writer and by the
// outputs that extend the schema (calibrate, georef, adjust).
#ifndef BORESIGHT_IO_POINT_FIELDS_H_
#define BORESIGHT_IO_POINT_FIELDS_H_

#include <string>
#include <vector>

#include "ba/model/image_set.h"
#include "io/csv_writer.h"

namespace boresight::io {

// The column names, in order; `crs`: the set has crs.txt.
std::vector<std::string> PointInputColumns(bool crs = false);

// Writes those fields of `point` into the current row of `out` (no EndRow).
void WritePointInputFields(const Point& point, CsvWriter* out, bool crs = false);

// An output of a crs.txt set gives its points in both systems: lat_deg, lon_deg, h_m
// (the WGS 84 conversion) after the input columns.
void WritePointWgs84Fields(const Point& point, CsvWriter* out);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_POINT_FIELDS_H_
