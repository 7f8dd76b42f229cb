// --record: the recording a trial writes while its imitator observes,
// replayed into a fresh instance with the trial's configuration
// (coil_recording_replay), learns what the trial learned: the same items,
// described the same, and the same learning counters, for Tasks 1 and 2.
#include <cstdio>
#include <string>
#include <vector>

#include "check.hpp"
#include "experiment.hpp"
#include "imitator.hpp"
#include "settings.hpp"

using namespace arena;

namespace {

// The instance a recording replays into, its items read as Learner reads
// them.
struct Replayed {
  coil_t* h = nullptr;
  ~Replayed() { coil_destroy(h); }
};

std::vector<ItemTrace> items_of(coil_t* h, std::size_t channels) {
  uint32_t n = 0;
  CHECK(coil_item_count(h, &n) == COIL_OK);
  std::vector<ItemTrace> out(n);
  for (uint32_t i = 0; i < n; ++i) {
    out[i].prototype.assign(channels, 0.0);
    out[i].info.struct_size = sizeof out[i].info;
    out[i].info.prototype = out[i].prototype.data();
    out[i].info.prototype_capacity = static_cast<uint32_t>(channels);
    CHECK(coil_item_get(h, i, &out[i].info) == COIL_OK);
    out[i].info.prototype = nullptr;
  }
  return out;
}

template <class Trial>
void check_replay(const ArenaConfig& cfg, const Trial& r, const std::string& path,
                  const std::vector<ChannelSpec>& layout) {
  coil_recording_reader* reader = nullptr;
  CHECK(coil_recording_reader_open_file(path.c_str(), nullptr, &reader) == COIL_OK);
  if (reader == nullptr) return;
  uint32_t n = 0;
  CHECK(coil_recording_reader_channel_count(reader, &n) == COIL_OK && n == layout.size());
  std::vector<coil_channel_def> defs(n);
  for (uint32_t i = 0; i < n; ++i) {
    coil_channel_def_init(&defs[i], sizeof defs[i]);
    CHECK(coil_recording_reader_get_channel(reader, i, &defs[i]) == COIL_OK);
    CHECK(layout[i].name == defs[i].name);
  }
  Replayed fresh;
  CHECK(coil_create(&cfg.learner.config, defs.data(), n, &fresh.h) == COIL_OK);
  const coil_status s = coil_recording_replay(fresh.h, reader);
  if (s != COIL_OK) std::fprintf(stderr, "replay: %s\n", coil_error_get(fresh.h));
  CHECK(s == COIL_OK);
  coil_recording_reader_close(reader);

  // The items, described by a learner of the same channels.
  Learner describer(layout, cfg.learner);
  std::vector<std::string> items;
  for (const ItemTrace& it : items_of(fresh.h, layout.size()))
    items.push_back(describer.describe(it));
  CHECK(!items.empty());
  CHECK(items == r.c.items);
  // The counters of learning (act mode, after the recording, adds ticks
  // and decisions but learns nothing).
  coil_stats st{};
  st.struct_size = sizeof st;
  CHECK(coil_stats_get(fresh.h, &st) == COIL_OK);
  const coil_stats& want = r.c.stats;
  CHECK(st.a_events == want.a_events && st.p_events == want.p_events &&
        st.ap_events == want.ap_events && st.candidates == want.candidates &&
        st.mi_runs == want.mi_runs && st.items == want.items &&
        st.items_merged == want.items_merged && st.items_evicted == want.items_evicted);
  std::remove(path.c_str());
}

}  // namespace

int main() {
  ArenaConfig cfg;
  std::string error;
  CHECK(init_settings(cfg.learner, &error));
  const std::string path1 = "arena_test_record_1.rec", path2 = "arena_test_record_2.rec";
  const Trial1 t1 =
      run_trial1(cfg, Tactic::Mix, 0, trial_seed(5, 1, Tactic::Mix, 0), false, &path1);
  check_replay(cfg, t1, path1, task1_layout(cfg.channels));
  const Trial2 t2 = run_trial2(cfg, Tactic::CW, 0, trial_seed(5, 2, Tactic::CW, 0), false, &path2);
  check_replay(cfg, t2, path2, task2_layout(cfg.channels));
  return checks_exit_status("arena_test_record");
}
