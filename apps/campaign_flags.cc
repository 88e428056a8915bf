// The campaign flags (see campaign_flags.h); ranges in apps/flag_ranges.cc.
#include "apps/campaign_flags.h"

#include <gflags/gflags.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "ba/model/units.h"

DEFINE_int32(campaign_passes, 1,
             "a campaign: this many passes of the scenario (1 = the one pass), each with "
             "its own error draws, merged into one set (ids prefixed P01-, P02-, ...)");
DEFINE_double(campaign_days, 0.0,
              "days from the campaign's first pass to its last (passes evenly spread, "
              "at least 0.01 day apart)");
DEFINE_string(campaign_sites, "",
              "targets of the passes, 'lat,lon;lat,lon;...' in deg, pass p over site p "
              "mod n (empty: --target_lat_deg/--target_lon_deg for every pass)");
DEFINE_bool(campaign_alternate, true,
            "odd passes fly the other way (ascending vs descending), so one site gives "
            "two arguments of latitude");

namespace boresight::app {
namespace {

bool ParseNumber(const std::string& text, double* value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

}  // namespace

bool CampaignFromFlags(CampaignOptions* c, std::string* why) {
  *c = CampaignOptions{};
  c->passes = FLAGS_campaign_passes;
  c->span_days = FLAGS_campaign_days;
  c->alternate_direction = FLAGS_campaign_alternate;
  if (!FLAGS_campaign_sites.empty()) {
    std::istringstream sites(FLAGS_campaign_sites);
    std::string site;
    while (std::getline(sites, site, ';')) {
      const size_t comma = site.find(',');
      double lat = 0.0, lon = 0.0;
      if (comma == std::string::npos || !ParseNumber(site.substr(0, comma), &lat) ||
          !ParseNumber(site.substr(comma + 1), &lon) || !(lat >= -89.0 && lat <= 89.0) ||
          !(lon >= -180.0 && lon <= 360.0)) {
        *why =
            "--campaign_sites: expected 'lat,lon' in deg (lat within 89, lon -180 to "
            "360), found '" +
            site + "'";
        return false;
      }
      c->sites.push_back(Geodetic{lat * kDegToRad, lon * kDegToRad, 0.0});
    }
  }
  if (!c->IsValid(why)) {
    *why = "--" + *why;
    return false;
  }
  return true;
}

bool IsCampaign(const CampaignOptions& c) { return c.passes > 1 || !c.sites.empty(); }

}  // namespace boresight::app
