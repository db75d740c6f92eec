// SPDX-License-Identifier: MIT
#include "sim/drone_estimator_profile.hpp"

namespace landloc::sim {

void apply_estimator_profile(est::EstimatorProfile profile, DroneConfig* drone) {
  const est::EstimatorSettings s = est::make_estimator_settings(profile);
  drone->estimator_profile = profile;
  drone->estimator = s.estimator;
  if (s.measurements.range_std_m > 0.0f) drone->mission.range_std_m = s.measurements.range_std_m;
  if (s.measurements.flow_std_px > 0.0f) drone->flow.reported_std_px = s.measurements.flow_std_px;
  if (profile == est::EstimatorProfile::Landloc) return;
  // The stock estimator takes supervisorIsFlying() at every prediction (the general-purpose build
  // ignores it: use_flying_model false), and keeps the ground model's attitude reversion.
  drone->stock_flying_switch = true;
  drone->at_rest_updates = false;
}

}  // namespace landloc::sim
