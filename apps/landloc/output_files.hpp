// SPDX-License-Identifier: MIT
// Everything landloc writes goes through here: to a temporary file beside the target, then a
// rename, so a reader never sees half a file and a failed run leaves no partial output.
#pragma once

#include <string>

namespace landloc::app {

bool write_file_atomically(const std::string& path, const std::string& contents, std::string* error);
bool make_directory(const std::string& path, std::string* error);

}  // namespace landloc::app
