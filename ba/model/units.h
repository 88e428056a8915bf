// Unit conversions for the io/ and report boundaries. Inside the tool: rad, m, px, s.
#ifndef BORESIGHT_BA_MODEL_UNITS_H_
#define BORESIGHT_BA_MODEL_UNITS_H_

#include <cmath>

namespace boresight {

constexpr double kPi = M_PI;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kArcsecToRad = kPi / (180.0 * 3600.0);
constexpr double kRadToArcsec = 180.0 * 3600.0 / kPi;
constexpr double kArcminToRad = kPi / (180.0 * 60.0);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_UNITS_H_
