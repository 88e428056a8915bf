// The measured pose of each exposure of a telemetry set (FLIGHT-DATA.md "Telemetry
// streams"): the attitude and ephemeris streams interpolated (ba/telemetry/) at the
// exposure epoch t_utc + time_offset_s, turned to the Earth-fixed frame, with their
// motion (for a clock correction) and the samples' weights in their errors (for the
// sigmas, and for the correlation of exposures that share samples).
#ifndef BORESIGHT_BA_MODEL_TELEMETRY_EXPOSURE_H_
#define BORESIGHT_BA_MODEL_TELEMETRY_EXPOSURE_H_

#include <string>
#include <vector>

#include "ba/model/exposure.h"
#include "ba/model/image_set.h"

namespace boresight {

// Requires set.telemetry. An exposure before or after a stream, or in a sample interval
// longer than Telemetry::max_gap_s (0: 5 median intervals of that stream), is refused
// with its image id and epoch; extrapolation is never done. The sigmas are those of the
// interpolated values given independent sample errors: attitude sqrt(diag(sum W Sigma_k
// W^T)), position sqrt(sum w_k^2 sigma_k^2).
bool TelemetryExposures(const ImageSet& set, std::vector<Exposure>* exposures,
                        std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_TELEMETRY_EXPOSURE_H_
