// SPDX-License-Identifier: MIT
// Compares the output of a test program's host build with its MCU build, line by line and
// token by token: tokens with a '.' are floats (runtime/report.cpp writes every float with
// one) and must agree within |a − b| ≤ atol + rtol·max(|a|, |b|); every other token must be
// the same text. Exit status 0 when all lines agree, 1 otherwise.
//   compare_outputs <host.txt> <mcu.txt> [rtol] [atol]
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> lines_of(const char* path, bool* ok) {
  std::ifstream in(path);
  *ok = static_cast<bool>(in);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> tokens_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

bool is_float(const std::string& token, double* value) {
  if (token.find('.') == std::string::npos) return false;
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return end != nullptr && *end == '\0';
}

bool tokens_agree(const std::string& a, const std::string& b, double rtol, double atol) {
  double x = 0, y = 0;
  if (is_float(a, &x) && is_float(b, &y)) {
    if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y);
    if (std::isinf(x) || std::isinf(y)) return x == y;
    return std::abs(x - y) <= atol + rtol * std::max(std::abs(x), std::abs(y));
  }
  return a == b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 5) {
    std::cerr << "usage: compare_outputs <host.txt> <mcu.txt> [rtol] [atol]\n";
    return 2;
  }
  const double rtol = argc > 3 ? std::atof(argv[3]) : 1e-5;
  const double atol = argc > 4 ? std::atof(argv[4]) : 1e-6;
  bool host_ok = false, mcu_ok = false;
  const std::vector<std::string> host = lines_of(argv[1], &host_ok);
  const std::vector<std::string> mcu = lines_of(argv[2], &mcu_ok);
  if (!host_ok || !mcu_ok) {
    std::cerr << "compare_outputs: cannot read " << (host_ok ? argv[2] : argv[1]) << "\n";
    return 1;
  }
  int mismatches = 0;
  const size_t n = std::max(host.size(), mcu.size());
  for (size_t k = 0; k < n; ++k) {
    const std::string h = k < host.size() ? host[k] : "<missing line>";
    const std::string m = k < mcu.size() ? mcu[k] : "<missing line>";
    const std::vector<std::string> th = tokens_of(h), tm = tokens_of(m);
    bool same = th.size() == tm.size();
    for (size_t t = 0; same && t < th.size(); ++t) same = tokens_agree(th[t], tm[t], rtol, atol);
    if (!same && ++mismatches <= 10) std::cout << "line " << k + 1 << " differs:\n  host: " << h << "\n  mcu:  " << m << "\n";
  }
  if (host.empty()) {
    std::cout << "compare_outputs: the host program printed nothing\n";
    return 1;
  }
  std::cout << (mismatches == 0 ? "host and MCU agree on all " : "host and MCU differ on ")
            << (mismatches == 0 ? n : static_cast<size_t>(mismatches)) << " lines (rtol " << rtol << ", atol " << atol
            << ")\n";
  return mismatches == 0 ? 0 : 1;
}
