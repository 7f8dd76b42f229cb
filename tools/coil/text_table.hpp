// Columns of text, left-aligned, padded to the widest cell, two spaces
// apart, the first row a header underlined with dashes.
#pragma once

#include <string>
#include <vector>

namespace coil_tool {

std::string text_table(const std::vector<std::vector<std::string>>& rows);

}  // namespace coil_tool
