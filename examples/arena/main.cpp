// coil-arena: the paper's two experiments in a simulated arena, with
// libcoil as the learner.  docs/ARENA.md tells what it does and how.
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment.hpp"
#include "json.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "report.hpp"
#include "svg.hpp"

using namespace arena;

namespace {

std::string title1(const Trial1& t) {
  return "Task 1, " + std::string(tactic_name(t.c.tactic)) + " trial " + std::to_string(t.c.index) +
         ": COIL " + num(t.coil.percent) + "% (closest " + table1_policy_name(t.coil.best_policy) +
         "), peer " + num(t.peer.percent) + "%; vials/min acting: imitator " +
         num(t.imitator_per_min) + ", expert " + num(t.expert_per_min);
}

std::string title2(const Trial2& t) {
  return "Task 2, " + std::string(tactic_name(t.c.tactic)) + " trial " + std::to_string(t.c.index) +
         ": COIL " + key_state_letter(t.coil) + " " + num(t.coil.percent) + "%, peer " +
         key_state_letter(t.peer) + " " + num(t.peer.percent) +
         "%; acting: enemies down imitator " + std::to_string(t.imitator_act.enemies_down) +
         " / expert " + std::to_string(t.expert_act.enemies_down) + ", friend hits " +
         std::to_string(t.imitator_act.friend_hits) + " / " +
         std::to_string(t.expert_act.friend_hits);
}

std::string title3(const Trial3& t) {
  return "Task 3, " + std::string(tactic_name(t.c.tactic)) + " trial " + std::to_string(t.c.index) +
         ": COIL " + num(t.coil.percent) + "%, peer " + num(t.peer.percent) + "%, tree " +
         num(t.tree.percent) + "%; acting: vials imitator " + std::to_string(t.imitator_vials) +
         " / expert " + std::to_string(t.expert_vials) + ", enemies down " +
         std::to_string(t.imitator_act.enemies_down) + " / " +
         std::to_string(t.expert_act.enemies_down) + ", friend hits " +
         std::to_string(t.imitator_act.friend_hits) + " / " +
         std::to_string(t.expert_act.friend_hits);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string error;
  if (!parse_options(argc, argv, o, &error)) {
    std::fprintf(stderr, "coil-arena: %s\n", error.c_str());
    return 2;
  }
  if (o.help) {
    print_help(stdout);
    return 0;
  }
  if (o.list) {
    print_params(stdout, o);
    return 0;
  }
  try {
    const bool do1 = runs_task(o.task, 1), do2 = runs_task(o.task, 2), do3 = runs_task(o.task, 3);
    const int per_task = o.trials * static_cast<int>(o.tactics.size());
    Progress bar(o.progress, per_task * ((do1 ? 1 : 0) + (do2 ? 1 : 0) + (do3 ? 1 : 0)));
    std::vector<Trial1> t1;
    std::vector<Trial2> t2;
    std::vector<Trial3> t3;
    int drawn = -1;  // global trial number drawn to the SVG
    int global = 0;
    bool svg_done = false;
    bool recorded = false;
    auto want_svg = [&](int g) { return (!o.svg.empty() || !o.dump.empty()) && g == o.svg_trial; };
    auto draw = [&](const Paths& p, int task, const std::string& title) {
      if (!o.svg.empty() && !write_svg(o.svg, o.cfg.world, p, task, title)) {
        throw std::runtime_error("cannot write " + o.svg);
      }
      if (!o.dump.empty() && !write_dump(o.dump, p, title)) {
        throw std::runtime_error("cannot write " + o.dump);
      }
    };
    // One task's trials, every tactic in turn, numbered on from the last
    // task's so that --svg-trial counts across tasks; the trial asked for
    // is drawn and its paths dropped.
    auto run_task = [&](int task, auto run_trial, auto& trials, auto title) {
      for (Tactic tac : o.tactics) {
        for (int i = 0; i < o.trials; ++i, ++global) {
          const bool rec = want_svg(global);
          const bool record = !o.record.empty() && global == o.record_trial;
          trials.push_back(run_trial(o.cfg, tac, i, trial_seed(o.seed, task, tac, i), rec,
                                     record ? &o.record : nullptr));
          if (record) recorded = true;
          if (rec) {
            draw(trials.back().c.paths, task, title(trials.back()));
            trials.back().c.paths = Paths{};
            drawn = global;
            svg_done = true;
          }
          bar.tick("task " + std::to_string(task) + " " + tactic_name(tac));
        }
      }
    };
    if (do1) run_task(1, run_trial1, t1, title1);
    if (do2) run_task(2, run_trial2, t2, title2);
    if (do3) run_task(3, run_trial3, t3, title3);
    bar.done();
    if ((!o.svg.empty() || !o.dump.empty()) && !svg_done) {
      std::fprintf(stderr, "coil-arena: --svg-trial %d is past the run's %d trials\n", o.svg_trial,
                   global);
      return 2;
    }
    if (!o.record.empty() && !recorded) {
      std::fprintf(stderr, "coil-arena: --record-trial %d is past the run's %d trials\n",
                   o.record_trial, global);
      return 2;
    }
    (void)drawn;
    // COIL's confidence against what was right, pooled over the tasks run.
    Calibration calibration;
    for (const Trial1& t : t1) calibration.add(t.c.calibration);
    for (const Trial2& t : t2) calibration.add(t.c.calibration);
    for (const Trial3& t : t3) calibration.add(t.c.calibration);
    const std::string calibration_title = "COIL's confidence calibration, tasks " +
                                          std::string(do1 ? "1 " : "") + (do2 ? "2 " : "") +
                                          (do3 ? "3 " : "") + "pooled";
    if (!o.calibration_svg.empty() &&
        !write_calibration_svg(o.calibration_svg, calibration, calibration_title)) {
      throw std::runtime_error("cannot write " + o.calibration_svg);
    }
    if (o.json) {
      write_json(stdout, o.info, o.cfg.learner.config, do1 ? &t1 : nullptr, do2 ? &t2 : nullptr,
                 do3 ? &t3 : nullptr);
    } else {
      std::fprintf(stdout, "coil-arena: libcoil %s, the arena of docs/ARENA.md\n",
                   coil_version_get_string());
      if (do1) print_task1(stdout, o.info, t1);
      if (do2) print_task2(stdout, o.info, t2);
      if (do3) print_task3(stdout, o.info, t3);
      if (o.whatif) print_whatif(stdout, do1 ? &t1 : nullptr, do2 ? &t2 : nullptr);
      if (o.calibration) print_calibration(stdout, calibration, calibration_title);
      if (o.trace) {
        if (do1) print_traces1(stdout, t1, o.trace_all);
        if (do2) print_traces2(stdout, t2, o.trace_all);
        if (do3) print_traces3(stdout, t3, o.trace_all);
      }
    }
    if (!o.json_file.empty()) {
      std::FILE* f = std::fopen(o.json_file.c_str(), "w");
      if (!f) throw std::runtime_error("cannot write " + o.json_file);
      write_json(f, o.info, o.cfg.learner.config, do1 ? &t1 : nullptr, do2 ? &t2 : nullptr,
                 do3 ? &t3 : nullptr);
      std::fclose(f);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coil-arena: %s\n", e.what());
    return 1;
  }
  return 0;
}
