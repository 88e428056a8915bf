// A calibration campaign of many passes (FLIGHT-DATA.md "Boresight that changes over
// time"): the scenario's pass repeated over days and sites, one camera throughout, each
// pass with its own star-tracker, GPS, pointing and catalogue draws (error_pass = pass
// number), merged into one image set whose images and points are prefixed by the pass
// ("P01-I01", "P01-M1"). The true theta of every exposure follows the scenario's theta
// model from the campaign's first exposure. Images.csv poses only.
#ifndef BORESIGHT_BA_SIM_CAMPAIGN_H_
#define BORESIGHT_BA_SIM_CAMPAIGN_H_

#include <cstdint>
#include <string>
#include <vector>

#include "ba/geometry/wgs84.h"
#include "ba/model/image_set.h"
#include "ba/sim/scenario.h"
#include "ba/sim/simulator.h"

namespace boresight {

struct CampaignOptions {
  int passes = 1;          // >= 1; 1 is the scenario's one pass (ids unprefixed)
  double span_days = 0.0;  // first to last pass, passes evenly spread; >= 0
  // Targets: pass p over sites[p % n] (its marker layout moved there); empty: the
  // scenario's target for every pass.
  std::vector<Geodetic> sites;
  // Odd passes fly the other way (ascending vs descending): over one site the argument
  // of latitude then takes two values, lat and 180 deg - lat, instead of one.
  bool alternate_direction = true;

  bool IsValid(std::string* why) const;
};

struct CampaignReport {
  SimTruth truth;  // merged: per image and per point of the campaign's set
  std::vector<int> pass_of_image;
  int n_observed = 0, n_off_sensor = 0, n_behind = 0;
};

// Simulates the campaign for (seed, run) into *out (with truth/ when the scenario has
// it). A single pass (passes = 1, no sites) is Simulate's set bit for bit. False with
// *error naming the pass when one cannot be built.
bool SimulateCampaign(const ScenarioOptions& scenario, const CampaignOptions& campaign,
                      uint64_t seed, int run, ImageSet* out, std::string* error,
                      CampaignReport* report = nullptr);

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_CAMPAIGN_H_
