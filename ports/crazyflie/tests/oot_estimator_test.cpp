// SPDX-License-Identifier: MIT
// core's EKF as the firmware's out-of-tree estimator: measurements go through the fake
// firmware queue (estimatorEnqueue → estimatorDequeue) in the firmware's types and units, the
// hooks publish a state_t, and that state is what core's Estimator gives when it is run directly
// on the same data in core's units.
#include "oot_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/estimation/ekf/mm_flow.hpp"
#include "fake_firmware.hpp"

namespace landloc::cf {
namespace {

constexpr float kAnchors[4][3] = {{-2, 2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, -2, 0}};
const Eigen::Vector3f kTruth(0.4f, -0.3f, 0.0f);

measurement_t gyro(float x, float y, float z) {
  measurement_t m;
  m.type = MeasurementTypeGyroscope;
  m.data.gyroscope.gyro.x = x;
  m.data.gyroscope.gyro.y = y;
  m.data.gyroscope.gyro.z = z;
  return m;
}
measurement_t acc(float x, float y, float z) {
  measurement_t m;
  m.type = MeasurementTypeAcceleration;
  m.data.acceleration.acc.x = x;
  m.data.acceleration.acc.y = y;
  m.data.acceleration.acc.z = z;
  return m;
}

// 3 s on the floor at kTruth: 1 kHz IMU (a small gyro bias in deg/s, 1 G up), flow at 100 Hz
// (zero motion), ToF at 40 Hz, a UWB range from one of the 4 anchors every 12 ms. Each 1 ms tick
// the OOT task step runs once; `direct` gets the same samples in core's units at the same times.
void run_scenario(OotEstimator& oot, est::Estimator& direct, bool through_hooks) {
  uint32_t range_k = 0;
  for (int tick = 1; tick <= 3000; ++tick) {
    fake::now_s += 0.001;
    const uint32_t t_us = static_cast<uint32_t>(fake::now_us());
    const measurement_t g = gyro(0.2f, -0.1f, 0.05f);  // the sensor task's order: gyro, then acc
    const measurement_t ac = acc(0.001f, -0.002f, 1.0f);
    estimatorEnqueue(&g);
    estimatorEnqueue(&ac);
    est::ImuSample imu;
    imu.gyro_rad_s[0] = 0.2f * kDegToRad;
    imu.gyro_rad_s[1] = -0.1f * kDegToRad;
    imu.gyro_rad_s[2] = 0.05f * kDegToRad;
    imu.accel_mps2[0] = 0.001f * kGToMps2;
    imu.accel_mps2[1] = -0.002f * kGToMps2;
    imu.accel_mps2[2] = 1.0f * kGToMps2;
    direct.add_imu(imu, t_us);
    if (tick % 10 == 0) {
      flowMeasurement_t f{};
      f.dpixelx = 1.0f;  // raw counts, 10× (mm_flow.c)
      f.dpixely = -2.0f;
      f.stdDevX = f.stdDevY = 2.0f;
      f.dt = 0.01f;
      measurement_t m;
      m.type = MeasurementTypeFlow;  // as flowdeck_v1v2.c's estimatorEnqueueFlow
      m.data.flow = f;
      estimatorEnqueue(&m);
      est::FlowMeasurement ef;
      ef.dpixel_x = 0.1f;
      ef.dpixel_y = -0.2f;
      ef.std_px = 0.2f;
      ef.dt_s = 0.01f;
      direct.add_flow(ef, t_us);
    }
    if (tick % 25 == 0) {
      tofMeasurement_t z{};
      z.distance = 0.02f;
      z.stdDev = 0.0025f;
      measurement_t m;
      m.type = MeasurementTypeTOF;  // as zranger2.c's estimatorEnqueueTOF
      m.data.tof = z;
      estimatorEnqueue(&m);
      est::TofMeasurement ez;
      ez.distance_m = 0.02f;
      ez.std_m = 0.0025f;
      direct.add_tof(ez, t_us);
    }
    if (tick % 12 == 0) {
      const float* a = kAnchors[range_k % 4];
      distanceMeasurement_t d{};
      d.x = a[0];
      d.y = a[1];
      d.z = a[2];
      d.anchorId = static_cast<uint8_t>(range_k % 4);
      d.distance = (kTruth - Eigen::Vector3f(a[0], a[1], a[2])).norm();
      d.stdDev = 0.1f;
      estimatorEnqueueDistance(&d);
      est::RangeMeasurement r;
      for (int i = 0; i < 3; ++i) r.anchor_m[i] = a[i];
      r.distance_m = d.distance;
      r.std_m = 0.1f;
      r.anchor_id = d.anchorId;
      direct.add_range(r, t_us);
      ++range_k;
    }
    if (tick % 100 == 1) direct.add_at_rest(t_us);  // the OOT step's 10 Hz zero-velocity update
    if (through_hooks) {
      oot.run_once(t_us, false);
    }
  }
}

class OotEstimatorTest : public ::testing::Test {
 protected:
  void SetUp() override { fake::reset(); }
};

TEST_F(OotEstimatorTest, TheFirmwareQueueGivesExactlyWhatCoresEstimatorGivesDirectly) {
  static OotEstimator oot;  // static storage, as on the drone
  OotConfig c;
  c.start_xy_std_m = 2.0f;
  oot.init(c);
  est::Estimator direct(c.estimator);
  direct.reset_unknown_xy(Eigen::Vector3f::Zero(), 0.0f, 2.0f);
  run_scenario(oot, direct, true);
  EXPECT_EQ(oot.counters().imu, 3000u);
  EXPECT_EQ(oot.counters().flow, 300u);
  EXPECT_EQ(oot.counters().tof, 120u);
  EXPECT_EQ(oot.counters().ranges, 250u);
  EXPECT_EQ(oot.counters().at_rest, 30u);
  EXPECT_TRUE(fake::queue.empty());
  state_t s{};
  ASSERT_TRUE(oot.read(&s));
  const est::NavState& x = direct.state();
  EXPECT_FLOAT_EQ(s.position.x, x.position.x());
  EXPECT_FLOAT_EQ(s.position.y, x.position.y());
  EXPECT_FLOAT_EQ(s.position.z, x.position.z());
  const Eigen::Vector3f v = direct.ekf().velocity_world();
  EXPECT_FLOAT_EQ(s.velocity.x, v.x());
  EXPECT_FLOAT_EQ(s.velocity.y, v.y());
  EXPECT_FLOAT_EQ(s.attitudeQuaternion.w, x.attitude.w());
  EXPECT_FLOAT_EQ(s.attitudeQuaternion.x, x.attitude.x());
  EXPECT_FLOAT_EQ(s.attitudeQuaternion.z, x.attitude.z());
  // And the ranges did their job: the unknown start converged to where the drone stands.
  EXPECT_NEAR(s.position.x, kTruth.x(), 0.05f);
  EXPECT_NEAR(s.position.y, kTruth.y(), 0.05f);
}

TEST_F(OotEstimatorTest, StateTFollowsTheStockEkfsConventions) {
  // 10° roll, 20° pitch (nose down is +pitch in core's z-up frame), 30° yaw.
  est::NavState x;
  x.position = Eigen::Vector3f(1, 2, 3);
  const float d = kDegToRad;
  x.attitude = Eigen::AngleAxisf(30 * d, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(20 * d, Eigen::Vector3f::UnitY()) *
               Eigen::AngleAxisf(10 * d, Eigen::Vector3f::UnitX());
  const float acc_g[3] = {0.0f, 0.0f, 1.0f};
  state_t s{};
  externalize_state(x, Eigen::Vector3f(0.5f, 0, 0), acc_g, &s);
  EXPECT_NEAR(s.attitude.roll, 10.0f, 1e-3f);
  EXPECT_NEAR(s.attitude.pitch, -20.0f, 1e-3f);  // the legacy CF2 sign (stabilizer_types.h)
  EXPECT_NEAR(s.attitude.yaw, 30.0f, 1e-3f);
  EXPECT_FLOAT_EQ(s.position.z, 3.0f);
  EXPECT_FLOAT_EQ(s.velocity.x, 0.5f);
  EXPECT_FLOAT_EQ(s.attitudeQuaternion.w, x.attitude.w());  // q unchanged, (x, y, z, w) members
  const Eigen::Vector3f a = x.attitude * Eigen::Vector3f(0, 0, 1);
  EXPECT_NEAR(s.acc.z, a.z() - 1.0f, 1e-6f);  // Gs, world, gravity removed
  // Level and at rest: zero acceleration.
  est::NavState level;
  externalize_state(level, Eigen::Vector3f::Zero(), acc_g, &s);
  EXPECT_FLOAT_EQ(s.acc.z, 0.0f);
  EXPECT_FLOAT_EQ(s.attitude.pitch, 0.0f);
}

// A batch that waited 5 ms (the task was held up): its IMU samples are stamped 1 ms apart up to
// the drain, and what follows an IMU sample takes its time; the next batch goes on from there.
TEST_F(OotEstimatorTest, EachDrainedMeasurementGetsTheTimeOfItsPlaceInTheQueue) {
  QueueClock c;
  c.begin_drain(100000);
  EXPECT_EQ(c.stamp_imu(), 100000u);  // the first sample: the first drain
  c.begin_drain(105000);              // five samples queued meanwhile
  EXPECT_EQ(c.stamp_imu(), 101000u);
  EXPECT_EQ(c.stamp_other(), 101000u);  // e.g. a range queued after the first of them
  EXPECT_EQ(c.stamp_imu(), 102000u);
  EXPECT_EQ(c.stamp_imu(), 103000u);
  EXPECT_EQ(c.stamp_imu(), 104000u);
  EXPECT_EQ(c.stamp_imu(), 105000u);
  EXPECT_EQ(c.stamp_imu(), 105000u);  // a sixth: never after the drain
  c.begin_drain(106010);              // 1 kHz with a few µs of jitter: the drain's time
  EXPECT_EQ(c.stamp_imu(), 106010u);
  c.begin_drain(200000);              // no IMU for 94 ms: no older than a full queue can be
  EXPECT_EQ(c.stamp_other(), 200000u - QueueClock::kMaxQueueAgeUs);
  EXPECT_EQ(c.stamp_imu(), 200000u - QueueClock::kMaxQueueAgeUs + QueueClock::kImuPeriodUs);
}

TEST_F(OotEstimatorTest, FlowKeepsItsOwnSigmaPerAxisAsMmFlowDoes) {
  flowMeasurement_t f{};
  f.dpixelx = 10.0f;
  f.dpixely = -20.0f;
  f.stdDevX = 2.0f;
  f.stdDevY = 5.0f;
  f.dt = 0.01f;
  const est::FlowMeasurement m = flow_from(f);
  EXPECT_FLOAT_EQ(m.dpixel_x, 1.0f);
  EXPECT_FLOAT_EQ(m.dpixel_y, -2.0f);
  EXPECT_FLOAT_EQ(m.std_px, 0.2f);
  EXPECT_FLOAT_EQ(m.std_y_px, 0.5f);
  est::NavState x;
  x.position.z() = 0.5f;
  const Eigen::Vector3f gyro = Eigen::Vector3f::Zero();
  EXPECT_FLOAT_EQ(est::flow_model(x, m, gyro, 0).variance, 0.2f * 0.2f);
  EXPECT_FLOAT_EQ(est::flow_model(x, m, gyro, 1).variance, 0.5f * 0.5f);
}

// The stock estimator's switch: the supervisor's flying flag picks the thrust-axis model in the
// air and the full accelerometer on the ground, from the next prediction on; through the
// hooks' task step the flag is supervisorIsFlying().
TEST_F(OotEstimatorTest, TheSupervisorsFlyingFlagSwitchesTheMotionModel) {
  OotEstimator oot;
  OotConfig c;
  c.start_xy_std_m = 0.01f;
  oot.init(c);
  EXPECT_FALSE(oot.estimator().flying());  // on the ground at start, as the stock estimator
  // Hovering level with the thrust's specific force slightly off-axis in the body frame: on the
  // ground model the x component integrates into velocity, the thrust-axis model ignores it.
  for (int k = 0; k < 200; ++k) {
    fake::now_s += 0.001;
    const measurement_t g = gyro(0.0f, 0.0f, 0.0f);
    const measurement_t a = acc(0.05f, 0.0f, 1.0f);
    estimatorEnqueue(&g);
    estimatorEnqueue(&a);
    oot.run_once(static_cast<uint32_t>(fake::now_us()), true);
  }
  EXPECT_TRUE(oot.estimator().flying());
  const float vx_flying = oot.estimator().ekf().velocity_world().x();
  // The same samples through core's estimator on the ground model (no zero-velocity update).
  est::Estimator ground(c.estimator);
  ground.reset_known(Eigen::Vector3f::Zero(), 0.0f, 0.01f);
  for (int k = 1; k <= 200; ++k) {
    est::ImuSample imu;
    imu.accel_mps2[0] = 0.05f * kGToMps2;
    imu.accel_mps2[2] = kGToMps2;
    ground.add_imu(imu, 1000000u + 1000u * static_cast<uint32_t>(k));
  }
  const float vx_ground = ground.ekf().velocity_world().x();
  EXPECT_GT(std::fabs(vx_ground), 0.05f) << "full accelerometer: 0.05 G along x for 0.2 s";
  EXPECT_LT(std::fabs(vx_flying), 0.2f * std::fabs(vx_ground)) << "thrust-axis model: no horizontal specific force";
  oot.run_once(static_cast<uint32_t>(fake::now_us()), false);
  EXPECT_FALSE(oot.estimator().flying());  // landed: back to the ground model
}

// Before the HooksInit test: the hooks' task flag is per process (ctest runs each test alone).
TEST_F(OotEstimatorTest, AFailedTaskCreationFailsTheSelfTestAndSaysSo) {
  fake::task_create_result = -1;  // errCOULD_NOT_ALLOCATE_REQUIRED_MEMORY
  estimatorOutOfTreeInit();
  EXPECT_FALSE(estimatorOutOfTreeTest());
  ASSERT_EQ(fake::console.size(), 1u);
  EXPECT_NE(fake::console[0].find("FAILED to create the estimator task"), std::string::npos) << fake::console[0];
  // No task: the next init tries again (HooksInit… below then creates it).
}

TEST_F(OotEstimatorTest, HooksInitStartTheTaskAndTheStabilizerReadsThePublishedState) {
  landlocParams.startX = 1.5f;
  landlocParams.startY = -0.5f;
  landlocParams.startStd = 0.01f;  // known start
  estimatorOutOfTreeInit();
  EXPECT_TRUE(estimatorOutOfTreeTest());
  EXPECT_NE(fake::created_task, nullptr);
  state_t s{};
  estimatorOutOfTree(&s, 1);
  EXPECT_FLOAT_EQ(s.position.x, 1.5f);
  EXPECT_FLOAT_EQ(s.position.y, -0.5f);
  EXPECT_FLOAT_EQ(s.attitude.roll, 0.0f);
  // Barometer and others are counted and ignored, never fused.
  measurement_t baro{};
  baro.type = MeasurementTypeBarometer;
  estimatorEnqueue(&baro);
  oot_estimator().run_once(static_cast<uint32_t>(fake::now_us()), true);
  EXPECT_EQ(oot_estimator().counters().ignored, 1u);
  EXPECT_EQ(oot_estimator().counters().at_rest, 0u);  // flying: no zero-velocity update
}

}  // namespace
}  // namespace landloc::cf
