// SPDX-License-Identifier: MIT
// The mission's wiring for the `self-surveying` system (issue 15): the self-localizing system's
// assumptions (paper §IV-C: no AD's take-off or landing position known, the frame is the nominal
// take-off layout) with the fast ASL, leapfrog deployment and the landed survey of
// core/swarm/survey/self_survey.hpp. Called from run_mission in a few lines:
//  1. on the ground at their take-off points (static geometry: no in-flight ranging error) the
//     ADs beacon every 2 ms (4 × 500 µs slots) and every AD takes all pairs from the beacons
//     until each pair has asl_measurements_per_pair ranges; each AD solves the shape onto the
//     whole nominal take-off layout and takes its row as its EKF position;
//  2. leapfrog: AD0 … AD_{M/2−1} fly to their targets and land on flow + IMU while the others wait
//     on their take-off points; all beacon for survey_duration_s (each its estimate in the
//     position field) and every AD solves the survey, aligned onto the estimates weighted by
//     how well each is known (the waiting ADs from step 1: 5 cm; the flown: 15 cm); the landed
//     half takes its rows; then the second half flies out and lands;
//  3. all landed: the same survey again, now the first half known and the second dead-reckoned;
//     what each AD announces to the MDs is its row of that solution.
//  4. while they serve (the paper's TDMA), every survey_interval_s the ADs pause serving for
//     survey_window_s of beacons (the exchanges in flight end first); the pair averages keep
//     growing, every AD solves again onto the positions the ADs announce (all known to a few cm
//     now), and announces its row as a new version; the MDs slew to it (MissionDroneRole).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/swarm/anchor_drone.hpp"
#include "core/swarm/survey/self_survey.hpp"
#include "sim/drone.hpp"
#include "sim/event_queue.hpp"
#include "sim/uwb/uwb_device.hpp"

namespace landloc::sim {

struct MissionConfig;
struct MissionResult;

// Every live AD beacons and surveys (one SelfSurvey per AD, fed by its own radio).
class BeaconSurveyRun {
 public:
  // devices[i]: AD i's radio (failed ones take no part).
  BeaconSurveyRun(EventQueue& queue, const std::vector<UwbDevice*>& devices, const swarm::BeaconSchedule& schedule,
                  const swarm::SelfSurveyConfig& survey);
  BeaconSurveyRun(const BeaconSurveyRun&) = delete;
  BeaconSurveyRun& operator=(const BeaconSurveyRun&) = delete;
  void set_position(int i, const Eigen::Vector3d& position_m);
  void start();
  void stop();
  // Before another window of the same geometry: the averages stay, the kept beacons go.
  void resume();
  // Runs the queue until every live AD holds ≥ per_pair ranges of every pair among the live
  // ADs, or timeout_s passes. Returns the seconds it took, or a negative value on timeout.
  double run_until_pairs(uint32_t per_pair, double timeout_s);
  swarm::SelfSurvey& survey(int i) { return *surveys_[i]; }
  const swarm::BeaconAnchorRole& role(int i) const { return *roles_[i]; }
  bool live(int i) const { return devices_[i] != nullptr && !devices_[i]->failed(); }

 private:
  EventQueue& queue_;
  std::vector<UwbDevice*> devices_;
  std::vector<std::unique_ptr<swarm::BeaconAnchorRole>> roles_;
  // One workspace for all: the ADs solve one after another (each drone has its own on the MCU).
  std::unique_ptr<swarm::SelfSurveyWorkspace> work_;
  std::vector<std::unique_ptr<swarm::SelfSurvey>> surveys_;
};

// Steps 1–2: returns when the ADs will have landed (t_serve), or a negative value with
// result.error set. `fly_to_target_and_land(i, t0)` is the mission's own flight to the target.
// `run` is created here and kept for step 3 (every AD's survey keeps its take-off solution).
double self_surveying_deploy(const MissionConfig& config, EventQueue& queue, const std::vector<UwbDevice*>& anchors,
                             std::vector<std::unique_ptr<Drone>>& ad_drones, MissionResult& result,
                             const std::function<double(int, double)>& fly_to_target_and_land,
                             std::unique_ptr<BeaconSurveyRun>& run);

// Step 3, once landed: fills result.ads[i].announced for the live ADs (false, error set, when the
// survey gives no solution).
bool self_surveying_survey(const MissionConfig& config, EventQueue& queue, const std::vector<UwbDevice*>& anchors,
                           std::vector<std::unique_ptr<Drone>>& ad_drones, MissionResult& result, BeaconSurveyRun& run);

// Step 4: the survey while the ADs serve in the paper's TDMA (`serve[i]` AD i's serving role,
// started by the mission; `first_live` the serving leader). Schedules itself on the queue.
class ServingSurvey {
 public:
  ServingSurvey(const MissionConfig& config, EventQueue& queue, const std::vector<UwbDevice*>& anchors,
                std::vector<std::unique_ptr<swarm::AnchorDroneRole>>& serve, int first_live, BeaconSurveyRun& run,
                MissionResult& result);
  // The first window at t_s, then every survey_interval_s.
  void schedule(double t_s);
  // The version AD i announces (its survey's latest solution; the final survey's at the start).
  uint8_t version(int i) const { return versions_[i]; }

 private:
  void pause();
  void window();
  void resume();
  const MissionConfig& config_;
  EventQueue& queue_;
  std::vector<UwbDevice*> anchors_;
  std::vector<std::unique_ptr<swarm::AnchorDroneRole>>& serve_;
  int first_live_;
  BeaconSurveyRun& run_;
  MissionResult& out_;
  std::vector<uint8_t> versions_;
};

}  // namespace landloc::sim
