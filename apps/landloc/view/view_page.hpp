// SPDX-License-Identifier: MIT
// The page `landloc view` writes: page.html with viewer.css, the bundled script (three.js and
// src/*.js, built by bundle.cmake) and the run's data inlined, so that one file opens offline
// from disk.
#pragma once

#include <optional>
#include <string>

namespace landloc::app::view {

// Empty when this build holds the viewer; otherwise why not (npm or node missing at build time).
std::string unavailable_reason();

// The whole HTML page; `title` is plain text, `data_json` the viewer's input (view_inputs.hpp).
std::string page_html(const std::string& title, const std::string& data_json);

}  // namespace landloc::app::view
