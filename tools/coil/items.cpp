#include "items.hpp"

#include <fmt/format.h>

#include <cmath>

#include "errors.hpp"
#include "text_table.hpp"

namespace coil_tool {

std::vector<ItemRow> read_items(const Model& model) {
  const coil_t* coil = model.coil.get();
  std::uint32_t n = 0;
  coil_status st = coil_item_count(coil, &n);
  if (st != COIL_OK) fail_with(st, coil, model.path);
  std::vector<ItemRow> items(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    ItemRow& r = items[i];
    r.prototype.resize(model.channels.size());
    coil_item_info info{};
    info.struct_size = sizeof info;
    info.prototype = r.prototype.data();
    info.prototype_capacity = static_cast<std::uint32_t>(r.prototype.size());
    if ((st = coil_item_get(coil, i, &info)) != COIL_OK) fail_with(st, coil, model.path);
    r.id = info.id;
    r.kind = info.kind;
    r.support = info.support;
    r.a_span = info.a_span;
    r.p_span = info.p_span;
    r.radius_a = info.radius_a;
    r.radius_p = info.radius_p;
    r.mutual_information = info.mutual_information;
    r.created_at = info.created_at;
  }
  return items;
}

const char* item_kind_letter(std::int32_t kind) {
  return kind == COIL_ITEM_MOTIVATION ? "M" : kind == COIL_ITEM_EXPECTATION ? "E" : "-";
}

std::string span_text(const Model& model, std::uint64_t span) {
  std::string s;
  for (const ChannelInfo& c : model.channels) {
    if ((span >> c.index) & 1) s += (s.empty() ? "" : ", ") + c.name;
  }
  return "{" + s + "}";
}

std::string prototype_text(const Model& model, const ItemRow& item, std::uint64_t span) {
  std::string s;
  for (const ChannelInfo& c : model.channels) {
    if (!((span >> c.index) & 1)) continue;
    const double v = item.prototype[c.index];
    // A prototype on a label is that label; between labels, a mean.
    const std::string one = c.find_label(v) >= 0 ? c.name + "=" + c.value_text(v)
                                                 : c.name + "~" + fmt::format("{:.3g}", v);
    s += (s.empty() ? "" : " ") + one;
  }
  return s;
}

std::string items_table(const Model& model, const std::vector<ItemRow>& items) {
  std::vector<std::vector<std::string>> cells = {{"id", "kind", "P-span", "P-prototype", "r_p",
                                                  "A-span", "A-prototype", "r_a", "I", "support",
                                                  "made at"}};
  for (const ItemRow& it : items) {
    cells.push_back({std::to_string(it.id), item_kind_letter(it.kind), span_text(model, it.p_span),
                     prototype_text(model, it, it.p_span), fmt::format("{:.3f}", it.radius_p),
                     span_text(model, it.a_span), prototype_text(model, it, it.a_span),
                     fmt::format("{:.3f}", it.radius_a),
                     fmt::format("{:.3f}", it.mutual_information), std::to_string(it.support),
                     fmt::format("{:.1f} s", it.created_at)});
  }
  return text_table(cells);
}

namespace {

void span_json(JsonWriter& j, const std::string& key, const Model& model, std::uint64_t span) {
  j.key(key).begin_array();
  for (const ChannelInfo& c : model.channels) {
    if ((span >> c.index) & 1) j.value(c.name);
  }
  j.end_array();
}

}  // namespace

void items_json(JsonWriter& j, const Model& model, const std::vector<ItemRow>& items) {
  j.key("items").begin_array();
  for (const ItemRow& it : items) {
    j.begin_object();
    j.field("id", it.id);
    j.field("kind", it.kind == COIL_ITEM_MOTIVATION ? "motivation" : "expectation");
    span_json(j, "p_span", model, it.p_span);
    span_json(j, "a_span", model, it.a_span);
    j.key("prototype").begin_object();
    for (const ChannelInfo& c : model.channels) {
      if (((it.a_span | it.p_span) >> c.index) & 1) j.field(c.name, it.prototype[c.index]);
    }
    j.end_object();
    j.field("radius_p", it.radius_p);
    j.field("radius_a", it.radius_a);
    j.field("mutual_information", it.mutual_information);
    j.field("support", it.support);
    j.field("created_at", it.created_at);
    j.end_object();
  }
  j.end_array();
}

}  // namespace coil_tool
