// Which reading of a set's attitude quaternions and time tags fits its control points:
// each hypothesis (scalar first or last, the quaternion or its inverse, times in UTC or
// GPS time or TAI) rewrites a copy of the set, and is scored by the pixel residuals of
// the control markers projected with theta = 0 (the model C_EK*) from each exposure.
// A wrong reading misses by degrees, a boresight error by arc-minutes at most.
#ifndef BORESIGHT_BA_MODEL_CONVENTION_DIAGNOSIS_H_
#define BORESIGHT_BA_MODEL_CONVENTION_DIAGNOSIS_H_

#include <string>
#include <vector>

#include "ba/model/image_set.h"

namespace boresight {

// How the file's four quaternion columns (read as w, x, y, z) map to the rotation.
// Only four readings give different rotations (q and -q are one rotation): the order
// of the scalar, and the quaternion or its conjugate. Which source convention lands on
// which reading is in docs/flight-data.md (a JPL attitude quaternion of the
// inertial-to-body matrix, e.g., is "scalar last").
enum class QuaternionReading {
  kAsWritten,         // w, x, y, z of the matrix the columns name (C_IE, C_JE), Hamilton
  kScalarLast,        // the columns hold x, y, z, w
  kInverse,           // w, x, y, z of the conjugate (the inverse matrix)
  kScalarLastInverse  // x, y, z, w of the conjugate
};

// Which time scale the t_utc columns (images, attitude.csv, ephemeris.csv) really hold.
// Shifting every tag together only turns the Earth under an inertial attitude (18 s is
// 4.5 arcmin), which a boresight error of that size mimics: see time_told_apart.
enum class TimeScaleReading {
  kUtc,  // as docs/format.md says
  kGps,  // every tag GPS time: UTC + (TAI - UTC) - 19 s, 18 s ahead since 2017
  kTai,  // every tag TAI: UTC + 37 s since 2017
  // Telemetry sets: one side's tags GPS time, the other's UTC (an 18 s offset between
  // the camera's clock and the streams, 135 km of orbit).
  kStreamsGps,  // attitude.csv and ephemeris.csv in GPS time, images.csv in UTC
  kImagesGps    // images.csv in GPS time, the streams in UTC
};

struct ConventionHypothesis {
  QuaternionReading quaternion = QuaternionReading::kAsWritten;
  TimeScaleReading time = TimeScaleReading::kUtc;
  std::string name;  // e.g. "scalar last (x, y, z, w), times GPS"

  // Control observations projected in front of the camera, and behind it (or failed).
  int n_projected = 0;
  int n_not_projected = 0;
  double rms_px = 0.0;     // RMS over projected observations of |predicted - measured|
  double median_px = 0.0;  // median of the same
  std::string error;       // the exposures could not be formed (outside eop.csv ...)
};

struct ConventionDiagnosis {
  std::vector<ConventionHypothesis> hypotheses;  // every reading, as enumerated
  int best = -1;            // index of the best fit (fewest not projected, then RMS)
  bool time_enters = true;  // false: C_JE poses from images.csv (time changes nothing)
  // Whether the best reading's time scale beats the same quaternion reading's other
  // whole-set time scales by a factor of kTimeMargin in RMS; false: the data do not tell
  // the time scale, whatever the best line says.
  bool time_told_apart = true;
};

constexpr double kTimeMargin = 3.0;

// Fills *diagnosis for `set` (at least one control observation needed; the caller
// says so otherwise). The set is not changed.
ConventionDiagnosis DiagnoseConventions(const ImageSet& set);

// The set as `quaternion` and `time` read it: what DiagnoseConventions scores.
ImageSet ReadAs(const ImageSet& set, QuaternionReading quaternion, TimeScaleReading time);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_CONVENTION_DIAGNOSIS_H_
