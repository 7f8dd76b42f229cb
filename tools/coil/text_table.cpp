#include "text_table.hpp"

#include <algorithm>

namespace coil_tool {

std::string text_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    if (width.size() < row.size()) width.resize(row.size(), 0);
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  std::string out;
  auto line = [&](const std::vector<std::string>& row) {
    std::string l;
    for (std::size_t c = 0; c < row.size(); ++c) {
      l += row[c];
      if (c + 1 < row.size()) l += std::string(width[c] - row[c].size() + 2, ' ');
    }
    while (!l.empty() && l.back() == ' ') l.pop_back();  // an empty last cell
    out += l + "\n";
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    line(rows[r]);
    if (r == 0) {
      std::vector<std::string> dashes;
      for (std::size_t c = 0; c < rows[0].size(); ++c) dashes.emplace_back(width[c], '-');
      line(dashes);
    }
  }
  return out;
}

}  // namespace coil_tool
