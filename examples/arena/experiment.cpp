#include "experiment.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "candidate_peer.hpp"
#include "combinations.hpp"
#include "peer.hpp"
#include "report.hpp"
#include "task1.hpp"
#include "tree_peer.hpp"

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
  kCombinations = 10,  // the sample of distractor combinations, when there are too many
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

// Which trial this is; every task's trial opens with it.
void start_common(TrialCommon& c, Tactic tactic, int index, std::uint64_t seed) {
  c.tactic = tactic;
  c.index = index;
  c.seed = seed;
}

// What every task keeps of its learners once the demonstration is scored:
// COIL's items and statistics, the size of the peer and of the tree.
void finish_common(TrialCommon& c, Learner& l, const Cloner& peer, const TreeCloner& tree,
                   const CandidateTree& cand) {
  for (const ItemTrace& it : l.items()) c.items.push_back(l.describe(it));
  c.stats = l.stats();
  c.ties_checked = l.ties_checked();
  c.peer_states = peer.states();
  c.tree_leaves = tree.leaves();
  c.tree_channels = tree.split_channels();
  c.cand_cases = cand.cases();
  c.cand_leaves = cand.leaves();
  c.cand_missed = l.candidates_missed();
  for (int i : l.usable_channels())
    c.usable.push_back(l.channels()[static_cast<std::size_t>(i)].name);
}

Combinations combinations_of(const ChannelOptions& co, std::uint64_t seed) {
  return distractor_combinations(co.distractors.count, co.distractors.labels, kMaxCombinations,
                                 derive_seed(seed, kCombinations));
}

// "move 97.5%, other 2.5%": the acts a class got over the contexts.
std::string act_shares(const std::array<double, 4>& share) {
  std::string out;
  for (int a = 0; a < 4; ++a) {
    const double v = share[static_cast<std::size_t>(a)];
    if (v <= 0.0) continue;
    if (!out.empty()) out += ", ";
    out += std::string(act1_name(static_cast<Act1>(a))) + " " + num(100.0 * v) + "%";
  }
  return out;
}

// Where the targets stand when a part of a trial starts, for --svg: vials
// are team 0, bots their team.
void record_vials(const VialField& f, std::vector<Vec2>& pos, std::vector<int>& team) {
  for (const Vial& v : f.vials()) {
    pos.push_back({v.x, v.y});
    team.push_back(0);
  }
}

void record_bots(const BotField& f, std::vector<Vec2>& pos, std::vector<int>& team) {
  for (const Target& t : f.targets()) {
    pos.push_back(t.body.pos());
    team.push_back(static_cast<int>(t.team));
  }
}

// What --svg and --dump show of one demonstration tick: the labels heard
// at time t, and where the expert and the imitator stand.
void record_demo_tick(Paths& paths, double t, const std::vector<double>& labels, const Body& expert,
                      const Body& imitator) {
  paths.ticks.push_back({t});
  paths.ticks.back().insert(paths.ticks.back().end(), labels.begin(), labels.end());
  paths.expert.push_back(expert.pos());
  paths.imitator.push_back(imitator.pos());
}

// The perception of one Task 2 or Task 3 state (a bearing and the channel
// beside it) in context c; the context's tail differs when nothing is seen.
std::vector<double> state_perception(double bearing, double second, const Context& c) {
  std::vector<double> p = {bearing, second};
  const std::vector<double>& tail = bearing == double(COIL_BEARING_NONE) ? c.none : c.visible;
  p.insert(p.end(), tail.begin(), tail.end());
  return p;
}

// One line of a Task 2 or Task 3 policy: the class, COIL's choice in the
// first context (and the one it tied with), the four learners' credit.
std::string class_policy_line(const Learner& learner, const char* name, const StateDecision& d,
                              double coil, double peer, double tree, double cand, int contexts) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " [credit %.2g; peer %.2g; tree %.2g; cand %.2g]", coil, peer,
                tree, cand);
  std::string line = std::string(name) + ": " + choice_text(learner, d.best);
  if (d.tie) line += " (tie with " + choice_text(learner, d.runner_up) + ")";
  line += buf;
  if (contexts > 1) {
    line += " (the decision in the first of " + std::to_string(contexts) +
            " contexts; credit over all)";
  }
  return line;
}

// Task 2's or Task 3's policy as the report prints it: a line a class,
// COIL's decision read at the class's bearing and `second` channel (the
// affiliation in Task 2, the kind in Task 3).
template <class Trial, class Class, std::size_t N, class Policy>
void record_class_policy(Trial& r, const Learner& learner, const std::array<Class, N>& classes,
                         int Class::*second, const Policy& coil_p) {
  for (std::size_t kk = 0; kk < N; ++kk) {
    const Class& cl = classes[kk];
    const StateDecision& d =
        coil_p[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.*second)];
    r.c.policy.push_back(class_policy_line(learner, cl.name, d, r.coil.credit[kk],
                                           r.peer.credit[kk], r.tree.credit[kk], r.cand.credit[kk],
                                           r.c.contexts));
  }
}

// The four learners as the scorers ask them; the trees are fitted here, on
// all they recorded (the SVII-A tree on the candidates the learner read), so
// that they are never asked before.
struct Deciders {
  Decider coil, peer, tree, cand;
};

Deciders deciders_of(Learner& learner, Cloner& peer, TreeCloner& tree, CandidateTree& cand) {
  tree.fit();
  cand.fit(learner.candidates());
  return {[&learner](const std::vector<double>& p) { return learner.decide(p); },
          [&peer](const std::vector<double>& p) { return peer.decide(p); },
          [&tree](const std::vector<double>& p) { return tree.decide(p); },
          [&cand](const std::vector<double>& p) { return cand.decide(p); }};
}

// COIL's, the peer's and the tree's scores in every context by the task's
// scorer (score_task2_across or score_task3_across); COIL's decisions in the
// first context go to `coil_policy`, for the report.
template <class Trial, class Score, class Policy>
void score_learners(Trial& r, const Deciders& learners, const std::vector<Context>& contexts,
                    Score (*score)(const Decider&, const std::vector<Context>&, Policy*),
                    Policy* coil_policy) {
  r.coil = score(learners.coil, contexts, coil_policy);
  r.peer = score(learners.peer, contexts, nullptr);
  r.tree = score(learners.tree, contexts, nullptr);
  r.cand = score(learners.cand, contexts, nullptr);
}

// Asks COIL in every state of a bearing and its `second` channel, those that
// cannot occur included, so that Learner::decide counts where coil_query
// disagrees with coil_policy_get.
template <std::size_t N>
void query_every_state(Learner& learner, const std::array<double, N>& second, const Context& c) {
  for (double b : kTask2Bearings) {
    for (double v : second) learner.decide(state_perception(b, v, c));
  }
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

Handback HandbackCounter::finish(std::uint64_t items_made) const {
  Handback h;
  h.on = true;
  h.items_made = items_made;
  const std::size_t n = backs_.size(), third = n / 3;
  std::size_t handed = 0, first = 0, last = 0;
  for (std::size_t k = 0; k < n; ++k) {
    handed += backs_[k];
    if (k < third) first += backs_[k];
    if (k >= n - third) last += backs_[k];
  }
  const double d = third > 0 ? double(third) : 1.0;
  h.share = n > 0 ? double(handed) / double(n) : 0.0;
  h.first_third = double(first) / d;
  h.last_third = double(last) / d;
  return h;
}

std::uint64_t trial_seed(std::uint64_t base, int task, Tactic tactic, int index) {
  return derive_seed(base, static_cast<std::uint64_t>(task), static_cast<std::uint64_t>(tactic) + 1,
                     static_cast<std::uint64_t>(index));
}

// ------------------------------------------------------------------ Task 1

Trial1 run_trial1(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths, const std::string* record_to) {
  const WorldParams& w = cfg.world;
  Trial1 r;
  start_common(r.c, tactic, index, seed);
  const double sdt = w.sensor_dt(), pdt = w.physics_dt();

  // --- demonstration
  VialField field(w);
  Body expert = random_start(w, derive_seed(seed, kStart), false);
  Body imitator = follow_start(expert, w);
  Expert1 ex(tactic, cfg.noise, w, derive_seed(seed, kExpertDemo));
  ExpertObserver obs(w, cfg.features);
  const ChannelOptions& co = cfg.channels;
  const PerceptionOptions& po = co.perception;
  Distractors distractors(co.distractors, seed);
  std::vector<double> dv;  // the distractors' labels at this tick
  Learner learner(task1_layout(co), cfg.learner);
  if (record_to != nullptr) learner.record_start(*record_to);  // --record
  Cloner peer;
  TreeCloner tree;
  CandidateTree cand;
  for (const ChannelSpec& c : learner.channels()) r.c.paths.channels.push_back(c.name);
  if (record_paths) record_vials(field, r.c.paths.targets_start, r.c.paths.target_team);
  const int demo_ticks = ticks_for(w.demo_seconds, w);
  int picked = 0;
  for (int k = 0; k < demo_ticks; ++k) {
    const double t = k * sdt;
    Task1Labels l = obs.observe1(imitator, expert, field);
    dv.clear();
    distractors.sample(t, dv);
    const std::vector<double> all = channels1(l, po, dv);
    learner.observe(t, all);
    if (record_paths) record_demo_tick(r.c.paths, t, all, expert, imitator);
    peer.record(perception1(l, po, dv), {l.rotation, l.motion});
    tree.record(perception1(l, po, dv), {l.rotation, l.motion});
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
  // After the switch: it closes the open A-event, which the recording's
  // reset line carries, so a replay learns that event too.
  if (record_to != nullptr) learner.record_stop();

  // --- what was learned: the paper's scoring in every context
  const Combinations combos = combinations_of(co, seed);
  std::vector<std::vector<double>> bands = {{}};
  std::vector<double> band_none;
  if (po.distance) {
    bands = {{kDistWithin2}, {kDistWithin5}, {kDistWithin10}, {kDistFar}};
    band_none = {kDistNone};
  }
  const std::vector<Context> contexts = make_contexts(bands, band_none, combos.values);
  r.c.contexts = static_cast<int>(contexts.size());
  r.c.sampled = combos.sampled;
  const Deciders learners = deciders_of(learner, peer, tree, cand);
  r.coil = score_task1_across(learners.coil, contexts);
  r.peer = score_task1_across(learners.peer, contexts);
  r.tree = score_task1_across(learners.tree, contexts);
  r.cand = score_task1_across(learners.cand, contexts);
  calibration_points1(r.coil.first, r.c.calibration);
  if (cfg.whatif) {
    const std::vector<ItemTrace> items = learner.items();
    const bool fallback = cfg.learner.config.expectation_fallback != 0;
    for (int rule = 0; rule < kRules; ++rule) {
      const Decider d = [&](const std::vector<double>& p) {
        StateDecision x = reselect(items, learner.channels(), p, static_cast<Rule>(rule), fallback,
                                   cfg.learner.config.conflict_rule);
        if (rule == 0 && !same_choice(x.best, learner.decide(p).best)) ++r.c.whatif_mismatches;
        return x;
      };
      r.whatif[static_cast<std::size_t>(rule)] = score_task1_across(d, contexts);
    }
  }
  for (int i = 0; i < kTask1Classes; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const StateDecision& d = r.coil.first[k];
    std::string line;
    if (r.c.contexts == 1) {
      line = std::string(task1_class_name(i)) + ": " + choice_text(learner, d.best) + " -> " +
             act1_name(r.coil.learned[k]);
      if (d.tie) line += " (tie with " + choice_text(learner, d.runner_up) + ")";
      line += std::string("; peer: ") + act1_name(r.peer.learned[k]) +
              "; tree: " + act1_name(r.tree.learned[k]) + "; cand: " + act1_name(r.cand.learned[k]);
    } else {
      line = std::string(task1_class_name(i)) + ": " + act_shares(r.coil.act_share[k]) + " of " +
             std::to_string(r.c.contexts) + " contexts (first: " + choice_text(learner, d.best) +
             ")" + "; peer: " + act_shares(r.peer.act_share[k]) +
             "; tree: " + act_shares(r.tree.act_share[k]) +
             "; cand: " + act_shares(r.cand.act_share[k]);
    }
    r.c.policy.push_back(line);
  }
  finish_common(r.c, learner, peer, tree, cand);

  // --- acting: the imitator alone, then the expert alone, same world
  const Body start = random_start(w, derive_seed(seed, kStartAct), false);
  const int act_ticks = ticks_for(w.act_seconds, w);
  {
    // With handback_below set (docs/ARENA.md "Confidence and handing
    // back"), while the imitator hands back an expert steers the bot, and
    // every channel is pushed -- the bot's own motion as the imitator's
    // sensors label it -- so the learner learns from what the expert does.
    const bool handback = cfg.learner.config.handback_below > 0;
    VialField f2(w);
    Body bot = start;
    Expert1 takeover(tactic, cfg.noise, w, derive_seed(seed, kExpertAct));
    ExpertObserver self(w, cfg.features);
    HandbackCounter backs;
    int got = 0, p = 0;
    for (int k = 0; k < act_ticks; ++k) {
      const double t = (demo_ticks + k) * sdt;
      dv.clear();
      distractors.sample(t, dv);
      int outcome = 0;
      const Choice c =
          handback ? learner.act_all(t, channels1(self.observe1(bot, bot, f2), po, dv), &outcome)
                   : learner.act(t, perception1(own_perception1(bot, f2, w), po, dv));
      const bool back = outcome == COIL_OUTCOME_HANDED_BACK;
      backs.tick(back);
      const Command own = execute(c, 1, w);
      if (record_paths) r.c.paths.acting.push_back(bot.pos());
      for (int j = 0; j < w.physics_substeps; ++j) {
        const Command cmd = back ? takeover.control(k * sdt + j * pdt, bot, f2, p) : own;
        bot.step(cmd, pdt, w);
        p = f2.update(k * sdt + (j + 1) * pdt, bot);
        got += p;
      }
    }
    if (handback) {
      r.c.handback = backs.finish(learner.stats().items - r.c.stats.items);
      r.c.handback.right_after = score_task1_across(learners.coil, contexts).percent;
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

Trial2 run_trial2(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths, const std::string* record_to) {
  const WorldParams& w = cfg.world;
  Trial2 r;
  start_common(r.c, tactic, index, seed);
  const double sdt = w.sensor_dt(), pdt = w.physics_dt();

  // --- demonstration: until every enemy is down, or the cap
  Body expert = random_start(w, derive_seed(seed, kStart), true);
  BotField bots(w, derive_seed(seed, kBotsDemo), expert.pos());
  Body imitator = follow_start(expert, w);
  Expert2 ex(tactic, cfg.noise, w, derive_seed(seed, kExpertDemo));
  Rng shots(derive_seed(seed, kShots));
  ExpertObserver obs(w, cfg.features);
  const ChannelOptions& co = cfg.channels;
  const PerceptionOptions& po = co.perception;
  Distractors distractors(co.distractors, seed);
  std::vector<double> dv;  // the distractors' labels at this tick
  Learner learner(task2_layout(co), cfg.learner);
  if (record_to != nullptr) learner.record_start(*record_to);  // --record
  // With --perception line_of_fire, a second learner hears the same
  // demonstration without that channel, for the acting comparison.
  ChannelOptions co_plain = co;
  co_plain.perception.line_of_fire = false;
  std::unique_ptr<Learner> plain;
  if (po.line_of_fire) plain = std::make_unique<Learner>(task2_layout(co_plain), cfg.learner);
  Cloner peer;
  TreeCloner tree;
  CandidateTree cand;
  for (const ChannelSpec& c : learner.channels()) r.c.paths.channels.push_back(c.name);
  if (record_paths) record_bots(bots, r.c.paths.targets_start, r.c.paths.target_team);
  const int cap_ticks = ticks_for(w.task2_cap, w);
  Weapon gun;
  bool downed = false, trigger = false;
  int k = 0;
  for (; k < cap_ticks && bots.enemies_alive() > 0; ++k) {
    const double t = k * sdt;
    Task2Labels l = obs.observe2(imitator, expert, trigger, bots);
    dv.clear();
    distractors.sample(t, dv);
    const std::vector<double> all = channels2(l, po, dv);
    learner.observe(t, all);
    if (plain) plain->observe(t, channels2(l, co_plain.perception, dv));
    if (record_paths) record_demo_tick(r.c.paths, t, all, expert, imitator);
    peer.record(perception2(l, po, dv), {l.rotation, l.firing});
    tree.record(perception2(l, po, dv), {l.rotation, l.firing});
    const int cls = task2_class_of(l.bearing, l.affiliation);
    if (cls >= 0) r.shown.record(cls, task2_correct(cls, Choice{true, {l.rotation, l.firing}}));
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
  // After the switch: it closes the open A-event, which the recording's
  // reset line carries, so a replay learns that event too.
  if (record_to != nullptr) learner.record_stop();
  if (plain) plain->set_mode(COIL_MODE_ACT);

  // --- what was learned: the paper's scoring in every context, the line
  // of fire clear
  const Combinations combos = combinations_of(co, seed);
  const std::vector<std::vector<double>> clear = {po.line_of_fire ? std::vector<double>{0.0}
                                                                  : std::vector<double>{}};
  const std::vector<Context> contexts = make_contexts(clear, clear[0], combos.values);
  r.c.contexts = static_cast<int>(contexts.size());
  r.c.sampled = combos.sampled;
  const Deciders learners = deciders_of(learner, peer, tree, cand);
  Policy2 coil_p;
  score_learners(r, learners, contexts, score_task2_across, &coil_p);
  calibration_points2(coil_p, r.c.calibration);
  // In the first context, the five states that cannot occur too.
  query_every_state(learner, kTask2Affiliations, contexts.front());
  if (po.line_of_fire) {
    // Enemy ahead with a friend in the line of fire: the expert holds fire.
    const std::vector<Context> in_line = make_contexts({{1.0}}, {0.0}, combos.values);
    const std::vector<double> ks1 = {kTask2Bearings[1], kTask2Affiliations[2]};
    r.line_fire_coil = firing_share(learners.coil, ks1, in_line);
    r.line_fire_peer = firing_share(learners.peer, ks1, in_line);
    r.line_fire_tree = firing_share(learners.tree, ks1, in_line);
    r.line_fire_cand = firing_share(learners.cand, ks1, in_line);
  }
  if (cfg.whatif) {
    const std::vector<ItemTrace> items = learner.items();
    const bool fallback = cfg.learner.config.expectation_fallback != 0;
    for (int rule = 0; rule < kRules; ++rule) {
      const Decider d = [&](const std::vector<double>& p) {
        return reselect(items, learner.channels(), p, static_cast<Rule>(rule), fallback,
                        cfg.learner.config.conflict_rule);
      };
      r.whatif[static_cast<std::size_t>(rule)] = score_task2_across(d, contexts);
    }
    // libcoil's own rule re-selected against coil_query in every state,
    // the five that cannot occur included.
    for (const Context& c : contexts) {
      for (double b : kTask2Bearings) {
        for (double a : kTask2Affiliations) {
          const std::vector<double> p = state_perception(b, a, c);
          const StateDecision x = reselect(items, learner.channels(), p, Rule::HighestMI, fallback,
                                           cfg.learner.config.conflict_rule);
          if (!same_choice(x.best, learner.decide(p).best)) ++r.c.whatif_mismatches;
        }
      }
    }
  }
  record_class_policy(r, learner, task2_classes(), &Task2Class::affiliation, coil_p);
  finish_common(r.c, learner, peer, tree, cand);

  // --- acting: 60 s or until every enemy is down
  const Body start = random_start(w, derive_seed(seed, kStartAct), true);
  const int act_ticks = ticks_for(w.act_seconds, w);
  // The imitator alone; `dis` continues the distractors from the
  // demonstration (a copy, so that both learners see the same values).
  // With handback_below set, the instance that learned hands back, and an
  // expert steers and fires while it does, every channel pushed (the bot's
  // own motion and trigger as the imitator's sensors label them) so that
  // it learns from what the expert does (Task 1's acting loop explains).
  auto act_alone = [&](Learner& who, const PerceptionOptions& p, Distractors dis, Tally& tally,
                       bool record, bool handback) {
    BotField f2(w, derive_seed(seed, kBotsAct), start.pos());
    if (record) record_bots(f2, r.c.paths.act_targets_start, r.c.paths.act_target_team);
    Body bot = start;
    Weapon g2;
    Rng spread(derive_seed(seed, kShotsImitator));
    Expert2 takeover(tactic, cfg.noise, w, derive_seed(seed, kExpertAct));
    ExpertObserver self(w, cfg.features);
    HandbackCounter backs;
    bool own_trigger = false, dn = false;
    std::vector<double> dvs;
    int kk = 0;
    for (; kk < act_ticks && f2.enemies_alive() > 0; ++kk) {
      const double t = (demo_ticks + kk) * sdt;
      dvs.clear();
      dis.sample(t, dvs);
      int outcome = 0;
      const Choice c =
          handback ? who.act_all(t, channels2(self.observe2(bot, bot, own_trigger, f2), p, dvs),
                                 &outcome)
                   : who.act(t, perception2(own_perception2(bot, f2, w), p, dvs));
      const bool back = outcome == COIL_OUTCOME_HANDED_BACK;
      backs.tick(back);
      const Command own = execute(c, 2, w);
      // What the bot perceives as it fires: the friend hits are classed by it.
      const Task2Labels seen = own_perception2(bot, f2, w);
      if (record) r.c.paths.acting.push_back(bot.pos());
      for (int j = 0; j < w.physics_substeps; ++j) {
        const double tp = kk * sdt + j * pdt;
        const Command cmd = back ? takeover.control(tp, bot, f2, dn) : own;
        dn = false;
        own_trigger = cmd.fire;
        bot.step(cmd, pdt, w);
        f2.step(pdt);
        if (g2.pull(tp, cmd.fire, w.fire_rate)) {
          const ShotResult s = f2.shoot(bot, spread.normal(0.0, w.shot_spread));
          const int before = tally.friend_hits;
          tally.add(s, f2);
          if (tally.friend_hits > before && !back) {
            const ShotContext where = shot_context(seen);
            tally.friend_hits_in_line += where == ShotContext::InLine ? 1 : 0;
            tally.friend_hits_attending_friend += where == ShotContext::AttendingFriend ? 1 : 0;
          }
          dn = s.downed;
        }
      }
    }
    if (handback) r.c.handback = backs.finish(who.stats().items - r.c.stats.items);
    return kk * sdt;
  };
  if (plain)
    act_alone(*plain, co_plain.perception, distractors, r.imitator_act_without_line, false, false);
  r.act_seconds_imitator = act_alone(learner, po, distractors, r.imitator_act, record_paths,
                                     cfg.learner.config.handback_below > 0);
  if (r.c.handback.on)
    r.c.handback.right_after = score_task2_across(learners.coil, contexts).percent;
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

// ------------------------------------------------------------------ Task 3

Trial3 run_trial3(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths, const std::string* record_to) {
  const WorldParams& w = cfg.world;
  Trial3 r;
  start_common(r.c, tactic, index, seed);
  r.c.actions = 3;
  const double sdt = w.sensor_dt(), pdt = w.physics_dt();

  // --- demonstration: task3_seconds in a world of vials and bots
  Body expert = random_start(w, derive_seed(seed, kStart), true);
  VialField vials(w);
  BotField bots(w, derive_seed(seed, kBotsDemo), expert.pos());
  Body imitator = follow_start(expert, w);
  Expert3 ex(tactic, cfg.noise, w, derive_seed(seed, kExpertDemo));
  Rng shots(derive_seed(seed, kShots));
  ExpertObserver obs(w, cfg.features);
  const ChannelOptions& co = cfg.channels;
  Distractors distractors(co.distractors, seed);
  std::vector<double> dv;
  Learner learner(task3_layout(co), cfg.learner);
  if (record_to != nullptr) learner.record_start(*record_to);  // --record
  Cloner peer;
  TreeCloner tree;
  CandidateTree cand;
  for (const ChannelSpec& c : learner.channels()) r.c.paths.channels.push_back(c.name);
  if (record_paths) {
    record_vials(vials, r.c.paths.targets_start, r.c.paths.target_team);
    record_bots(bots, r.c.paths.targets_start, r.c.paths.target_team);
  }
  const int demo_ticks = ticks_for(w.task3_seconds, w);
  Weapon gun;
  bool downed = false, trigger = false;
  int picked = 0;
  for (int k = 0; k < demo_ticks; ++k) {
    const double t = k * sdt;
    Task3Labels l = obs.observe3(imitator, expert, trigger, vials, bots);
    dv.clear();
    distractors.sample(t, dv);
    const std::vector<double> all = channels3(l, dv);
    learner.observe(t, all);
    if (record_paths) record_demo_tick(r.c.paths, t, all, expert, imitator);
    peer.record(perception3(l, dv), {l.rotation, l.motion, l.firing});
    tree.record(perception3(l, dv), {l.rotation, l.motion, l.firing});
    const int cls = task3_class_of(l.bearing, l.kind);
    if (cls >= 0) {
      r.shown.record(cls, task3_correct(cls, Choice{true, {l.rotation, l.motion, l.firing}}));
    }
    for (int j = 0; j < w.physics_substeps; ++j) {
      const double tp = t + j * pdt;
      Command cmd = ex.control(tp, expert, vials, bots, picked, downed);
      downed = false;
      trigger = cmd.fire;
      expert.step(cmd, pdt, w);
      follow(imitator, expert, w, pdt);
      bots.step(pdt);
      picked = vials.update(tp + pdt, expert);
      r.demo_vials += picked;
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
  r.c.demo_seconds = demo_ticks * sdt;
  learner.set_mode(COIL_MODE_ACT);
  // After the switch: it closes the open A-event, which the recording's
  // reset line carries, so a replay learns that event too.
  if (record_to != nullptr) learner.record_stop();

  // --- what was learned: the ten classes in every distractor context
  const Combinations combos = combinations_of(co, seed);
  const std::vector<Context> contexts = make_contexts({{}}, {}, combos.values);
  r.c.contexts = static_cast<int>(contexts.size());
  r.c.sampled = combos.sampled;
  const Deciders learners = deciders_of(learner, peer, tree, cand);
  Policy3 coil_p;
  score_learners(r, learners, contexts, score_task3_across, &coil_p);
  calibration_points3(coil_p, r.c.calibration);
  // In the first context, the six states that cannot occur too.
  query_every_state(learner, kTask3Kinds, contexts.front());
  record_class_policy(r, learner, task3_classes(), &Task3Class::kind, coil_p);
  finish_common(r.c, learner, peer, tree, cand);

  // --- acting: act_seconds, imitator alone then expert alone, same world
  const Body start = random_start(w, derive_seed(seed, kStartAct), true);
  const int act_ticks = ticks_for(w.act_seconds, w);
  {
    VialField v2(w);
    BotField f2(w, derive_seed(seed, kBotsAct), start.pos());
    if (record_paths) {
      record_vials(v2, r.c.paths.act_targets_start, r.c.paths.act_target_team);
      record_bots(f2, r.c.paths.act_targets_start, r.c.paths.act_target_team);
    }
    Body bot = start;
    Weapon g2;
    Rng spread(derive_seed(seed, kShotsImitator));
    Distractors dis = distractors;  // continues from the demonstration
    std::vector<double> dvs;
    // With handback_below set, an expert steers and fires while the
    // imitator hands back, as in Tasks 1 and 2.
    const bool handback = cfg.learner.config.handback_below > 0;
    Expert3 takeover(tactic, cfg.noise, w, derive_seed(seed, kExpertAct));
    ExpertObserver self(w, cfg.features);
    HandbackCounter backs;
    bool own_trigger = false, dn = false;
    int p = 0;
    for (int kk = 0; kk < act_ticks; ++kk) {
      const double t = (demo_ticks + kk) * sdt;
      dvs.clear();
      dis.sample(t, dvs);
      int outcome = 0;
      const Choice c =
          handback ? learner.act_all(
                         t, channels3(self.observe3(bot, bot, own_trigger, v2, f2), dvs), &outcome)
                   : learner.act(t, perception3(own_perception3(bot, v2, f2, w), dvs));
      const bool back = outcome == COIL_OUTCOME_HANDED_BACK;
      backs.tick(back);
      const Command own = execute(c, 3, w);
      if (record_paths) r.c.paths.acting.push_back(bot.pos());
      for (int j = 0; j < w.physics_substeps; ++j) {
        const double tp = kk * sdt + j * pdt;
        const Command cmd = back ? takeover.control(tp, bot, v2, f2, p, dn) : own;
        dn = false;
        own_trigger = cmd.fire;
        bot.step(cmd, pdt, w);
        f2.step(pdt);
        p = v2.update(tp + pdt, bot);
        r.imitator_vials += p;
        if (g2.pull(tp, cmd.fire, w.fire_rate)) {
          const ShotResult s = f2.shoot(bot, spread.normal(0.0, w.shot_spread));
          r.imitator_act.add(s, f2);
          dn = s.downed;
        }
      }
    }
    if (handback) {
      r.c.handback = backs.finish(learner.stats().items - r.c.stats.items);
      r.c.handback.right_after = score_task3_across(learners.coil, contexts).percent;
    }
  }
  {
    VialField v2(w);
    BotField f2(w, derive_seed(seed, kBotsAct), start.pos());
    Body bot = start;
    Expert3 ex2(tactic, cfg.noise, w, derive_seed(seed, kExpertAct));
    Weapon g2;
    Rng spread(derive_seed(seed, kShotsExpertAct));
    bool dn = false;
    int p = 0;
    for (int kk = 0; kk < act_ticks; ++kk) {
      if (record_paths) r.c.paths.expert_acting.push_back(bot.pos());
      for (int j = 0; j < w.physics_substeps; ++j) {
        const double tp = kk * sdt + j * pdt;
        Command cmd = ex2.control(tp, bot, v2, f2, p, dn);
        dn = false;
        bot.step(cmd, pdt, w);
        f2.step(pdt);
        p = v2.update(tp + pdt, bot);
        r.expert_vials += p;
        if (g2.pull(tp, cmd.fire, w.fire_rate)) {
          ShotResult s = f2.shoot(bot, spread.normal(0.0, w.shot_spread));
          r.expert_act.add(s, f2);
          dn = s.downed;
        }
      }
    }
  }
  r.c.inconsistencies = learner.inconsistencies();
  return r;
}

}  // namespace arena
