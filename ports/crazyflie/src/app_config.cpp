// SPDX-License-Identifier: MIT
#include "app_config.hpp"

#include "core/uwb/frame.hpp"

namespace landloc::cf {

AppConfig app_config_from(const landloc_params_t& p) {
  AppConfig c;
  c.role = p.role == static_cast<uint8_t>(UwbRole::Anchor) ? UwbRole::Anchor : UwbRole::Tag;
  c.id = p.id == uwb::kBroadcastId ? static_cast<uint8_t>(uwb::kBroadcastId - 1) : p.id;
  c.first_peer = p.firstPeer;
  c.peer_count = p.peers;
  c.poll_period_ms = p.periodMs < kMinPollPeriodMs ? kMinPollPeriodMs : p.periodMs;
  c.method = p.method < uwb::kTwrMethodCount ? static_cast<uwb::TwrMethod>(p.method) : uwb::TwrMethod::DoubleSided3;
  c.position_m[0] = p.x;
  c.position_m[1] = p.y;
  c.position_m[2] = p.z;
  c.range_std_dev_m = p.stdDev > 0.0f ? p.stdDev : 0.25f;
  c.radio.tx_antenna_delay_ticks = p.antDelay;
  c.radio.rx_antenna_delay_ticks = p.antDelay;
  return c;
}

FlightPlan flight_plan_from(const landloc_params_t& p) {
  FlightPlan f;
  f.height_m = p.height > 0.1f ? p.height : 0.1f;
  f.target_m[0] = p.x;
  f.target_m[1] = p.y;
  f.goto_s = p.flyTime > 1.0f ? p.flyTime : 1.0f;
  return f;
}

}  // namespace landloc::cf
