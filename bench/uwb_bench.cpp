// SPDX-License-Identifier: MIT
// USL figures: the simulated duration of one exchange per method with the paper's timing (reply
// delay 850 uus; the paper's 3 ms slot must fit), and the simulator's throughput. Writes the
// "uwb" key of bench/results.json and prints a table.
//   landloc_bench_uwb [--out bench/results.json] [--seconds 20]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/results_file.hpp"
#include "sim/uwb/uwb_testbed.hpp"

using namespace landloc;
using namespace landloc::sim;

namespace {

struct Durations {
  double mean_s = 0, max_s = 0;
  int completed = 0;
};

// Start → last report of the exchange, over `n` exchanges (software latency varies per event).
Durations exchange_duration(uwb::TwrMethod method, int n) {
  UwbTestbed bed(ideal_channel(), 7);
  UwbDevice& a = bed.add(1, {0, 0, 0.8}, 12.0);
  UwbDevice& b = bed.add(2, {3, 1, 0.0}, -9.0);
  UwbDevice& last = method == uwb::TwrMethod::DoubleSided3 ? b : a;
  SimTime end = 0;
  last.on_result = [&](const uwb::RangeResult& r) {
    if (r.status == uwb::RangeStatus::Ok) end = bed.queue().now();
  };
  Durations d;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    end = 0;
    const SimTime start = bed.queue().now();
    a.range_with(2, method);
    bed.run_for(0.01);
    if (end == 0) continue;
    const double s = to_seconds(end - start);
    sum += s;
    d.max_s = std::max(d.max_s, s);
    ++d.completed;
  }
  d.mean_s = d.completed ? sum / d.completed : 0;
  return d;
}

struct Throughput {
  double sim_seconds = 0, wall_seconds = 0;
  uint64_t frames_delivered = 0, events = 0, ranges = 0;
};

// One initiator ranging round-robin with 4 responders, DS-TWR 3-way back to back, with the
// default (data-derived) channel: how many frames per wall second the simulator delivers.
Throughput throughput(double sim_seconds) {
  UwbTestbed bed(ChannelParams{}, 8);
  UwbDevice& md = bed.add(10, {0.5, 0.2, 0.8}, 3.0);
  const Eigen::Vector3d anchors[4] = {{-2, 2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, -2, 0}};
  std::vector<UwbDevice*> ads;
  for (uint8_t i = 0; i < 4; ++i) ads.push_back(&bed.add(i, anchors[i], -10.0 + 6.0 * i));
  const auto t0 = std::chrono::steady_clock::now();
  uint8_t next = 0;
  while (to_seconds(bed.queue().now()) < sim_seconds) {
    md.range_with(next, uwb::TwrMethod::DoubleSided3);
    next = static_cast<uint8_t>((next + 1) % 4);
    bed.run_for(0.003);  // the paper's slot
  }
  Throughput t;
  t.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.sim_seconds = to_seconds(bed.queue().now());
  t.events = bed.queue().executed();
  t.frames_delivered = md.radio().counters().rx_good;
  for (auto* a : ads) {
    t.frames_delivered += a->radio().counters().rx_good;
    for (const auto& r : a->results()) t.ranges += r.has_range;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "bench/results.json";
  double seconds = 20.0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
      if (!(seconds > 0 && seconds < 1e6)) {
        std::fprintf(stderr, "--seconds must be a positive number of simulated seconds\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--out FILE] [--seconds SIM_SECONDS]\n", argv[0]);
      return 2;
    }
  }

  nlohmann::json uwb_json;
  std::printf("%-22s %12s %12s %10s\n", "exchange (850 uus)", "mean (ms)", "max (ms)", "fits 3 ms");
  const struct {
    const char* name;
    uwb::TwrMethod method;
  } methods[] = {{"ss_twr", uwb::TwrMethod::SingleSided},
                 {"ds_twr_3way", uwb::TwrMethod::DoubleSided3},
                 {"ds_twr_4way", uwb::TwrMethod::DoubleSided4}};
  for (const auto& m : methods) {
    const Durations d = exchange_duration(m.method, 200);
    std::printf("%-22s %12.3f %12.3f %10s\n", m.name, d.mean_s * 1e3, d.max_s * 1e3, d.max_s < 3e-3 ? "yes" : "NO");
    uwb_json["exchange_duration_s"][m.name] = {{"mean", d.mean_s}, {"max", d.max_s}, {"completed", d.completed}};
  }
  const Throughput t = throughput(seconds);
  const double fps = static_cast<double>(t.frames_delivered) / t.wall_seconds;
  std::printf("\nsimulator: %.1f s simulated in %.3f s wall: %.0f frames delivered/s, %.0f events/s, "
              "%.0fx real time, %llu ranges\n",
              t.sim_seconds, t.wall_seconds, fps, static_cast<double>(t.events) / t.wall_seconds,
              t.sim_seconds / t.wall_seconds, static_cast<unsigned long long>(t.ranges));
  uwb_json["throughput"] = {{"sim_seconds", t.sim_seconds},           {"wall_seconds", t.wall_seconds},
                            {"frames_delivered", t.frames_delivered}, {"frames_per_wall_second", fps},
                            {"events_per_wall_second", static_cast<double>(t.events) / t.wall_seconds},
                            {"realtime_factor", t.sim_seconds / t.wall_seconds}};
  if (!landloc::bench::merge_results(out, {{"uwb", uwb_json}})) return 1;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
