#include "experiment.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "peer.hpp"
#include "task1.hpp"

namespace arena {

namespace {

// Sub-streams of a trial.
enum Stream : std::uint64_t {
  kStart = 1,
  kExpertDemo = 2,
  kBotsDemo = 3,
  kExpertAct = 4,
  kBotsAct = 5,
  kStartAct = 6,
  kShots = 7,
  kShotsImitator = 8,
  kShotsExpertAct = 9,
};

Body random_start(const WorldParams& w, std::uint64_t seed, bool centre) {
  Rng r(seed);
  Body b;
  if (centre) {
    b.x = w.width / 2;
    b.y = w.height / 2;
  } else {
    b.x = r.uniform(0.35 * w.width, 0.65 * w.width);
    b.y = r.uniform(0.35 * w.height, 0.65 * w.height);
  }
  b.heading = wrap(r.uniform(-kPi, kPi));
  return b;
}

Body follow_start(const Body& expert, const WorldParams& w) {
  Body me = expert;
  me.x = expert.x - w.follow_back * std::cos(expert.heading) +
         w.follow_side * std::sin(expert.heading);
  me.y = expert.y - w.follow_back * std::sin(expert.heading) -
         w.follow_side * std::cos(expert.heading);
  clamp_to_cavern(me.x, me.y, w.bot_radius, w);
  return me;
}

int ticks_for(double seconds, const WorldParams& w) {
  return static_cast<int>(std::lround(seconds * w.sensor_hz));
}

std::string choice_text(const Learner& l, const Choice& c) {
  if (!c.decided) return "no decision";
  std::string out;
  std::size_t a = 0;
  for (const ChannelSpec& s : l.channels()) {
    if (s.kind != COIL_KIND_ACTION) continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s=%g", out.empty() ? "" : " ", s.name.c_str(),
                  c.actions[a++]);
    out += buf;
  }
  return out;
}

bool same_choice(const Choice& a, const Choice& b) {
  if (a.decided != b.decided) return false;
  return !a.decided || a.actions == b.actions;
}

void finish_common(TrialCommon& c, Learner& l) {
  for (const ItemTrace& it : l.items()) c.items.push_back(l.describe(it));
  c.stats = l.stats();
}

// A weapon that fires at its rate while the trigger is held.
struct Weapon {
  double next = 0.0;
  bool pull(double now, bool trigger, double rate) {
    if (!trigger) return false;
    if (now + 1e-9 < next) return false;
    next = now + 1.0 / rate;
    return true;
  }
};

}  // namespace

std::uint64_t trial_seed(std::uint64_t base, int task, Tactic tactic, int index) {
  return derive_seed(base, static_cast<std::uint64_t>(task), static_cast<std::uint64_t>(tactic) + 1,
                     static_cast<std::uint64_t>(index));
}

// ------------------------------------------------------------------ Task 1

Trial1 run_trial1(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths) {
  const WorldParams& w = cfg.world;
  Trial1 r;
  r.c.tactic = tactic;
  r.c.index = index;
  r.c.seed = seed;
  const double sdt = w.sensor_dt(), pdt = w.physics_dt();

  // --- demonstration
  VialField field(w);
  Body expert = random_start(w, derive_seed(seed, kStart), false);
  Body imitator = follow_start(expert, w);
  Expert1 ex(tactic, cfg.noise, w, derive_seed(seed, kExpertDemo));
  ExpertObserver obs(w, cfg.features);
  Learner learner(task1_channels(), cfg.learner);
  Cloner peer;
  for (const ChannelSpec& c : learner.channels()) r.c.paths.channels.push_back(c.name);
  if (record_paths) {
    for (const Vial& v : field.vials()) {
      r.c.paths.targets_start.push_back({v.x, v.y});
      r.c.paths.target_team.push_back(0);
    }
  }
  const int demo_ticks = ticks_for(w.demo_seconds, w);
  int picked = 0;
  for (int k = 0; k < demo_ticks; ++k) {
    const double t = k * sdt;
    Task1Labels l = obs.observe1(imitator, expert, field);
    learner.observe(t, {l.rotation, l.motion, l.bearing});
    if (record_paths) r.c.paths.ticks.push_back({t, l.rotation, l.motion, l.bearing});
    peer.record({l.bearing}, {l.rotation, l.motion});
    if (record_paths) {
      r.c.paths.expert.push_back(expert.pos());
      r.c.paths.imitator.push_back(imitator.pos());
    }
    for (int j = 0; j < w.physics_substeps; ++j) {
      const double tp = t + j * pdt;
      Command cmd = ex.control(tp, expert, field, picked);
      expert.step(cmd, pdt, w);
      follow(imitator, expert, w, pdt);
      picked = field.update(tp + pdt, expert);
      r.demo_vials += picked;
    }
  }
  r.c.demo_seconds = demo_ticks * sdt;
  learner.set_mode(COIL_MODE_ACT);

  // --- what was learned
  std::array<StateDecision, kTask1Classes> coil_p, peer_p;
  for (int i = 0; i < kTask1Classes; ++i) {
    const double b = kTask1Bearings[static_cast<std::size_t>(i)];
    coil_p[static_cast<std::size_t>(i)] = learner.decide({b});
    peer_p[static_cast<std::size_t>(i)] = peer.decide({b});
  }
  r.coil = score_task1(coil_p);
  r.peer = score_task1(peer_p);
  {
    const std::vector<ItemTrace> items = learner.items();
    const bool fallback = cfg.learner.config.expectation_fallback != 0;
    for (int rule = 0; rule < kRules; ++rule) {
      std::array<StateDecision, kTask1Classes> p;
      for (int i = 0; i < kTask1Classes; ++i) {
        p[static_cast<std::size_t>(i)] =
            reselect(items, learner.channels(), {kTask1Bearings[static_cast<std::size_t>(i)]},
                     static_cast<Rule>(rule), fallback, cfg.learner.config.conflict_rule);
        if (rule == 0 && !same_choice(p[static_cast<std::size_t>(i)].best,
                                      coil_p[static_cast<std::size_t>(i)].best)) {
          ++r.c.whatif_mismatches;
        }
      }
      r.whatif[static_cast<std::size_t>(rule)] = score_task1(p);
    }
  }
  for (int i = 0; i < kTask1Classes; ++i) {
    const StateDecision& d = coil_p[static_cast<std::size_t>(i)];
    std::string line = std::string(task1_class_name(i)) + ": " + choice_text(learner, d.best) +
                       " -> " + act1_name(r.coil.learned[static_cast<std::size_t>(i)]);
    if (d.tie) line += " (tie with " + choice_text(learner, d.runner_up) + ")";
    line += std::string("; peer: ") + act1_name(r.peer.learned[static_cast<std::size_t>(i)]);
    r.c.policy.push_back(line);
  }
  finish_common(r.c, learner);
  r.c.peer_states = peer.states();

  // --- acting: the imitator alone, then the expert alone, same world
  const Body start = random_start(w, derive_seed(seed, kStartAct), false);
  const int act_ticks = ticks_for(w.act_seconds, w);
  {
    VialField f2(w);
    Body bot = start;
    int got = 0;
    for (int k = 0; k < act_ticks; ++k) {
      const double t = (demo_ticks + k) * sdt;
      double b = own_bearing1(bot, f2, w);
      Choice c = learner.act(t, {b});
      Command cmd = execute(c, 1, w);
      if (record_paths) r.c.paths.acting.push_back(bot.pos());
      for (int j = 0; j < w.physics_substeps; ++j) {
        bot.step(cmd, pdt, w);
        got += f2.update(k * sdt + (j + 1) * pdt, bot);
      }
    }
    r.imitator_per_min = w.act_seconds > 0 ? got * 60.0 / (act_ticks * sdt) : 0.0;
  }
  {
    VialField f2(w);
    Body bot = start;
    Expert1 ex2(tactic, cfg.noise, w, derive_seed(seed, kExpertAct));
    int got = 0, p = 0;
    for (int k = 0; k < act_ticks; ++k) {
      if (record_paths) r.c.paths.expert_acting.push_back(bot.pos());
      for (int j = 0; j < w.physics_substeps; ++j) {
        const double tp = k * sdt + j * pdt;
        Command cmd = ex2.control(tp, bot, f2, p);
        bot.step(cmd, pdt, w);
        p = f2.update(tp + pdt, bot);
        got += p;
      }
    }
    r.expert_per_min = w.act_seconds > 0 ? got * 60.0 / (act_ticks * sdt) : 0.0;
  }
  r.c.inconsistencies = learner.inconsistencies();
  return r;
}

// ------------------------------------------------------------------ Task 2

namespace {

void record_bots(const BotField& f, std::vector<Vec2>& pos, std::vector<int>& team) {
  for (const Target& t : f.targets()) {
    pos.push_back(t.body.pos());
    team.push_back(static_cast<int>(t.team));
  }
}

}  // namespace

Trial2 run_trial2(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths) {
  const WorldParams& w = cfg.world;
  Trial2 r;
  r.c.tactic = tactic;
  r.c.index = index;
  r.c.seed = seed;
  const double sdt = w.sensor_dt(), pdt = w.physics_dt();

  // --- demonstration: until every enemy is down, or the cap
  Body expert = random_start(w, derive_seed(seed, kStart), true);
  BotField bots(w, derive_seed(seed, kBotsDemo), expert.pos());
  Body imitator = follow_start(expert, w);
  Expert2 ex(tactic, cfg.noise, w, derive_seed(seed, kExpertDemo));
  Rng shots(derive_seed(seed, kShots));
  ExpertObserver obs(w, cfg.features);
  Learner learner(task2_channels(), cfg.learner);
  Cloner peer;
  for (const ChannelSpec& c : learner.channels()) r.c.paths.channels.push_back(c.name);
  if (record_paths) record_bots(bots, r.c.paths.targets_start, r.c.paths.target_team);
  const int cap_ticks = ticks_for(w.task2_cap, w);
  Weapon gun;
  bool downed = false, trigger = false;
  int k = 0;
  for (; k < cap_ticks && bots.enemies_alive() > 0; ++k) {
    const double t = k * sdt;
    Task2Labels l = obs.observe2(imitator, expert, trigger, bots);
    learner.observe(t, {l.rotation, l.firing, l.bearing, l.affiliation});
    if (record_paths)
      r.c.paths.ticks.push_back({t, l.rotation, l.firing, l.bearing, l.affiliation});
    peer.record({l.bearing, l.affiliation}, {l.rotation, l.firing});
    if (record_paths) {
      r.c.paths.expert.push_back(expert.pos());
      r.c.paths.imitator.push_back(imitator.pos());
    }
    for (int j = 0; j < w.physics_substeps; ++j) {
      const double tp = t + j * pdt;
      Command cmd = ex.control(tp, expert, bots, downed);
      downed = false;
      trigger = cmd.fire;
      expert.step(cmd, pdt, w);
      follow(imitator, expert, w, pdt);
      bots.step(pdt);
      if (gun.pull(tp, cmd.fire, w.fire_rate)) {
        ShotResult s = bots.shoot(expert, shots.normal(0.0, w.shot_spread));
        r.demo.add(s, bots);
        downed = s.downed;
        if (record_paths && s.target >= 0) {
          r.c.paths.shots_hit.push_back(
              bots.targets()[static_cast<std::size_t>(s.target)].body.pos());
        }
      }
    }
  }
  const int demo_ticks = k;
  r.c.demo_seconds = demo_ticks * sdt;
  learner.set_mode(COIL_MODE_ACT);

  // --- what was learned
  Policy2 coil_p, peer_p;
  for (int b = 0; b < kBearings; ++b) {
    for (int a = 0; a < kAffiliations; ++a) {
      std::vector<double> p = {kTask2Bearings[static_cast<std::size_t>(b)],
                               kTask2Affiliations[static_cast<std::size_t>(a)]};
      coil_p[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = learner.decide(p);
      peer_p[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = peer.decide(p);
    }
  }
  r.coil = score_task2(coil_p);
  r.peer = score_task2(peer_p);
  {
    const std::vector<ItemTrace> items = learner.items();
    const bool fallback = cfg.learner.config.expectation_fallback != 0;
    for (int rule = 0; rule < kRules; ++rule) {
      Policy2 p;
      for (int b = 0; b < kBearings; ++b) {
        for (int a = 0; a < kAffiliations; ++a) {
          auto& d = p[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)];
          d = reselect(items, learner.channels(),
                       {kTask2Bearings[static_cast<std::size_t>(b)],
                        kTask2Affiliations[static_cast<std::size_t>(a)]},
                       static_cast<Rule>(rule), fallback, cfg.learner.config.conflict_rule);
          if (rule == 0 &&
              !same_choice(d.best,
                           coil_p[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)].best)) {
            ++r.c.whatif_mismatches;
          }
        }
      }
      r.whatif[static_cast<std::size_t>(rule)] = score_task2(p);
    }
  }
  for (std::size_t kk = 0; kk < task2_classes().size(); ++kk) {
    const Task2Class& cl = task2_classes()[kk];
    const StateDecision& d =
        coil_p[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.affiliation)];
    char buf[64];
    std::snprintf(buf, sizeof buf, " [credit %.2g; peer %.2g]", r.coil.credit[kk],
                  r.peer.credit[kk]);
    std::string line = std::string(cl.name) + ": " + choice_text(learner, d.best);
    if (d.tie) line += " (tie with " + choice_text(learner, d.runner_up) + ")";
    r.c.policy.push_back(line + buf);
  }
  finish_common(r.c, learner);
  r.c.peer_states = peer.states();

  // --- acting: 60 s or until every enemy is down
  const Body start = random_start(w, derive_seed(seed, kStartAct), true);
  const int act_ticks = ticks_for(w.act_seconds, w);
  {
    BotField f2(w, derive_seed(seed, kBotsAct), start.pos());
    if (record_paths) record_bots(f2, r.c.paths.act_targets_start, r.c.paths.act_target_team);
    Body bot = start;
    Weapon g2;
    Rng spread(derive_seed(seed, kShotsImitator));
    int kk = 0;
    for (; kk < act_ticks && f2.enemies_alive() > 0; ++kk) {
      const double t = (demo_ticks + kk) * sdt;
      Task2Labels l = own_perception2(bot, f2, w);
      Choice c = learner.act(t, {l.bearing, l.affiliation});
      Command cmd = execute(c, 2, w);
      if (record_paths) r.c.paths.acting.push_back(bot.pos());
      for (int j = 0; j < w.physics_substeps; ++j) {
        const double tp = kk * sdt + j * pdt;
        bot.step(cmd, pdt, w);
        f2.step(pdt);
        if (g2.pull(tp, cmd.fire, w.fire_rate)) {
          r.imitator_act.add(f2.shoot(bot, spread.normal(0.0, w.shot_spread)), f2);
        }
      }
    }
    r.act_seconds_imitator = kk * sdt;
  }
  {
    BotField f2(w, derive_seed(seed, kBotsAct), start.pos());
    Body bot = start;
    Expert2 ex2(tactic, cfg.noise, w, derive_seed(seed, kExpertAct));
    Weapon g2;
    Rng spread(derive_seed(seed, kShotsExpertAct));
    bool dn = false;
    int kk = 0;
    for (; kk < act_ticks && f2.enemies_alive() > 0; ++kk) {
      for (int j = 0; j < w.physics_substeps; ++j) {
        const double tp = kk * sdt + j * pdt;
        Command cmd = ex2.control(tp, bot, f2, dn);
        dn = false;
        bot.step(cmd, pdt, w);
        f2.step(pdt);
        if (g2.pull(tp, cmd.fire, w.fire_rate)) {
          ShotResult s = f2.shoot(bot, spread.normal(0.0, w.shot_spread));
          r.expert_act.add(s, f2);
          dn = s.downed;
        }
      }
    }
    r.act_seconds_expert = kk * sdt;
  }
  r.c.inconsistencies = learner.inconsistencies();
  return r;
}

}  // namespace arena
