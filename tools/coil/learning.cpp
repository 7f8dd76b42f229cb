#include "learning.hpp"

#include <fmt/format.h>

#include "config_settings.hpp"
#include "errors.hpp"
#include "progress.hpp"

namespace coil_tool {

coil_config config_from_settings(const std::vector<std::string>& settings) {
  coil_config config;
  coil_config_init(&config, sizeof config);
  for (const std::string& s : settings) apply_setting(config, s);
  return config;
}

Model learn_from(DemoTicks& demo, const coil_config& config, bool progress) {
  Model m;
  m.path = demo.path;
  const std::vector<coil_channel_def> defs = demo.defs();
  coil_t* raw = nullptr;
  coil_status st = coil_create(&config, defs.data(), static_cast<std::uint32_t>(defs.size()), &raw);
  if (st != COIL_OK) {
    // The recording's header was read by the library, so a refusal here is
    // the configuration's (or a budget too small for these channels).
    fail_with(st, nullptr, demo.path + ": the learner refuses the configuration",
              st == COIL_ERR_INVALID_ARGUMENT || st == COIL_ERR_OUT_OF_MEMORY ? kExitUsage : -1);
  }
  m.coil.reset(raw);
  read_channels(m);
  coil_t* coil = m.coil.get();
  Progress bar("learning from " + demo.path, demo.times.size(), progress);
  std::size_t next_reset = 0;
  const std::uint32_t channels = static_cast<std::uint32_t>(defs.size());
  for (std::size_t k = 0; k < demo.times.size(); ++k) {
    while (next_reset < demo.clock_resets.size() && demo.clock_resets[next_reset] == k) {
      if ((st = coil_clock_reset(coil)) != COIL_OK) fail_with(st, coil, demo.path);
      ++next_reset;
    }
    for (std::uint32_t c = 0; c < channels && st == COIL_OK; ++c)
      st = coil_channel_push(coil, c, demo.values[k][c]);
    if (st == COIL_OK) st = coil_step(coil, demo.times[k], nullptr);
    if (st != COIL_OK)
      fail_with(st, coil, fmt::format("{}: tick {} (t={})", demo.path, k + 1, demo.times[k]),
                kExitBadFile);
    bar.update(k + 1);
  }
  // A reset after the last tick, as the recording has it.
  for (; next_reset < demo.clock_resets.size(); ++next_reset) {
    if ((st = coil_clock_reset(coil)) != COIL_OK) fail_with(st, coil, demo.path);
  }
  return m;
}

}  // namespace coil_tool
