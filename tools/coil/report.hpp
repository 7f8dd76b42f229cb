// `coil report MODEL [DEMO] -o FILE.html`: one self-contained page (inline
// CSS and JS, no network) drawn from the model's data embedded as JSON.
#pragma once

#include <string>

#include "demo.hpp"
#include "model.hpp"

namespace coil_tool {

// The page's HTML; demo may be nullptr.
std::string report_html(const Model& model, const DemoTicks* demo);

}  // namespace coil_tool
