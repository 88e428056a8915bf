// The input columns of a points.csv row (point_id, role, lat_deg, lon_deg, h_m,
// sigma_e_m, sigma_n_m, sigma_u_m), written the same way by the image-set writer and by
// the outputs that extend the schema (calibrate, georef, adjust).
#ifndef BORESIGHT_IO_POINT_FIELDS_H_
#define BORESIGHT_IO_POINT_FIELDS_H_

#include <string>
#include <vector>

#include "ba/model/image_set.h"
#include "io/csv_writer.h"

namespace boresight::io {

// The column names, in order.
std::vector<std::string> PointInputColumns();

// Writes those fields of `point` into the current row of `out` (no EndRow).
void WritePointInputFields(const Point& point, CsvWriter* out);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_POINT_FIELDS_H_
