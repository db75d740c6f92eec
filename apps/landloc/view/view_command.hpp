// SPDX-License-Identifier: MIT
// `landloc view DIR`: writes DIR/view.html, a self-contained 3D viewer of a run or replay output.
#pragma once

#include <string>

namespace landloc::app {

// 0 on success; 2 on bad input (nothing written); 3 when this build has no viewer bundle.
int view_command(const std::string& dir);

}  // namespace landloc::app
