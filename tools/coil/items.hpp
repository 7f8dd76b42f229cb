// The items of long-term memory (coil_item_get), as a table or JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "json_writer.hpp"
#include "model.hpp"

namespace coil_tool {

struct ItemRow {
  std::uint32_t id = 0;
  std::int32_t kind = COIL_ITEM_MOTIVATION;
  std::uint32_t support = 0;
  std::uint64_t a_span = 0, p_span = 0;  // bit i: channel i (all channels' numbering)
  double radius_a = 0, radius_p = 0, mutual_information = 0, created_at = 0;
  std::vector<double> prototype;  // one per channel; NaN outside the spans
};

std::vector<ItemRow> read_items(const Model& model);

// "M" or "E".
const char* item_kind_letter(std::int32_t kind);
// "{rotation, motion}"
std::string span_text(const Model& model, std::uint64_t span);
// "rotation=1 motion~0.42": each spanned channel's prototype: the label
// (its name when the channel has names) when it is on one, else its value.
std::string prototype_text(const Model& model, const ItemRow& item, std::uint64_t span);

std::string items_table(const Model& model, const std::vector<ItemRow>& items);
void items_json(JsonWriter& j, const Model& model, const std::vector<ItemRow>& items);

}  // namespace coil_tool
