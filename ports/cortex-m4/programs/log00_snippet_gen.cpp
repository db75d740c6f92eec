// SPDX-License-Identifier: MIT
// Build-time generator for the EKF MCU program: reads the UTIL log00 uSD log (Crazyflie, LPS
// TWR, static on the floor; shared/data/README §2) with landloc's io/ reader and writes a header
// with the first 2 s after the first range: IMU (rad/s, m/s²), ToF (m) and TWR ranges with the
// 0607 survey's anchor positions (shared/data/util/surveys/anchors_0607.csv, found beside the
// log's folder). UTIL data: no licence granted; generated at build time, never committed.
//   log00_snippet_gen <log00> <out.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "io/usd_log_reader.hpp"

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kG = 9.81;
constexpr uint64_t kSnippetUs = 2'000'000;

int fail(const std::string& m) {
  std::fprintf(stderr, "log00_snippet_gen: %s\n", m.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: log00_snippet_gen <log00> <out.hpp>");
  const std::filesystem::path log_path = argv[1];
  const auto read = landloc::io::read_usd_log_file(log_path);
  if (!read.ok()) return fail(log_path.string() + ": " + read.error.message);
  const std::filesystem::path survey = log_path.parent_path().parent_path() / "surveys" / "anchors_0607.csv";
  std::ifstream in(survey);
  if (!in) return fail(survey.string() + ": cannot open");
  std::map<int, std::tuple<double, double, double>> anchors;
  std::string line;
  std::getline(in, line);  // header id,x,y,z
  while (std::getline(in, line)) {
    int id = 0;
    double x = 0, y = 0, z = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf", &id, &x, &y, &z) == 4) anchors[id] = {x, y, z};
  }
  const auto& log = read.log;
  const auto* gyro = log.find("estGyroscope");
  const auto* acc = log.find("estAcceleration");
  const auto* tof = log.find("estTOF");
  const auto* dist = log.find("estDistance");
  if (!gyro || !acc || !tof || !dist) return fail("log lacks estGyroscope/estAcceleration/estTOF/estDistance");
  const uint64_t t0 = dist->timestamps_us().front();
  // Events in time order: kind 0 IMU (gyro at that time + the latest accelerometer), 1 ToF, 2 range.
  struct Ev {
    uint64_t t;
    int kind;
    double v[4];
  };
  std::vector<Ev> ev;
  size_t a = 0;
  for (size_t i = 0; i < gyro->size(); ++i) {
    const uint64_t t = gyro->timestamps_us()[i];
    if (t < t0 || t > t0 + kSnippetUs) continue;
    while (a + 1 < acc->size() && acc->timestamps_us()[a + 1] <= t) ++a;
    ev.push_back({t, 0, {gyro->value(i, 0) * kDegToRad, gyro->value(i, 1) * kDegToRad, gyro->value(i, 2) * kDegToRad, 0}});
    ev.push_back({t, 3, {acc->value(a, 0) * kG, acc->value(a, 1) * kG, acc->value(a, 2) * kG, 0}});
  }
  for (size_t i = 0; i < tof->size(); ++i) {
    const uint64_t t = tof->timestamps_us()[i];
    if (t >= t0 && t <= t0 + kSnippetUs) ev.push_back({t, 1, {tof->value(i, 0) * 1e-3, 0, 0, 0}});
  }
  for (size_t i = 0; i < dist->size(); ++i) {
    const uint64_t t = dist->timestamps_us()[i];
    const int id = static_cast<int>(dist->value(i, 0));
    if (t < t0 || t > t0 + kSnippetUs || !anchors.count(id)) continue;
    const auto [x, y, z] = anchors[id];
    ev.push_back({t, 2, {x, y, z, dist->value(i, 1)}});
  }
  std::stable_sort(ev.begin(), ev.end(), [](const Ev& p, const Ev& q) { return p.t < q.t; });
  std::ostringstream h;
  h.precision(9);
  h << std::scientific;  // "1.000000000e+00f": a valid float literal for every value, exact to the bit
  h << "// Generated from UTIL log00 (no licence granted; research use only). Do not commit.\n#pragma once\n"
    << "#include <cstdint>\nstruct Log00Event { uint32_t t_us; uint8_t kind; float v[4]; };\n"
    << "// kind 0: gyro rad/s, 3: accelerometer m/s² (pairs with the preceding gyro), 1: ToF m, 2: range (x, y, z, d)\n"
    << "inline constexpr int kLog00EventCount = " << std::defaultfloat << ev.size() << ";\ninline constexpr Log00Event kLog00Events[] = {\n";
  for (const auto& e : ev) {
    h << "  {" << std::defaultfloat << (e.t - t0) << "u, " << e.kind << std::scientific << ", {" << static_cast<float>(e.v[0]) << "f, " << static_cast<float>(e.v[1])
      << "f, " << static_cast<float>(e.v[2]) << "f, " << static_cast<float>(e.v[3]) << "f}},\n";
  }
  h << "};\n";
  std::ofstream out(argv[2]);
  out << h.str();
  return out ? 0 : fail(std::string(argv[2]) + ": cannot write");
}
