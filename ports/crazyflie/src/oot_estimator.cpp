// SPDX-License-Identifier: MIT
#include "oot_estimator.hpp"

#include <cmath>
#include <new>

#include "c/landloc_params.h"

// Only the LANDLOC_ESTIMATOR=oot build (CONFIG_ESTIMATOR_OOT) compiles this file's code: the
// stock build neither needs core's EKF nor references the estimator queue's consumer side.
#if defined(CONFIG_ESTIMATOR_OOT)
namespace landloc::cf {

void externalize_state(const est::NavState& x, const Eigen::Vector3f& velocity_world, const float acc_body_g[3],
                       state_t* out) {
  out->position.x = x.position.x();
  out->position.y = x.position.y();
  out->position.z = x.position.z();
  out->velocity.x = velocity_world.x();
  out->velocity.y = velocity_world.y();
  out->velocity.z = velocity_world.z();
  const Eigen::Matrix3f R = x.attitude.toRotationMatrix();
  const Eigen::Vector3f a = R * Eigen::Vector3f(acc_body_g[0], acc_body_g[1], acc_body_g[2]);
  out->acc.x = a.x();
  out->acc.y = a.y();
  out->acc.z = a.z() - 1.0f;
  const float q0 = x.attitude.w(), q1 = x.attitude.x(), q2 = x.attitude.y(), q3 = x.attitude.z();
  const float yaw = std::atan2(2.0f * (q1 * q2 + q0 * q3), q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3);
  float s = -2.0f * (q1 * q3 - q0 * q2);
  s = s > 1.0f ? 1.0f : (s < -1.0f ? -1.0f : s);
  const float pitch = std::asin(s);
  const float roll = std::atan2(2.0f * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3);
  constexpr float kRadToDeg = 180.0f / 3.14159265358979f;
  out->attitude.roll = roll * kRadToDeg;
  out->attitude.pitch = -pitch * kRadToDeg;  // legacy CF2 body frame (stabilizer_types.h)
  out->attitude.yaw = yaw * kRadToDeg;
  out->attitudeQuaternion.x = q1;
  out->attitudeQuaternion.y = q2;
  out->attitudeQuaternion.z = q3;
  out->attitudeQuaternion.w = q0;
}

void OotEstimator::init(const OotConfig& config) {
  config_ = config;
  estimator_ = new (storage_) est::Estimator(config_.estimator);  // trivially destructible members only
  const Eigen::Vector3f p(config_.start_m[0], config_.start_m[1], config_.start_m[2]);
  if (config_.start_xy_std_m <= kKnownStartStdM) {
    estimator_->reset_known(p, 0.0f, config_.start_xy_std_m > 0.0f ? config_.start_xy_std_m : 0.01f);
  } else {
    estimator_->reset_unknown_xy(p, 0.0f, config_.start_xy_std_m);
  }
  at_rest_started_ = false;
  acc_g_[0] = acc_g_[1] = 0.0f;
  acc_g_[2] = 1.0f;
  publish();
}

void OotEstimator::process(const measurement_t& m, uint32_t t_us) {
  switch (m.type) {
    case MeasurementTypeGyroscope:
      for (int i = 0; i < 3; ++i) gyro_rad_s_[i] = m.data.gyroscope.gyro.axis[i] * kDegToRad;
      break;
    case MeasurementTypeAcceleration: {
      // The sensor task queues gyro and accelerometer of one sample as two measurements; an
      // accelerometer reading completes the sample with the latest gyro reading.
      est::ImuSample imu;
      for (int i = 0; i < 3; ++i) {
        acc_g_[i] = m.data.acceleration.acc.axis[i];
        imu.accel_mps2[i] = acc_g_[i] * kGToMps2;
        imu.gyro_rad_s[i] = gyro_rad_s_[i];
      }
      estimator_->add_imu(imu, t_us);
      ++counters_.imu;
      break;
    }
    case MeasurementTypeFlow: {
      estimator_->add_flow(flow_from(m.data.flow), t_us);
      ++counters_.flow;
      break;
    }
    case MeasurementTypeTOF: {
      est::TofMeasurement tof;
      tof.distance_m = m.data.tof.distance;
      tof.std_m = m.data.tof.stdDev;
      estimator_->add_tof(tof, t_us);
      ++counters_.tof;
      break;
    }
    case MeasurementTypeDistance: {
      est::RangeMeasurement r;
      for (int i = 0; i < 3; ++i) r.anchor_m[i] = m.data.distance.pos[i];
      r.distance_m = m.data.distance.distance;
      r.std_m = m.data.distance.stdDev;
      r.anchor_id = m.data.distance.anchorId;
      estimator_->add_range(r, t_us);
      ++counters_.ranges;
      break;
    }
    case MeasurementTypeTDOA: {  // an MD in the tdoa ranging mode (QueueRangeSink::on_tdoa)
      est::TdoaMeasurement d;
      const point_t* a = m.data.tdoa.anchorPositions;
      d.anchor0_m[0] = a[0].x;
      d.anchor0_m[1] = a[0].y;
      d.anchor0_m[2] = a[0].z;
      d.anchor1_m[0] = a[1].x;
      d.anchor1_m[1] = a[1].y;
      d.anchor1_m[2] = a[1].z;
      d.id0 = m.data.tdoa.anchorIds[0];
      d.id1 = m.data.tdoa.anchorIds[1];
      d.distance_diff_m = m.data.tdoa.distanceDiff;
      d.std_m = m.data.tdoa.stdDev;
      estimator_->add_tdoa(d, t_us);
      ++counters_.tdoas;
      break;
    }
    default: ++counters_.ignored; break;
  }
}

void OotEstimator::request_reset(const float position_m[3], float yaw_rad, float position_std_m) {
  MailMessage<5> m;
  m.kind = 1;
  for (int i = 0; i < 3; ++i) m.value[i] = position_m[i];
  m.value[3] = yaw_rad;
  m.value[4] = position_std_m;
  reset_requests_.post(m);
}

void OotEstimator::run_once(uint32_t t_us, bool flying) {
  if (!initialized()) return;
  // The stock estimator hands supervisorIsFlying() to every prediction (estimator_kalman.c →
  // kalmanCorePredict): thrust axis + drag while flying, the full accelerometer on the ground.
  estimator_->set_flying(flying);
  // The self-localizing AD's hand-over into the ASL frame (app task), taken whole.
  MailMessage<5> r;
  if (reset_requests_.take(&r)) {
    estimator_->reset_known(Eigen::Vector3f(r.value[0], r.value[1], r.value[2]), r.value[3], r.value[4]);
    resets_applied_.fetch_add(1, std::memory_order_release);
  }
  measurement_t m;
  clock_.begin_drain(t_us);
  while (estimatorDequeue(&m)) process(m, m.type == MeasurementTypeAcceleration ? clock_.stamp_imu() : clock_.stamp_other());
  if (!flying) {
    // Motors off on the floor: nothing else holds the velocity (no flow below 0.1 m), see
    // Estimator::add_at_rest.
    if (!at_rest_started_ || t_us - last_at_rest_us_ >= config_.at_rest_period_us) {
      estimator_->add_at_rest(t_us);
      ++counters_.at_rest;
      last_at_rest_us_ = t_us;
      at_rest_started_ = true;
    }
  } else {
    at_rest_started_ = false;
  }
  publish();
}

void OotEstimator::publish() {
  const uint32_t s = sequence_.load(std::memory_order_relaxed);
  sequence_.store(s + 1, std::memory_order_relaxed);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  externalize_state(estimator_->state(), estimator_->velocity_world(), acc_g_, &published_);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  sequence_.store(s + 2, std::memory_order_release);
  ++counters_.published;
}

bool OotEstimator::read(state_t* out) {
  const uint32_t before = sequence_.load(std::memory_order_acquire);
  if ((before & 1u) == 0 && before != 0) {
    std::atomic_signal_fence(std::memory_order_seq_cst);
    const state_t copy = published_;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    if (sequence_.load(std::memory_order_acquire) == before) {
      last_read_ = copy;
      have_read_ = true;
    }
  }
  if (have_read_) *out = last_read_;
  return have_read_;
}

est::FlowMeasurement flow_from(const flowMeasurement_t& m) {
  est::FlowMeasurement f;
  f.dpixel_x = m.dpixelx * kFlowResolution;
  f.dpixel_y = m.dpixely * kFlowResolution;
  f.dt_s = m.dt;
  f.std_px = m.stdDevX * kFlowResolution;
  f.std_y_px = m.stdDevY * kFlowResolution;
  return f;
}

void QueueClock::begin_drain(uint32_t now_us) {
  now_us_ = now_us;
  if (!started_) {
    t_us_ = now_us - kImuPeriodUs;  // the first sample is stamped at the first drain
    started_ = true;
  }
  // Wrap-safe: a clock left behind by a gap (no IMU) moves up to the oldest a queue can hold.
  if (static_cast<int32_t>(now_us - t_us_) > static_cast<int32_t>(kMaxQueueAgeUs)) t_us_ = now_us - kMaxQueueAgeUs;
}

uint32_t QueueClock::stamp_imu() {
  const uint32_t next = t_us_ + kImuPeriodUs;
  // Within half a period of the drain (or after it): the sample of this tick, stamped with the drain.
  t_us_ = static_cast<int32_t>(now_us_ - next) < static_cast<int32_t>(kImuPeriodUs / 2) ? now_us_ : next;
  return t_us_;
}

OotConfig oot_config_from(const landloc_params_t& p) {
  OotConfig c;
  c.start_m[0] = p.startX;
  c.start_m[1] = p.startY;
  c.start_xy_std_m = p.startStd;
  return c;
}

}  // namespace landloc::cf

// ---- the firmware's hooks (estimator.h, CONFIG_ESTIMATOR_OOT) -------------------------------
namespace landloc::cf {
namespace {
OotEstimator g_oot;  // constant-initialized: no global constructor
bool g_task_created = false;
std::atomic<uint8_t> g_reset_requested{0};
// kalmanTask's priority (config.h KALMAN_TASK_PRI 2). The stack is sized from the measured
// deepest chain (ctest crazyflie_port_stack_budget, arm-none-eabi-gcc 12 -Os, every linked
// override counted): 1 200 B through add_range → Ekf::fuse → reset_attitude_error, + 256 B for
// the FPU exception frame = 1 456 B → 600 words (2 400 B: 944 B, 39 %, left). It was 1 500
// words while the bias-state filter's prediction (EkfT<20>::predict 3 336 B) was linked; the
// one-filter EKF freed that. It comes from FreeRTOS's heap (FREERTOS_HEAP_SIZE 30 000 B); a
// failed creation is said on the console and fails the self-test.
constexpr UBaseType_t kOotTaskPriority = 2;
constexpr uint16_t kOotStackWords = 600;

void oot_task(void*) {
  systemWaitStart();
  for (;;) {
    if (g_reset_requested.exchange(0) != 0) g_oot.init(oot_config_from(landlocParams));
    g_oot.run_once(static_cast<uint32_t>(usecTimestamp()), supervisorIsFlying());
    vTaskDelay(1);  // 1 kHz at the firmware's 1 ms tick, the rate the IMU fills the queue
  }
}
}  // namespace
OotEstimator& oot_estimator() { return g_oot; }
}  // namespace landloc::cf

extern "C" {

void estimatorOutOfTreeInit(void) {
  using namespace landloc::cf;
  if (!g_task_created) {
    // First call (stateEstimatorInit at start-up): the task is not running yet.
    g_oot.init(oot_config_from(landlocParams));
    // pdPASS (1) or errCOULD_NOT_ALLOCATE_REQUIRED_MEMORY (-1): only the first is a task.
    g_task_created = xTaskCreate(oot_task, "LANDLOC-EKF", kOotStackWords, nullptr, kOotTaskPriority, nullptr) == pdPASS;
    if (!g_task_created) {
      consolePrintf("LANDLOC: FAILED to create the estimator task (%u words): estimator self-test fails\n",
                    static_cast<unsigned>(kOotStackWords));
    }
  } else {
    g_reset_requested.store(1);  // a switch back to this estimator: the task rebuilds it
  }
}

bool estimatorOutOfTreeTest(void) { return landloc::cf::g_oot.initialized() && landloc::cf::g_task_created; }

void estimatorOutOfTree(state_t* state, const stabilizerStep_t) { landloc::cf::g_oot.read(state); }

}  // extern "C"
#endif
