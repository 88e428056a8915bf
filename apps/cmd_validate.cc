// `boresight validate --dataset=DIR`: reads an image set strictly (DATASET.md) and
// prints what it holds. Bad data: the reader's one-line "path:line: expected ...,
// found ..." on stderr and exit 1; a good set: a readable summary on stdout, exit 0.
#include <gflags/gflags.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "ba/model/image_set.h"
#include "ba/model/summary.h"
#include "ba/model/units.h"
#include "io/image_set_io.h"


namespace boresight::app {
namespace {

std::string Fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

std::string Number(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", value);
  return buf;
}

void Print(const std::string& dataset, const ImageSetSummary& s, std::ostream& out) {
  out << "image set " << dataset << ": OK\n";
  out << "cameras: " << s.cameras.size() << "\n";
  for (const CameraSummary& c : s.cameras) {
    out << "  " << c.id << ": focal " << Number(c.focal_m) << " m, pixel "
        << Number(c.pixel_m * 1e6) << " um, sensor " << c.cols << " x " << c.rows
        << " px\n";
  }
  out << "images: " << s.num_images << " (" << s.num_inertial_attitude
      << " with inertial attitude C_IE, " << s.num_earth_fixed_attitude
      << " with Earth-fixed C_JE)\n";
  if (s.num_images > 0) {
    out << "  time: " << s.first_t_utc << " to " << s.last_t_utc << " ("
        << Fixed(s.time_span_s, 3) << " s)\n";
  }
  if (s.off_nadir_error.empty()) {
    out << "  off-nadir angle: " << Fixed(s.off_nadir_min_rad * kRadToDeg, 3) << " to "
        << Fixed(s.off_nadir_max_rad * kRadToDeg, 3) << " deg\n";
  } else {
    out << "  off-nadir angle: not available (" << s.off_nadir_error << ")\n";
  }
  out << "points: " << s.num_control + s.num_check + s.num_object << " (" << s.num_control
      << " control, " << s.num_check << " check, " << s.num_object << " object, of which "
      << s.num_objects_with_position << " with an initial position)\n";
  out << "observations: " << s.num_observations << "; per image min "
      << s.observations_per_image.min << ", median " << Number(s.observations_per_image.median)
      << ", max " << s.observations_per_image.max << "\n";
  out << "points seen in fewer than two images: " << s.num_points_in_fewer_than_two_images;
  if (!s.points_in_fewer_than_two_images.empty()) {
    out << " (";
    for (size_t i = 0; i < s.points_in_fewer_than_two_images.size(); ++i)
      out << (i ? ", " : "") << s.points_in_fewer_than_two_images[i];
    if (s.num_points_in_fewer_than_two_images >
        static_cast<int>(s.points_in_fewer_than_two_images.size()))
      out << ", ...";
    out << ")";
  }
  out << "\n";
  if (s.eop_present) {
    out << "eop.csv: " << s.eop_rows << " rows, " << s.eop_first_date << " to "
        << s.eop_last_date << "\n";
  } else {
    out << "eop.csv: absent (UT1-UTC and polar motion taken as zero)\n";
  }
  out << "truth/: " << (s.truth_present ? "present" : "absent") << "\n";
}

int RunValidate() {
  if (FLAGS_dataset.empty()) return UsageError("validate", "missing --dataset=DIR");
  ImageSet set;
  std::string error;
  if (!io::ReadImageSet(FLAGS_dataset, &set, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  Print(FLAGS_dataset, Summarize(set), std::cout);
  return kExitOk;
}

const Registrar kRegistrar({
    .name = "validate",
    .summary = "check an image set strictly and print a summary of it",
    .usage = "boresight validate --dataset=DIR",
    .flag_files = {"apps/cmd_validate.cc"},
    .common_flags = {"dataset"},
    .run = RunValidate,
});

}  // namespace
}  // namespace boresight::app
