// The telemetry stream files of an image set (FLIGHT-DATA.md "Telemetry streams"):
// attitude.csv (star-tracker samples), ephemeris.csv (GPS/orbit samples) and the
// optional attitude_noise.csv (one Gauss-Markov row). Read as strictly as the other
// files ("path:line: [column c: ]expected ..., found ..."), written with the shortest
// round-trip numbers so that read(write(streams)) is exact. Accepted ranges:
// docs/format.md.
#ifndef BORESIGHT_IO_TELEMETRY_IO_H_
#define BORESIGHT_IO_TELEMETRY_IO_H_

#include <optional>
#include <string>

#include "ba/geometry/earth_orientation.h"
#include "ba/model/telemetry.h"

namespace boresight::io {

// The physical ranges of the values (kMinOrbitRadiusM ...) are io/field_readers.h's,
// shared with images.csv.
constexpr double kMaxSpeedMps = 12000.0;  // above escape speed near the Earth

// attitude.csv at `path`. With an inertial (_ie) stream and a non-empty `eop`, every
// sample time must lie within the table (C_JI is never extrapolated).
bool ReadAttitudeCsv(const std::string& path, const EopTable& eop, AttitudeStream* stream,
                     std::string* error);
// ephemeris.csv at `path`.
bool ReadEphemerisCsv(const std::string& path, EphemerisStream* stream,
                      std::string* error);
// attitude_noise.csv at `path`: exactly one row.
bool ReadAttitudeNoiseCsv(const std::string& path, AttitudeNoise* noise,
                          std::string* error);

// The streams of the set in `dir`: std::nullopt when neither attitude.csv nor
// ephemeris.csv is there (and no attitude_noise.csv); refused when one comes without
// the other, or attitude_noise.csv without both.
bool ReadTelemetry(const std::string& dir, const EopTable& eop,
                   std::optional<Telemetry>* telemetry, std::string* error);

bool WriteAttitudeCsv(const AttitudeStream& stream, const std::string& path,
                      std::string* error);
bool WriteEphemerisCsv(const EphemerisStream& stream, const std::string& path,
                       std::string* error);
bool WriteAttitudeNoiseCsv(const AttitudeNoise& noise, const std::string& path,
                           std::string* error);
// attitude.csv, ephemeris.csv and (when telemetry.noise is set) attitude_noise.csv into
// the existing directory `dir`.
bool WriteTelemetry(const Telemetry& telemetry, const std::string& dir,
                    std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_TELEMETRY_IO_H_
