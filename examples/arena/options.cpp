#include "options.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "settings.hpp"

namespace arena {

namespace {

bool parse_int(const std::string& s, long long lo, long long hi, long long* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (*end != '\0' || v < lo || v > hi) return false;
  *out = v;
  return true;
}

bool split_kv(const std::string& s, std::string& k, std::string& v) {
  const std::size_t eq = s.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  k = s.substr(0, eq);
  v = s.substr(eq + 1);
  return true;
}

}  // namespace

bool parse_options(int argc, char** argv, Options& o, std::string* error) {
  if (!init_settings(o.cfg.learner, error)) return false;
  o.info.command = "coil-arena";
  // --flag=value is the same as --flag value.
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    o.info.command += " " + a;
    const std::size_t eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
      args.push_back(a.substr(0, eq));
      args.push_back(a.substr(eq + 1));
    } else {
      args.push_back(a);
    }
  }
  const int n_args = static_cast<int>(args.size());
  auto need = [&](int& i, const std::string& flag, std::string& out) {
    if (i + 1 >= n_args) {
      if (error) *error = flag + " needs a value";
      return false;
    }
    out = args[static_cast<std::size_t>(++i)];
    return true;
  };
  for (int i = 0; i < n_args; ++i) {
    std::string a = args[static_cast<std::size_t>(i)], v;
    if (a == "--help" || a == "-h") {
      o.help = true;
      continue;
    }
    if (a == "--list-params") {
      o.list = true;
      continue;
    }
    if (a == "--json") {
      o.json = true;
      continue;
    }
    if (a == "--whatif") {
      o.whatif = true;
      continue;
    }
    if (a == "--calibration") {
      o.calibration = true;
      continue;
    }
    if (a == "--trace") {
      o.trace = true;
      continue;
    }
    if (a == "--trace-all") {
      o.trace = o.trace_all = true;
      continue;
    }
    if (a == "--progress") {
      o.progress = 1;
      continue;
    }
    if (a == "--no-progress") {
      o.progress = 0;
      continue;
    }
    if (a == "--task" || a == "--trials" || a == "--seed" || a == "--tactic" || a == "--svg" ||
        a == "--dump" || a == "--svg-trial" || a == "--json-out" || a == "--set" ||
        a == "--world" || a == "--noise" || a == "--features" || a == "--distractors" ||
        a == "--distractor-role" || a == "--distractor-labels" || a == "--perception" ||
        a == "--record" || a == "--record-trial" || a == "--calibration-svg") {
      if (!need(i, a, v)) return false;
    } else {
      if (error) *error = "unknown option '" + a + "' (see --help)";
      return false;
    }
    long long n = 0;
    if (a == "--task") {
      if (v == "both") {
        o.task = 0;
      } else if (v == "all") {
        o.task = kTaskAll;
      } else if (!parse_int(v, 1, 3, &n)) {
        if (error) *error = "--task is 1, 2, 3, both (1 and 2) or all (1, 2 and 3)";
        return false;
      } else {
        o.task = static_cast<int>(n);
      }
    } else if (a == "--trials") {
      if (!parse_int(v, 1, 100000, &n)) {
        if (error) *error = "--trials is a count of trials per tactic, 1 or more";
        return false;
      }
      o.trials = static_cast<int>(n);
    } else if (a == "--seed") {
      char* end = nullptr;
      unsigned long long s = std::strtoull(v.c_str(), &end, 0);
      if (v.empty() || *end != '\0') {
        if (error) *error = "--seed is a non-negative integer";
        return false;
      }
      o.seed = s;
    } else if (a == "--tactic") {
      if (v == "cw" || v == "CW") {
        o.tactics = {Tactic::CW};
      } else if (v == "acw" || v == "ACW") {
        o.tactics = {Tactic::ACW};
      } else if (v == "mix" || v == "Mix") {
        o.tactics = {Tactic::Mix};
      } else if (v == "all") {
        o.tactics = {Tactic::CW, Tactic::ACW, Tactic::Mix};
      } else {
        if (error) *error = "--tactic is cw, acw, mix or all";
        return false;
      }
    } else if (a == "--svg") {
      o.svg = v;
    } else if (a == "--calibration-svg") {
      o.calibration_svg = v;
    } else if (a == "--dump") {
      o.dump = v;
    } else if (a == "--svg-trial") {
      if (!parse_int(v, 0, 10000000, &n)) {
        if (error) *error = "--svg-trial is a trial number from 0";
        return false;
      }
      o.svg_trial = static_cast<int>(n);
    } else if (a == "--record") {
      o.record = v;
    } else if (a == "--record-trial") {
      if (!parse_int(v, 0, 10000000, &n)) {
        if (error) *error = "--record-trial is a trial number from 0";
        return false;
      }
      o.record_trial = static_cast<int>(n);
    } else if (a == "--json-out") {
      o.json_file = v;
    } else if (a == "--set") {
      std::string k, val;
      if (!split_kv(v, k, val)) {
        if (error) *error = "--set takes name=value";
        return false;
      }
      if (!set_learner_param(o.cfg.learner, k, val, error)) return false;
    } else if (a == "--features") {
      std::string k, val;
      if (!split_kv(v, k, val)) {
        if (error) *error = "--features takes name=value";
        return false;
      }
      if (!set_feature_param(o.cfg.features, k, val, error)) return false;
      o.info.world_set.push_back("features." + v);
    } else if (a == "--noise") {
      std::string k, val;
      if (!split_kv(v, k, val)) {
        if (error) *error = "--noise takes name=value";
        return false;
      }
      if (!set_noise_param(o.cfg.noise, k, val, error)) return false;
      o.info.noise_set.push_back(v);
    } else if (a == "--distractors") {
      if (!parse_int(v, 0, kMaxCoilChannels, &n)) {
        if (error) *error = "--distractors is a count of channels, 0 or more";
        return false;
      }
      o.cfg.channels.distractors.count = static_cast<int>(n);
    } else if (a == "--distractor-labels") {
      if (!parse_int(v, 2, 255, &n)) {
        if (error) *error = "--distractor-labels is a count of labels from 2 to 255";
        return false;
      }
      o.cfg.channels.distractors.labels = static_cast<int>(n);
    } else if (a == "--distractor-role") {
      if (v == "event") {
        o.cfg.channels.distractors.role = COIL_ROLE_EVENT;
      } else if (v == "segment") {
        o.cfg.channels.distractors.role = COIL_ROLE_SEGMENT;
      } else {
        if (error) *error = "--distractor-role is event or segment";
        return false;
      }
    } else if (a == "--perception") {
      // A comma-separated list, or the option repeated.
      std::size_t from = 0;
      while (from <= v.size()) {
        const std::size_t comma = std::min(v.find(',', from), v.size());
        const std::string name = v.substr(from, comma - from);
        if (name == "distance") {
          o.cfg.channels.perception.distance = true;
        } else if (name == "line_of_fire") {
          o.cfg.channels.perception.line_of_fire = true;
        } else {
          if (error) *error = "--perception takes distance and/or line_of_fire, not '" + name + "'";
          return false;
        }
        from = comma + 1;
      }
    } else if (a == "--world") {
      std::string k, val;
      if (!split_kv(v, k, val)) {
        if (error) *error = "--world takes name=value";
        return false;
      }
      if (!set_world_param(o.cfg.world, k, val, error)) return false;
      o.info.world_set.push_back(v);
    }
  }
  // coil_create takes at most 64 channels: the distractors must fit beside
  // the channels of every task the run has.
  for (int task = 1; task <= 3; ++task) {
    if (!runs_task(o.task, task)) continue;
    const int most = max_distractors(task, o.cfg.channels.perception);
    if (o.cfg.channels.distractors.count > most) {
      if (error) {
        *error = "--distractors " + std::to_string(o.cfg.channels.distractors.count) + ": Task " +
                 std::to_string(task) + " then has more than " + std::to_string(kMaxCoilChannels) +
                 " channels (at most " + std::to_string(most) + " distractors)";
      }
      return false;
    }
  }
  o.cfg.whatif = o.whatif;
  o.info.channels = o.cfg.channels;
  o.info.seed = o.seed;
  o.info.trials_per_tactic = o.trials;
  o.info.tactics = o.tactics;
  o.info.learner_set = o.cfg.learner.applied;
  return true;
}

void print_help(std::FILE* out) {
  std::fputs(
      "usage: coil-arena [options]\n"
      "Runs the experiments of Wood & Bryson's COIL paper (Tables II and III) in a\n"
      "simulated arena, with libcoil as the learner, and prints the tables beside the\n"
      "paper's.\n\n"
      "  --task T            1, 2, 3 (vials, friends and enemies), both (1 and 2, the\n"
      "                      default) or all (1, 2 and 3)\n"
      "  --trials N          trials per tactic (default 10, as the paper)\n"
      "  --seed S            base seed of the run (default 1)\n"
      "  --tactic T          cw, acw, mix or all (default all)\n"
      "  --set NAME=VALUE    a learner parameter (coil_config field, or CHANNEL.weight,\n"
      "                      CHANNEL.scale); repeatable; --list-params lists them\n"
      "  --world NAME=VALUE  a world parameter (geometry, timing; angles in degrees)\n"
      "  --features NAME=VALUE  the imitator's feature extraction: turn_dead_band (deg/s,\n"
      "                      10), motion_dead_band (m/s, 0.5), forward_half_angle (deg, 45)\n"
      "  --noise NAME=VALUE  change the expert's noise model: for diagnosis only, never\n"
      "                      for results (the tables then say so)\n"
      "  --distractors K     K irrelevant perception channels (distractor0..), each its own\n"
      "                      random process; scores are then means over their values\n"
      "  --distractor-labels N  labels per distractor (default 3: 0, 1, 2)\n"
      "  --distractor-role R event (default, libcoil's default) or segment\n"
      "  --perception P      richer perception, comma-separated: distance (Task 1, the\n"
      "                      attended vial's band), line_of_fire (Task 2, friend_in_line)\n"
      "  --json              print a JSON summary instead of the tables\n"
      "  --json-out FILE     also write the JSON summary to FILE\n"
      "  --record FILE       write one trial's demonstration as libcoil recorded it while\n"
      "                      observing (docs/FORMAT.md \"Recorded demonstrations\")\n"
      "  --record-trial K    the trial --record writes, counted from 0 over the run as\n"
      "                      --svg-trial counts (default 0, the first)\n"
      "  --svg FILE          draw one trial (the first, or --svg-trial K) to FILE\n"
      "  --dump FILE         write that trial's demonstration, tick by tick, as libcoil\n"
      "                      heard it (timestamp and every channel's label)\n"
      "  --svg-trial K       the trial --svg and --dump take, counted from 0 over the run\n"
      "  --calibration       also print COIL's confidence calibration: per confidence\n"
      "                      bin, the share of its scored decisions that were right\n"
      "  --calibration-svg FILE  the same as a reliability diagram (SVG)\n"
      "  --whatif            also score the policy re-selected from the learned items\n"
      "                      under other conflict rules (evidence for the engine)\n"
      "  --trace             print the learned items of the trials that failed\n"
      "  --trace-all         print the learned items of every trial\n"
      "  --progress          progress bar on stderr (default: only on a terminal)\n"
      "  --no-progress       never a progress bar\n"
      "  --list-params       the learner's and the world's parameters and values\n"
      "  --help              this text\n",
      out);
}

void print_params(std::FILE* out, const Options& o) {
  std::fprintf(out, "learner (--set):\n");
  for (const std::string& s : describe_config(o.cfg.learner.config)) {
    std::fprintf(out, "  %s\n", s.c_str());
  }
  for (const auto& [name, ov] : o.cfg.learner.channels) {
    if (ov.has_weight) std::fprintf(out, "  %s.weight=%g\n", name.c_str(), ov.weight);
    if (ov.has_scale) {
      std::fprintf(out, "  %s.scale=%s\n", name.c_str(),
                   ov.scale == COIL_SCALE_NOMINAL ? "nominal" : "ordinal");
    }
  }
  std::fprintf(out, "  (other channels: weight 1, ordinal; bearing labels -1 0 1 100)\n");
  std::fprintf(out, "world (--world):\n");
  for (const std::string& s : describe_world(o.cfg.world)) std::fprintf(out, "  %s\n", s.c_str());
}

}  // namespace arena
