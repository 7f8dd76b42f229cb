#include "model/channels.hpp"

#include <cmath>
#include <cstring>

namespace coil {

namespace {

// Well-formed UTF-8 (RFC 3629): no overlong forms, no surrogates, nothing
// past U+10FFFF.
bool utf8_valid(const char* s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s);
  while (*p) {
    const unsigned c = *p;
    int extra;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c < 0x80) {
      extra = 0;
    } else if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2;
      if (c == 0xE0) lo = 0xA0;  // overlong
      if (c == 0xED) hi = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3;
      if (c == 0xF0) lo = 0x90;  // overlong
      if (c == 0xF4) hi = 0x8F;  // past U+10FFFF
    } else {
      return false;
    }
    ++p;
    for (int k = 0; k < extra; ++k, ++p) {
      const unsigned b = *p;
      if (k == 0 ? (b < lo || b > hi) : (b & 0xC0) != 0x80) return false;
    }
  }
  return true;
}

constexpr std::size_t kMaxNameBytes = COIL_MAX_NAME_BYTES;

// strlen, but reads no further than `limit` bytes (returns limit when no
// NUL came before).
std::size_t bounded_length(const char* s, std::size_t limit) {
  std::size_t n = 0;
  while (n < limit && s[n] != '\0') ++n;
  return n;
}

// The field of a definition if the caller's struct_size covers it.
#define COIL_DEF_HAS(def, field) \
  ((def).struct_size >= offsetof(coil_channel_def, field) + sizeof((def).field))

}  // namespace

coil_status ChannelSet::validate(const coil_channel_def* defs, std::uint32_t count,
                                 ErrorText& error, const char* fn) {
  if (count == 0)
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: channel_count is 0 (declare at least one action and one "
                     "perception channel)",
                     fn);
  if (defs == nullptr) return error.set(COIL_ERR_NULL_ARGUMENT, "{}: channels is NULL", fn);
  if (count > kMaxChannels)
    return error.set(COIL_ERR_INVALID_ARGUMENT, "{}: channel_count is {} (at most {} channels)", fn,
                     count, kMaxChannels);
  std::uint32_t actions = 0, perceptions = 0;
  std::size_t label_name_bytes = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const coil_channel_def& d = defs[i];
    if (d.struct_size < offsetof(coil_channel_def, weight) + sizeof(double))
      return error.set(COIL_ERR_STRUCT_SIZE,
                       "{}: channels[{}].struct_size is {} (expected at least {}; "
                       "fill it with coil_channel_def_init)",
                       fn, i, d.struct_size, offsetof(coil_channel_def, weight) + sizeof(double));
    if (d.name == nullptr)
      return error.set(COIL_ERR_NULL_ARGUMENT, "{}: channels[{}].name is NULL", fn, i);
    if (d.name[0] == '\0')
      return error.set(COIL_ERR_INVALID_ARGUMENT, "{}: channels[{}].name is empty", fn, i);
    if (bounded_length(d.name, kMaxNameBytes + 1) > kMaxNameBytes)
      return error.set(COIL_ERR_INVALID_ARGUMENT, "{}: channels[{}].name is longer than {} bytes",
                       fn, i, kMaxNameBytes);
    if (!utf8_valid(d.name))
      return error.set(COIL_ERR_INVALID_ARGUMENT, "{}: channels[{}].name is not valid UTF-8", fn,
                       i);
    for (std::uint32_t j = 0; j < i; ++j)
      if (std::strcmp(defs[j].name, d.name) == 0)
        return error.set(COIL_ERR_INVALID_ARGUMENT,
                         "{}: channels[{}].name \"{}\" duplicates channels[{}].name", fn, i, d.name,
                         j);
    if (d.kind != COIL_KIND_ACTION && d.kind != COIL_KIND_PERCEPTION)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: channels[{}] (\"{}\").kind is {} (expected "
                       "COIL_KIND_ACTION or COIL_KIND_PERCEPTION)",
                       fn, i, d.name, d.kind);
    bool action = d.kind == COIL_KIND_ACTION;
    if (d.labels == nullptr)
      return error.set(COIL_ERR_NULL_ARGUMENT, "{}: channels[{}] (\"{}\").labels is NULL", fn, i,
                       d.name);
    std::uint32_t min_labels = action ? 2 : 1;
    if (d.label_count < min_labels || d.label_count > kMaxLabels)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: channels[{}] (\"{}\").label_count is {} (expected {}..{})", fn, i,
                       d.name, d.label_count, min_labels, kMaxLabels);
    bool rest_found = false;
    for (std::uint32_t k = 0; k < d.label_count; ++k) {
      if (!std::isfinite(d.labels[k]))
        return error.set(COIL_ERR_BAD_VALUE, "{}: channels[{}] (\"{}\").labels[{}] is not finite",
                         fn, i, d.name, k);
      for (std::uint32_t m = 0; m < k; ++m)
        if (d.labels[m] == d.labels[k])
          return error.set(COIL_ERR_INVALID_ARGUMENT,
                           "{}: channels[{}] (\"{}\").labels[{}] repeats labels[{}] ({})", fn, i,
                           d.name, k, m, d.labels[k]);
      if (d.labels[k] == d.rest) rest_found = true;
      if (d.label_names != nullptr) {
        const char* ln = d.label_names[k];
        if (ln == nullptr)
          return error.set(COIL_ERR_NULL_ARGUMENT,
                           "{}: channels[{}] (\"{}\").label_names[{}] is NULL", fn, i, d.name, k);
        const std::size_t n = bounded_length(ln, kMaxNameBytes + 1);
        if (n > kMaxNameBytes || !utf8_valid(ln))
          return error.set(COIL_ERR_INVALID_ARGUMENT,
                           "{}: channels[{}] (\"{}\").label_names[{}] is not valid UTF-8 of at "
                           "most {} bytes",
                           fn, i, d.name, k, kMaxNameBytes);
        label_name_bytes += n + 1;
        if (label_name_bytes > COIL_MAX_LABEL_NAMES_BYTES)
          return error.set(COIL_ERR_INVALID_ARGUMENT,
                           "{}: channels[{}] (\"{}\").label_names[{}] takes the label names of "
                           "the channels past COIL_MAX_LABEL_NAMES_BYTES ({} bytes with their "
                           "NULs)",
                           fn, i, d.name, k, static_cast<int>(COIL_MAX_LABEL_NAMES_BYTES));
      }
    }
    if (!rest_found)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: channels[{}] (\"{}\").rest is {}, which is not among its "
                       "labels",
                       fn, i, d.name, d.rest);
    if (!action && d.role != COIL_ROLE_EVENT && d.role != COIL_ROLE_SEGMENT)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: channels[{}] (\"{}\").role is {} (expected COIL_ROLE_EVENT "
                       "or COIL_ROLE_SEGMENT)",
                       fn, i, d.name, d.role);
    if (d.scale != COIL_SCALE_ORDINAL && d.scale != COIL_SCALE_NOMINAL)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: channels[{}] (\"{}\").scale is {} (expected "
                       "COIL_SCALE_ORDINAL or COIL_SCALE_NOMINAL)",
                       fn, i, d.name, d.scale);
    if (d.snap != 0 && d.snap != 1)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: channels[{}] (\"{}\").snap is {} (expected 0 or 1)", fn, i, d.name,
                       d.snap);
    // Bounded both ways, so that a distance (a mean of weighted label
    // distances) is never infinite and never rounds a difference to 0.
    if (!(d.weight >= 1e-100 && d.weight <= 1e100))
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: channels[{}] (\"{}\").weight is {} (expected 1e-100..1e100)", fn, i,
                       d.name, d.weight);
    (action ? actions : perceptions) += 1;
  }
  if (actions == 0)
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: channels declares no action channel (need at least one)", fn);
  if (perceptions == 0)
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: channels declares no perception channel (need at least one)", fn);
  return COIL_OK;
}

namespace {
char* copy_string(Arena& arena, const char* s) {
  std::size_t n = std::strlen(s) + 1;
  char* p = arena.alloc_array<char>(n);
  if (p) std::memcpy(p, s, n);
  return p;
}
}  // namespace

bool ChannelSet::init(Arena& arena, const coil_channel_def* defs, std::uint32_t count) {
  count_ = count;
  std::uint32_t n_action = 0, n_perception = 0;
  for (std::uint32_t i = 0; i < count; ++i)
    (defs[i].kind == COIL_KIND_ACTION ? n_action : n_perception) += 1;
  channels_ = arena.alloc_array<Channel>(count);
  action_slots_ = arena.alloc_array<ChannelSlot>(n_action);
  perception_slots_ = arena.alloc_array<ChannelSlot>(n_perception);
  action_globals_ = arena.alloc_array<std::uint32_t>(n_action);
  perception_globals_ = arena.alloc_array<std::uint32_t>(n_perception);
  std::uint32_t a = 0, p = 0, a_dims = 0, p_dims = 0;
  Span event_mask = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const coil_channel_def& d = defs[i];
    bool action = d.kind == COIL_KIND_ACTION;
    std::uint32_t k = action ? a++ : p++;
    char* name = copy_string(arena, d.name);
    // Label names, copied like the channel's name (counted while measuring,
    // so they are in the estimate): the array, then each string.
    const char** label_names = nullptr;
    bool names_ok = true;
    if (d.label_names != nullptr) {
      label_names = arena.alloc_array<const char*>(d.label_count);
      names_ok = label_names != nullptr || arena.measuring_only();
      for (std::uint32_t m = 0; m < d.label_count; ++m) {
        char* copy = copy_string(arena, d.label_names[m]);
        if (label_names) label_names[m] = copy;
        names_ok = names_ok && (copy != nullptr || arena.measuring_only());
      }
    }
    double* labels = arena.alloc_array<double>(d.label_count);
    double* positions = arena.alloc_array<double>(d.label_count);
    std::uint32_t dims = d.scale == COIL_SCALE_NOMINAL ? d.label_count : 1;
    std::uint32_t& side_dims = action ? a_dims : p_dims;
    std::uint32_t offset = side_dims;
    side_dims += dims;
    if (!action && d.role == COIL_ROLE_EVENT) event_mask |= Span(1) << k;
    if (arena.measuring_only()) continue;
    if (!channels_ || !name || !labels || !positions || !names_ok) return false;
    std::uint32_t rest = 0;
    double lowest = d.labels[0], highest = d.labels[0];
    for (std::uint32_t m = 0; m < d.label_count; ++m) {
      labels[m] = d.labels[m];
      if (d.labels[m] == d.rest) rest = m;
      if (d.labels[m] < lowest) lowest = d.labels[m];
      if (d.labels[m] > highest) highest = d.labels[m];
    }
    // Halves, so that labels near +-DBL_MAX give a finite range.
    const double half_range = highest / 2.0 - lowest / 2.0;
    for (std::uint32_t m = 0; m < d.label_count; ++m) {
      double at = 0.0;
      if (d.label_count > 1) {
        const double span = highest - lowest;
        at = std::isfinite(span) && span > 0.0 ? (d.labels[m] - lowest) / span
             : half_range > 0.0                ? (d.labels[m] / 2.0 - lowest / 2.0) / half_range
                                               : 0.0;
        if (at < 0.0) at = 0.0;
        if (at > 1.0) at = 1.0;
      }
      positions[m] = at;
    }
    Channel& c = channels_[i];
    c.name = name;
    c.label_names = label_names;
    c.kind = d.kind;
    c.role = action ? COIL_ROLE_EVENT : d.role;
    c.snap = d.snap != 0;
    c.side_index = k;
    ChannelSlot& s = action ? action_slots_[k] : perception_slots_[k];
    s.offset = offset;
    s.dims = dims;
    s.scale = d.scale == COIL_SCALE_NOMINAL ? Scale::nominal : Scale::ordinal;
    s.weight = d.weight;
    s.label_count = d.label_count;
    s.labels = labels;
    s.positions = positions;
    s.lowest = lowest;
    s.half_range = half_range;
    s.rest_index = rest;
    (action ? action_globals_ : perception_globals_)[k] = i;
  }
  action_space_ = SideSpace{n_action, a_dims, action_slots_};
  perception_space_ = SideSpace{n_perception, p_dims, perception_slots_};
  event_role_mask_ = event_mask;
  return true;
}

bool ChannelSet::label_index(std::uint32_t i, double value, std::uint32_t* out) const {
  if (!std::isfinite(value)) return false;
  const ChannelSlot& s = slot(i);
  std::uint32_t best = 0;
  double best_d = std::fabs(value - s.labels[0]);
  for (std::uint32_t k = 1; k < s.label_count; ++k) {
    double d = std::fabs(value - s.labels[k]);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  if (best_d != 0.0 && !channels_[i].snap) return false;
  *out = best;
  return true;
}

std::int32_t ChannelSet::find(const char* name) const {
  for (std::uint32_t i = 0; i < count_; ++i)
    if (std::strcmp(channels_[i].name, name) == 0) return static_cast<std::int32_t>(i);
  return -1;
}

}  // namespace coil
