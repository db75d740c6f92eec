// SPDX-License-Identifier: MIT
// core's EKF (core/estimation/ekf/estimator.hpp) as crazyflie-firmware's out-of-tree estimator
// (LANDLOC_ESTIMATOR=oot → CONFIG_ESTIMATOR_OOT=y; estimator.c then calls
// estimatorOutOfTreeInit / estimatorOutOfTreeTest / estimatorOutOfTree).
//
// Like the stock Kalman estimator (estimator_kalman.c: kalmanTask), the filter does not run in
// the stabilizer loop: a task of its own drains the firmware's measurement queue
// (estimatorDequeue: gyro, accelerometer, flow, ToF, and the MD's UWB ranges that
// QueueRangeSink enqueues), feeds core's Estimator, and publishes a state_t; the stabilizer's
// estimatorOutOfTree() only copies the last published one. The hand-over is a sequence counter
// (the stabilizer task has the higher priority, so it never sees a half-written copy that it
// does not detect, and keeps its previous copy then). Everything is in static storage, built in
// place at init; no heap, no exceptions.
#pragma once

#include <atomic>
#include <cstdint>

#include "cf_firmware.h"
#include "c/landloc_params.h"
#include "core/estimation/ekf/estimator.hpp"
#include "mailbox.hpp"

namespace landloc::cf {

// Firmware units → core's (REFERENCE.md §4; stabilizer_types.h, mm_flow.c).
inline constexpr float kDegToRad = 3.14159265358979f / 180.0f;  // gyroscopeMeasurement_t: deg/s
inline constexpr float kGToMps2 = 9.81f;                          // accelerationMeasurement_t: Gs
inline constexpr float kFlowResolution = 0.10f;  // mm_flow.c FLOW_RESOLUTION: the queue carries 10× pixel counts

struct OotConfig {
  float start_m[3] = {0.0f, 0.0f, 0.0f};
  float start_xy_std_m = 2.0f;  // ≤ kKnownStartStdM: a known start
  uint32_t at_rest_period_us = 100000;  // zero-velocity update while not flying, 10 Hz as the simulator
  est::EstimatorConfig estimator{};
};
inline constexpr float kKnownStartStdM = 0.05f;

struct OotCounters {
  uint32_t imu = 0;  // accelerometer samples paired with the latest gyro sample
  uint32_t flow = 0;
  uint32_t tof = 0;
  uint32_t ranges = 0;
  uint32_t tdoas = 0;
  uint32_t at_rest = 0;
  uint32_t ignored = 0;  // measurement types core's estimator does not use (baro, …)
  uint32_t published = 0;
};

// core's state → the firmware's state_t, as the stock EKF fills it (kalman_core.c
// kalmanCoreExternalizeState): world position and velocity; Euler angles in degrees with the
// legacy CF2 pitch sign; the quaternion unchanged; acceleration in Gs, world frame, gravity
// removed from z.
void externalize_state(const est::NavState& x, const Eigen::Vector3f& velocity_world, const float acc_body_g[3],
                       state_t* out);

OotConfig oot_config_from(const landloc_params_t& p);

// The Flow deck's measurement in core's units: counts and σ scaled by FLOW_RESOLUTION, each axis
// with its own σ (mm_flow.c uses stdDevX for x and stdDevY for y).
est::FlowMeasurement flow_from(const flowMeasurement_t& m);

// A time for each measurement of one drain of the firmware's queue. The queue carries none for
// the IMU (gyroscope/accelerationMeasurement_t have no timestamp), but the sensor task queues
// one IMU sample per ms (sensors_bmi088_bmp3xx.c SENSORS_READ_RATE_HZ 1000), in order with the
// other sensors; so each accelerometer sample is stamped 1 ms after the previous one (the drain's
// time once that is less than half a period away), never later than the drain and never
// earlier than the oldest a full queue can hold (20
// entries, estimator.c MEASUREMENTS_QUEUE_SIZE: 10 IMU samples, 10 ms), and every other
// measurement takes the time of the IMU sample queued before it. Stamping the whole batch with
// the drain's time instead (as before) dated a batch that waited behind a higher-priority task
// up to 10 ms late.
class QueueClock {
 public:
  static constexpr uint32_t kImuPeriodUs = 1000;
  static constexpr uint32_t kMaxQueueAgeUs = 10000;

  void begin_drain(uint32_t now_us);
  uint32_t stamp_imu();         // an accelerometer sample (the end of an IMU sample)
  uint32_t stamp_other() const { return t_us_; }

 private:
  uint32_t now_us_ = 0;
  uint32_t t_us_ = 0;
  bool started_ = false;
};
#if defined(CONFIG_ESTIMATOR_OOT)
class OotEstimator;
OotEstimator& oot_estimator();  // the instance the firmware hooks use
#endif

class OotEstimator {
 public:
  OotEstimator() = default;  // trivial: static storage, built by init()

  // (Re)builds core's estimator at the configured start and publishes that state.
  void init(const OotConfig& config);
  bool initialized() const { return estimator_ != nullptr; }

  // One measurement from the queue, stamped `t_us`.
  void process(const measurement_t& m, uint32_t t_us);
  // The task's step: the flying flag (supervisorIsFlying) to the estimator's motion model,
  // drain the queue (each measurement stamped by QueueClock), a zero-velocity update when not
  // flying, publish.
  void run_once(uint32_t t_us, bool flying);
  // The stabilizer's copy of the last published state (false before the first).
  bool read(state_t* out);

  // Another task (the app's self-localizing sequence): reset to a known position and yaw (the
  // ASL hand-over, Estimator::reset_known), applied whole at the task's next pass; the count of
  // applied resets tells the requester when.
  void request_reset(const float position_m[3], float yaw_rad, float position_std_m);
  uint32_t resets_applied() const { return resets_applied_.load(std::memory_order_acquire); }

  const est::Estimator& estimator() const { return *estimator_; }
  const OotCounters& counters() const { return counters_; }

 private:
  void publish();

  alignas(est::Estimator) unsigned char storage_[sizeof(est::Estimator)] = {};
  est::Estimator* estimator_ = nullptr;
  OotConfig config_{};
  float gyro_rad_s_[3] = {0.0f, 0.0f, 0.0f};
  float acc_g_[3] = {0.0f, 0.0f, 1.0f};
  uint32_t last_at_rest_us_ = 0;
  bool at_rest_started_ = false;
  state_t published_{};
  std::atomic<uint32_t> sequence_{0};  // odd while published_ is written
  state_t last_read_{};
  bool have_read_ = false;
  OotCounters counters_{};
  QueueClock clock_{};
  Mailbox<5> reset_requests_{};  // x, y, z, yaw, σ
  std::atomic<uint32_t> resets_applied_{0};
};

}  // namespace landloc::cf
