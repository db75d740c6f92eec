// SPDX-License-Identifier: MIT
#include "apps/landloc/view/view_command.hpp"

#include <cstdio>

#include "apps/landloc/output_files.hpp"
#include "apps/landloc/view/view_inputs.hpp"
#include "apps/landloc/view/view_page.hpp"

namespace landloc::app {

int view_command(const std::string& dir) {
  const std::string unavailable = view::unavailable_reason();
  if (!unavailable.empty()) {
    std::fprintf(stderr,
                 "landloc: view: this landloc was built without the browser viewer (%s). Install nodejs and npm "
                 "(scripts/setup.sh), make the npm registry reachable, and rebuild.\n",
                 unavailable.c_str());
    return 3;
  }
  std::string error;
  const auto in = view::read_inputs(dir, &error);
  if (!in) {
    std::fprintf(stderr, "landloc: view: %s\n", error.c_str());
    return 2;
  }
  const std::string page = view::page_html("landloc view: " + in->description, in->data_json);
  const std::string out = dir + "/view.html";
  if (!write_file_atomically(out, page, &error)) {
    std::fprintf(stderr, "landloc: view: %s\n", error.c_str());
    return 2;
  }
  std::printf("%s: %zu %s, %zu anchors, %zu samples, %zu ranges, t %.2f–%.2f s -> %s (%.1f MB)\n",
              in->description.c_str(), in->drones, in->kind == "run" ? "MDs" : "drone", in->anchors, in->samples,
              in->ranges, in->t_begin_s, in->t_end_s, out.c_str(), static_cast<double>(page.size()) / 1e6);
  return 0;
}

}  // namespace landloc::app
