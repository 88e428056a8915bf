// The campaign: passes simulated one by one and merged (see campaign.h).
#include "ba/sim/campaign.h"

#include <cmath>
#include <cstdio>

#include "ba/geometry/utc_time.h"

namespace boresight {
namespace {

std::string PassPrefix(int pass, int passes) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), passes < 100 ? "P%02d-" : "P%04d-", pass + 1);
  return buf;
}

// Appends pass `pass`'s set and truth to the campaign's, ids prefixed.
void AppendPass(const ImageSet& set, const SimulationReport& r, const std::string& prefix,
                int pass, ImageSet* out, CampaignReport* report) {
  const int image0 = static_cast<int>(out->images.size());
  const int point0 = static_cast<int>(out->points.size());
  const int observation0 = static_cast<int>(out->observations.size());
  for (Image image : set.images) {
    image.id = prefix + image.id;
    out->images.push_back(image);
    report->pass_of_image.push_back(pass);
  }
  for (Point point : set.points) {
    point.id = prefix + point.id;
    out->points.push_back(point);
  }
  for (Observation obs : set.observations) {
    obs.image_id = prefix + obs.image_id;
    obs.point_id = prefix + obs.point_id;
    obs.image += image0;
    obs.point += point0;
    out->observations.push_back(obs);
  }
  if (set.truth) {
    Truth& truth = *out->truth;
    for (Truth::PointTruth p : set.truth->points) {
      p.point_id = prefix + p.point_id;
      truth.points.push_back(p);
    }
    for (Truth::ImageTruth t : set.truth->images) {
      t.image_id = prefix + t.image_id;
      truth.images.push_back(t);
    }
  }
  SimTruth& t = report->truth;
  auto append = [](auto* to, const auto& from) {
    to->insert(to->end(), from.begin(), from.end());
  };
  append(&t.point_position_j, r.truth.point_position_j);
  append(&t.image_position_j, r.truth.image_position_j);
  append(&t.image_c_je, r.truth.image_c_je);
  append(&t.image_c_ji, r.truth.image_c_ji);
  append(&t.image_theta_rad, r.truth.image_theta_rad);
  append(&t.image_c_ek, r.truth.image_c_ek);
  append(&t.image_days, r.truth.image_days);
  append(&t.image_u_rad, r.truth.image_u_rad);
  append(&t.star_tracker_error_rad, r.truth.star_tracker_error_rad);
  append(&t.gps_error_m, r.truth.gps_error_m);
  append(&t.pointing_error_en_m, r.truth.pointing_error_en_m);
  append(&t.catalogue_error_enu_m, r.truth.catalogue_error_enu_m);
  for (int k : r.truth.outlier_observations)
    t.outlier_observations.push_back(observation0 + k);
  report->n_observed += r.n_observed;
  report->n_off_sensor += r.n_off_sensor;
  report->n_behind += r.n_behind;
}

}  // namespace

bool CampaignOptions::IsValid(std::string* why) const {
  if (!(passes >= 1 && passes <= 1000)) {
    *why = "passes: expected 1 to 1000, found " + std::to_string(passes);
    return false;
  }
  // Passes at least 0.01 day (14.4 min) apart keep them in time order (a pass lasts a
  // few minutes), so the first pass holds the campaign's first exposure, its t0.
  if (!(span_days >= 0.0 && span_days <= 3650.0) ||
      (passes > 1 && span_days / (passes - 1) < 0.01)) {
    char buf[200];
    std::snprintf(
        buf, sizeof(buf),
        "campaign_days: expected 0.01 day or more between passes and at most 3650 "
        "days, found %g days for %d passes",
        span_days, passes);
    *why = buf;
    return false;
  }
  return true;
}

bool SimulateCampaign(const ScenarioOptions& scenario, const CampaignOptions& campaign,
                      uint64_t seed, int run, ImageSet* out, std::string* error,
                      CampaignReport* report) {
  CampaignReport local;
  CampaignReport* r = report != nullptr ? report : &local;
  *r = CampaignReport{};
  *out = ImageSet{};
  if (!campaign.IsValid(error)) return false;
  UtcTime epoch0;
  if (!ParseIsoUtc(scenario.epoch_utc, &epoch0, error)) {
    *error = "epoch_utc: " + *error;
    return false;
  }
  ScenarioOptions pass_options = scenario;
  for (int p = 0; p < campaign.passes; ++p) {
    const double day =
        campaign.passes > 1 ? p * campaign.span_days / (campaign.passes - 1) : 0.0;
    pass_options.epoch_utc = FormatIsoUtc(AddSeconds(epoch0, day * 86400.0), 6);
    if (!campaign.sites.empty())
      pass_options.target = campaign.sites[p % campaign.sites.size()];
    pass_options.ascending =
        scenario.ascending != (campaign.alternate_direction && p % 2 == 1);
    pass_options.error_pass = scenario.error_pass + static_cast<uint64_t>(p);
    ImageSet set;
    SimulationReport pass_report;
    if (!Simulate(pass_options, seed, run, &set, error, &pass_report)) {
      *error = "pass " + std::to_string(p + 1) + " (" + pass_options.epoch_utc +
               "): " + *error;
      return false;
    }
    if (campaign.passes == 1) {
      r->truth = pass_report.truth;
      r->pass_of_image.assign(set.images.size(), 0);
      r->n_observed = pass_report.n_observed;
      r->n_off_sensor = pass_report.n_off_sensor;
      r->n_behind = pass_report.n_behind;
      *out = std::move(set);
      return true;
    }
    if (p == 0) {
      // One camera for the campaign: pass 0's sensor (sized for its geometry) and its
      // first exposure as every pass's theta epoch.
      out->cameras = set.cameras;
      out->eop = set.eop;
      out->crs = set.crs;
      if (set.truth) {
        out->truth = Truth{};
        out->truth->cameras = set.truth->cameras;
        out->truth->theta_terms = set.truth->theta_terms;
      }
      // The camera's truth; the per-image and per-point vectors are appended pass by
      // pass.
      r->truth = SimTruth{};
      r->truth.theta_rad = pass_report.truth.theta_rad;
      r->truth.focal_m = pass_report.truth.focal_m;
      r->truth.interior = pass_report.truth.interior;
      r->truth.c_ek = pass_report.truth.c_ek;
      r->truth.theta_terms_rad = pass_report.truth.theta_terms_rad;
      pass_options.sensor_cols = set.cameras[0].cols;
      pass_options.sensor_rows = set.cameras[0].rows;
      const Image* first = &set.images.front();
      for (const Image& image : set.images)
        if (SecondsBetween(first->time, image.time) < 0.0) first = &image;
      if (scenario.theta_epoch_utc.empty()) pass_options.theta_epoch_utc = first->t_utc;
    }
    AppendPass(set, pass_report, PassPrefix(p, campaign.passes), p, out, r);
  }
  return true;
}

}  // namespace boresight
