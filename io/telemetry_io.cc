// The stream files row by row: time first (ISO with Z, strictly increasing, inside
// eop.csv for an inertial attitude), then the values with their physical ranges, so
// that the first problem is reported as one line with its file, line and column.
#include "io/telemetry_io.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "ba/geometry/utc_time.h"
#include "io/csv_table.h"
#include "io/csv_writer.h"
#include "io/field_readers.h"
#include "io/number_format.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

const std::array<const char*, 3> kSigmaStColumns = {
    "sigma_st1_arcsec", "sigma_st2_arcsec", "sigma_st3_arcsec"};
const std::array<const char*, 3> kPositionColumns = {"x_m", "y_m", "z_m"};
const std::array<const char*, 3> kVelocityColumns = {"vx_mps", "vy_mps", "vz_mps"};
const std::array<const char*, 3> kGmSigmaColumns = {
    "gm_sigma1_arcsec", "gm_sigma2_arcsec", "gm_sigma3_arcsec"};

// A number of `column` that passed its rule, refused above `max` (the ceiling's reason in
// `why`, with the unit).
bool AtMost(const CsvRow& row, const std::string& column, double value, double max,
            const std::string& why, std::string* error) {
  if (value <= max) return true;
  *error = row.ColumnError(column, "a number <= " + FormatNumber(max) + " (" + why + ")",
                           Quote(row.Text(column)));
  return false;
}

// The previous sample's time, for the strictly-increasing check.
struct PreviousTime {
  int line = 0;  // 0: no previous sample
  std::string t_utc;
  UtcTime time;
};

// t_utc of a sample: ISO 8601 with Z, after the previous sample's. A repeated time is
// refused like a time going backwards: an interpolant through two values at one time
// has no meaning, and a second sample cannot be told from a replay.
bool ReadSampleTime(const CsvRow& row, PreviousTime* previous, std::string* t_utc,
                    UtcTime* time, std::string* error) {
  *t_utc = std::string(row.Text("t_utc"));
  std::string why;
  if (!ParseIsoUtc(*t_utc, time, &why)) {
    *error = row.ColumnMessage("t_utc", why);  // why: "expected ..., found ..."
    return false;
  }
  if (previous->line > 0) {
    const double dt = SecondsBetween(previous->time, *time);
    if (!(dt > 0.0)) {
      *error = row.ColumnError(
          "t_utc",
          "a time after line " + std::to_string(previous->line) + "'s " +
              previous->t_utc + " (samples strictly increasing in time)",
          Quote(*t_utc) + (dt == 0.0 ? ", the same time"
                                     : ", " + FormatWith("%.9g", -dt) + " s earlier"));
      return false;
    }
  }
  *previous = {row.line(), *t_utc, *time};
  return true;
}

// C_JI(t) is only known inside eop.csv (EopTable::At never extrapolates), so an
// inertial sample outside it is refused here, with its line, as images.csv does.
bool InsideEop(const CsvRow& row, const EopTable& eop, const UtcTime& time,
               std::string* error) {
  if (eop.empty()) return true;
  const double mjd = ModifiedJulianDate(time);
  const auto& rows = eop.rows();
  if (mjd >= rows.front().mjd && mjd <= rows.back().mjd) return true;
  *error = row.ColumnError(
      "t_utc",
      "a time within eop.csv (" + rows.front().date + " to " + rows.back().date + ")",
      Quote(row.Text("t_utc")));
  return false;
}

bool EnoughSamples(const CsvTable& csv, std::string* error) {
  const size_t n = csv.rows().size();
  if (n >= 2) return true;
  *error = csv.path() +
           ": expected at least 2 samples (an interpolant needs two), found " +
           (n == 0 ? std::string("only the header")
                   : "1 (line " + std::to_string(csv.rows().front().line()) + ")");
  return false;
}

bool Finish(const CsvWriter& out, const std::string& path, std::string* error) {
  if (!out.ok()) {
    *error = out.error();
    return false;
  }
  return WriteTextFile(path, out.content(), error);
}

// A sample built in memory may carry only the parsed time: 9 decimals (1 ns) then, as
// images.csv does.
std::string TimeText(const std::string& t_utc, const UtcTime& time) {
  return t_utc.empty() ? FormatIsoUtc(time, 9) : t_utc;
}

}  // namespace

bool ReadAttitudeCsv(const std::string& path, const EopTable& eop, AttitudeStream* stream,
                     std::string* error) {
  CsvSchema schema{
      "attitude.csv",
      {"t_utc"},
      {"qw_ie", "qx_ie", "qy_ie", "qz_ie", "qw_je", "qx_je", "qy_je", "qz_je"}};
  schema.required.insert(schema.required.end(), kSigmaStColumns.begin(),
                         kSigmaStColumns.end());
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::array<std::string, 4> q_columns;
  *stream = AttitudeStream{};
  if (!ReadAttitudeColumns(csv, &q_columns, &stream->frame, error)) return false;

  PreviousTime previous;
  for (const CsvRow& row : csv.rows()) {
    AttitudeSample s;
    if (!ReadSampleTime(row, &previous, &s.t_utc, &s.time, error) ||
        (stream->frame == AttitudeFrame::kInertial &&
         !InsideEop(row, eop, s.time, error)) ||
        !ReadUnitQuaternion(row, q_columns, &s.q, error))
      return false;
    // q and -q are the same rotation, and star trackers may output either. Interpolating
    // between samples on opposite hemispheres would go the long way round (through a
    // rotation of up to 2 pi), so each sample is put in the hemisphere of the previous
    // one: the same data, not an error.
    if (!stream->samples.empty() && stream->samples.back().q.dot(s.q) < 0.0)
      s.q.coeffs() = -s.q.coeffs();
    for (int i = 0; i < 3; ++i) {
      if (!ReadSigma(row, kSigmaStColumns[i], kMaxSigmaAttitudeArcsec,
                     "arcsec: a sigma above 1 deg is no star tracker's", &s.sigma_st_arcsec[i],
                     error))
        return false;
    }
    stream->samples.push_back(std::move(s));
  }
  return EnoughSamples(csv, error);
}

bool ReadEphemerisCsv(const std::string& path, EphemerisStream* stream,
                      std::string* error) {
  CsvSchema schema{"ephemeris.csv", {"t_utc"}, {}};
  schema.required.insert(schema.required.end(), kPositionColumns.begin(),
                         kPositionColumns.end());
  schema.required.push_back("sigma_pos_m");
  schema.optional.assign(kVelocityColumns.begin(), kVelocityColumns.end());
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  *stream = EphemerisStream{};
  int velocity_columns = 0;
  for (const char* c : kVelocityColumns) velocity_columns += csv.Has(c);
  if (velocity_columns != 0 && velocity_columns != 3) {
    for (const char* c : kVelocityColumns) {
      if (!csv.Has(c)) {
        *error = csv.HeaderError(std::string("column ") + c +
                                     " (the velocity columns vx_mps, vy_mps, vz_mps come "
                                     "all three or none)",
                                 "no such column");
        return false;
      }
    }
  }
  stream->has_velocity = velocity_columns == 3;

  PreviousTime previous;
  for (const CsvRow& row : csv.rows()) {
    EphemerisSample s;
    if (!ReadSampleTime(row, &previous, &s.t_utc, &s.time, error)) return false;
    for (int i = 0; i < 3; ++i)
      if (!row.Number(kPositionColumns[i], NumberRule::kAny, &s.position_m[i], error))
        return false;
    if (!CheckSpacecraftRadius(row, s.position_m, error)) return false;
    if (stream->has_velocity) {
      for (int i = 0; i < 3; ++i)
        if (!row.Number(kVelocityColumns[i], NumberRule::kAny, &s.velocity_mps[i], error))
          return false;
      const double speed = s.velocity_mps.norm();
      if (!(speed < kMaxSpeedMps)) {
        *error = row.RowError(
            "a velocity vx_mps, vy_mps, vz_mps below 12000 m/s (faster than escape speed "
            "near the Earth: a unit mistake)",
            "speed " + FormatWith("%.3f", speed) + " m/s");
        return false;
      }
    }
    if (!ReadSigma(row, "sigma_pos_m", kMaxSigmaPosM,
                   "m: a position sigma above 10 km is no GPS or orbit fit's", &s.sigma_pos_m,
                   error))
      return false;
    stream->samples.push_back(std::move(s));
  }
  return EnoughSamples(csv, error);
}

bool ReadAttitudeNoiseCsv(const std::string& path, AttitudeNoise* noise,
                          std::string* error) {
  CsvSchema schema{"attitude_noise.csv", {}, {}};
  schema.required.assign(kGmSigmaColumns.begin(), kGmSigmaColumns.end());
  schema.required.push_back("gm_tau_s");
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  if (csv.rows().empty()) {
    *error = path +
             ": expected one row (gm_sigma1_arcsec, gm_sigma2_arcsec, "
             "gm_sigma3_arcsec, gm_tau_s), found only the header";
    return false;
  }
  if (csv.rows().size() > 1) {
    *error = csv.rows()[1].RowError(
        "one row (the correlated error of the one attitude stream)",
        "a second (the first on line " + std::to_string(csv.rows()[0].line()) + ")");
    return false;
  }
  const CsvRow& row = csv.rows().front();
  *noise = AttitudeNoise{};
  for (int i = 0; i < 3; ++i) {
    if (!row.Number(kGmSigmaColumns[i], NumberRule::kNonNegative,
                    &noise->gm_sigma_arcsec[i], error) ||
        !AtMost(row, kGmSigmaColumns[i], noise->gm_sigma_arcsec[i],
                kMaxSigmaAttitudeArcsec,
                "arcsec: a sigma above 1 deg is no star tracker's", error))
      return false;
  }
  return row.Number("gm_tau_s", NumberRule::kPositive, &noise->gm_tau_s, error);
}

bool ReadTelemetry(const std::string& dir, const EopTable& eop,
                   std::optional<Telemetry>* telemetry, std::string* error) {
  namespace fs = std::filesystem;
  telemetry->reset();
  const std::string attitude_path = JoinPath(dir, "attitude.csv");
  const std::string ephemeris_path = JoinPath(dir, "ephemeris.csv");
  const std::string noise_path = JoinPath(dir, "attitude_noise.csv");
  std::error_code ec;
  const bool has_attitude = fs::exists(attitude_path, ec);
  const bool has_ephemeris = fs::exists(ephemeris_path, ec);
  const bool has_noise = fs::exists(noise_path, ec);
  if (!has_attitude && !has_ephemeris) {
    if (!has_noise) return true;
    *error = noise_path +
             ": expected attitude.csv and ephemeris.csv beside "
             "attitude_noise.csv (it describes the attitude stream's error), "
             "found neither";
    return false;
  }
  // One stream alone cannot give a pose, and taking the other from images.csv would
  // mix two sources of one exposure's geometry.
  if (!has_ephemeris || !has_attitude) {
    const std::string& missing = has_ephemeris ? attitude_path : ephemeris_path;
    *error = missing + ": expected file " +
             (has_ephemeris ? "attitude.csv" : "ephemeris.csv") + " (" +
             (has_ephemeris ? "ephemeris.csv" : "attitude.csv") +
             " is given: the streams come as a pair), found nothing";
    return false;
  }
  Telemetry t;
  if (!ReadAttitudeCsv(attitude_path, eop, &t.attitude, error) ||
      !ReadEphemerisCsv(ephemeris_path, &t.ephemeris, error))
    return false;
  if (has_noise) {
    AttitudeNoise noise;
    if (!ReadAttitudeNoiseCsv(noise_path, &noise, error)) return false;
    t.noise = noise;
  }
  *telemetry = std::move(t);
  return true;
}

bool WriteAttitudeCsv(const AttitudeStream& stream, const std::string& path,
                      std::string* error) {
  const std::string q = stream.frame == AttitudeFrame::kInertial ? "_ie" : "_je";
  CsvWriter out(path, {"t_utc", "qw" + q, "qx" + q, "qy" + q, "qz" + q,
                       kSigmaStColumns[0], kSigmaStColumns[1], kSigmaStColumns[2]});
  for (const AttitudeSample& s : stream.samples) {
    out.Text(TimeText(s.t_utc, s.time));
    for (const double c : {s.q.w(), s.q.x(), s.q.y(), s.q.z()}) out.Number(c);
    for (int i = 0; i < 3; ++i) out.Number(s.sigma_st_arcsec[i]);
    out.EndRow();
  }
  return Finish(out, path, error);
}

bool WriteEphemerisCsv(const EphemerisStream& stream, const std::string& path,
                       std::string* error) {
  std::vector<std::string> columns{"t_utc"};
  columns.insert(columns.end(), kPositionColumns.begin(), kPositionColumns.end());
  if (stream.has_velocity)
    columns.insert(columns.end(), kVelocityColumns.begin(), kVelocityColumns.end());
  columns.push_back("sigma_pos_m");
  CsvWriter out(path, columns);
  for (const EphemerisSample& s : stream.samples) {
    out.Text(TimeText(s.t_utc, s.time));
    for (int i = 0; i < 3; ++i) out.Number(s.position_m[i]);
    if (stream.has_velocity)
      for (int i = 0; i < 3; ++i) out.Number(s.velocity_mps[i]);
    out.Number(s.sigma_pos_m);
    out.EndRow();
  }
  return Finish(out, path, error);
}

bool WriteAttitudeNoiseCsv(const AttitudeNoise& noise, const std::string& path,
                           std::string* error) {
  CsvWriter out(path,
                {kGmSigmaColumns[0], kGmSigmaColumns[1], kGmSigmaColumns[2], "gm_tau_s"});
  for (int i = 0; i < 3; ++i) out.Number(noise.gm_sigma_arcsec[i]);
  out.Number(noise.gm_tau_s);
  out.EndRow();
  return Finish(out, path, error);
}

bool WriteTelemetry(const Telemetry& telemetry, const std::string& dir,
                    std::string* error) {
  if (!WriteAttitudeCsv(telemetry.attitude, JoinPath(dir, "attitude.csv"), error) ||
      !WriteEphemerisCsv(telemetry.ephemeris, JoinPath(dir, "ephemeris.csv"), error))
    return false;
  return !telemetry.noise.has_value() ||
         WriteAttitudeNoiseCsv(*telemetry.noise, JoinPath(dir, "attitude_noise.csv"),
                               error);
}

}  // namespace boresight::io
