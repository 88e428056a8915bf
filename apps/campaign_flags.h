// A campaign of many passes as flags (ba/sim/campaign.h), for `simulate`: the number of
// passes, the days they span, the sites they fly over and whether they alternate
// direction.
#ifndef BORESIGHT_APPS_CAMPAIGN_FLAGS_H_
#define BORESIGHT_APPS_CAMPAIGN_FLAGS_H_

#include <string>

#include "ba/sim/campaign.h"

namespace boresight::app {

// The campaign the flags describe. False with *why naming the flag.
bool CampaignFromFlags(CampaignOptions* campaign, std::string* why);

// Whether the flags ask for more than the scenario's one pass over its target.
bool IsCampaign(const CampaignOptions& campaign);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_CAMPAIGN_FLAGS_H_
