// What a model file holds that the public API does not hand out: each
// channel's role, scale and weight, the configuration it learned with, its
// items' prototypes as coordinates, and the perception channels found
// relevant.  `coil explain` needs them to say which items matched a state
// and why one decided.  Read from the layout docs/FORMAT.md documents
// (version 1), after coil_load has accepted the same bytes, so a failure
// here means a format this tool does not know, and says so.
#pragma once

#include <coil/coil.h>

#include <cstdint>
#include <string>
#include <vector>

namespace coil_tool {

struct SchemaChannel {
  std::int32_t kind = 0, role = 0, scale = 0, snap = 0;
  double weight = 1.0, rest = 0.0;
  std::vector<double> labels;
  std::string name;
};

// An item as LTM holds it: prototypes as coordinates of their side's space
// (docs/FORMAT.md "A-value"), spans as masks over that side's channels.
struct StoredItem {
  std::uint32_t id = 0;
  bool motivation = false;
  std::uint64_t a_span = 0, p_span = 0;  // side-local bits
  double radius_a = 0, radius_p = 0, mutual_information = 0;
  std::uint32_t support = 0;
  double created_at = 0;
  std::vector<double> a, p;
};

struct ModelSections {
  std::uint32_t format_version = 0;
  std::vector<SchemaChannel> channels;
  coil_config config{};           // CONF, with the callbacks and allocator NULL
  std::vector<StoredItem> items;  // LTM's age order, coil_item_get's
  std::uint64_t relevant = 0;     // perception-side mask: channels act mode uses
  // WHLD (optional; docs/DESIGN.md "Withheld actions"): one byte per
  // relevance cell, the marginal cells (action channel a, perception
  // channel c, a's label x, c's label y) pair by pair, then the anchored
  // ones (cell x strata + the anchor's label); empty if the file has none.
  std::vector<std::uint8_t> withheld;
  std::uint32_t strata = 0;  // RELV's
  std::int32_t anchor = -1;  // RELV's: the anchor's perception index, or -1
};

// Reads the sections of a model's bytes; `what` names it in messages.
ModelSections read_model_sections(const std::vector<unsigned char>& bytes, const std::string& what);
// The model of a live instance (coil_save into a buffer), read the same way.
ModelSections read_model_sections(const coil_t* coil, const std::string& what);

}  // namespace coil_tool
