// The expert: a scripted stand-in for the paper's human player.  It acts on
// the true state of the world as seen through its own view cone, with the
// imperfections of a person at a keyboard (docs/ARENA.md, "Expert noise"):
// a reaction delay on every change of what it attends to, an aim error when
// it stops a turn (over- and under-shoot, then a correction), short pauses,
// and the odd turn while running.  Every draw comes from its own seeded
// stream, so a trial is repeatable.
#pragma once

#include <cstdint>
#include <string>

#include "rng.hpp"
#include "task1.hpp"
#include "task2.hpp"
#include "world.hpp"

namespace arena {

enum class Tactic { CW = 0, ACW = 1, Mix = 2 };
const char* tactic_name(Tactic t);  // "CW", "ACW", "Mix"

// The noise model.  These numbers are fixed a priori (docs/ARENA.md) and
// are not a tuning knob for the results.
struct NoiseModel {
  // Reaction delay: a change of the attended target takes effect this long
  // after it happens: normal, clipped.
  double reaction_mean = 0.22, reaction_sd = 0.06, reaction_min = 0.10, reaction_max = 0.45;
  // Turning toward a target: the turn stops when the target's relative
  // angle crosses a normal aim error (positive = past the centre, i.e.
  // overshoot; negative = undershoot).
  double aim_sd = deg(4.0);
  // Each turn's rate is uniform in [turn_rate_min, 1] x the full turn rate;
  // a correction turns at [correction_rate_min, correction_rate_max].
  double turn_rate_min = 0.75;
  double correction_rate_min = 0.30, correction_rate_max = 0.50;
  // Stopped further off than this from the target: settle, then correct.
  double run_tolerance = deg(6.0);
  double settle_min = 0.10, settle_max = 0.30;
  // Pauses (uniform durations).
  double p_pause_before_run = 0.35, pause_before_run_min = 0.15, pause_before_run_max = 0.50;
  double p_pause_after_pickup = 0.60, pause_after_pickup_min = 0.25, pause_after_pickup_max = 0.90;
  double p_hesitate_search = 0.20, hesitate_min = 0.20, hesitate_max = 0.60;
  // Steering while running: starts beyond steer_start, stops within
  // steer_stop, at steer_rate.
  double steer_rate = deg(45.0), steer_start = deg(3.0), steer_stop = deg(1.0);
  // The odd turn while moving: a Poisson process of short turns.
  double blip_rate = 0.15, blip_min = 0.10, blip_max = 0.30;
  // Task 2: pauses around firing, and the fine aim while firing.
  double p_pause_before_fire = 0.30, pause_before_fire_min = 0.15, pause_before_fire_max = 0.50;
  double p_pause_after_kill = 0.60, pause_after_kill_min = 0.25, pause_after_kill_max = 0.90;
  double fire_aim_fraction = 0.7;  // fine-aim when off by more than this x the bot's angular radius
};

// For diagnosis only (--noise NAME=VALUE; angles in degrees): results are
// stated with the defaults above.  false if unknown or not a number.
bool set_noise_param(NoiseModel& n, const std::string& name, const std::string& value,
                     std::string* error);

// A percept that reaches the expert only after its reaction delay.
template <class T>
class Delayed {
 public:
  explicit Delayed(T initial) : believed_(initial), pending_(initial) {}
  // Returns true when the believed value changed at this call.
  bool observe(const T& truth, double now, Rng& rng, const NoiseModel& n) {
    if (truth == believed_) {
      has_pending_ = false;
      return false;
    }
    if (!has_pending_) {
      has_pending_ = true;
      deadline_ =
          now + rng.clipped_normal(n.reaction_mean, n.reaction_sd, n.reaction_min, n.reaction_max);
    }
    pending_ = truth;
    if (now >= deadline_) {
      believed_ = pending_;
      has_pending_ = false;
      return true;
    }
    return false;
  }
  const T& believed() const { return believed_; }

 private:
  T believed_, pending_;
  bool has_pending_ = false;
  double deadline_ = 0.0;
};

// The index of the present vial nearest the centre of body's view, or -1.
int attended_vial(const Body& body, const VialField& field, const WorldParams& w);

// What the Task 1 and the Task 2 expert share: the noise, the world, the
// random stream, and how a person turns, to search (the tactic's way) or to
// face a target; each expert keeps its own modes and what it attends to.
class TurningExpert {
 protected:
  TurningExpert(Tactic tactic, const NoiseModel& noise, const WorldParams& w, std::uint64_t seed)
      : tactic_(tactic), n_(noise), w_(&w), rng_(seed) {}
  // -1 (clockwise) or +1; Mix tosses a coin each search.
  double search_direction();
  // A search turn at a random rate, sometimes after a hesitation.
  void turn_to_search(double now);
  // A turn toward a target at relative angle `rel` with an aim error; a
  // correction (after an overshoot) is slower and aims better.
  void turn_to_face(double rel, bool correction);

  Tactic tactic_;
  NoiseModel n_;
  const WorldParams* w_;
  Rng rng_;
  double pause_until_ = -1.0;
  double dir_ = 1.0, rate_ = 0.0, aim_error_ = 0.0;
};

class Expert1 : TurningExpert {
 public:
  Expert1(Tactic tactic, const NoiseModel& noise, const WorldParams& w, std::uint64_t seed);
  // One physics step; `picked` is how many vials the expert picked up in
  // the previous step.
  Command control(double now, const Body& self, const VialField& field, int picked);
  // Whether the vial it believes it attends to is still there (Task 3).
  bool has_vial(const VialField& field) const;

 private:
  enum class Mode { Search, Orient, Settle, Run };
  void begin_search(double now);
  void begin_orient(double rel, bool correction);

  Delayed<int> percept_{-1};
  Mode mode_ = Mode::Search;
  double settle_until_ = -1.0;
  bool settle_then_run_ = false;
  bool steering_ = false;
  double blip_until_ = -1.0, blip_dir_ = 0.0;
  bool picked_pending_ = false;
  bool started_ = false;
};

struct Percept2 {
  int centre = -1;  // live bot nearest the centre of view
  int enemy = -1;   // live enemy nearest the centre of view
  bool operator==(const Percept2& o) const { return centre == o.centre && enemy == o.enemy; }
};

Percept2 attended_bots(const Body& body, const BotField& field, const WorldParams& w);

class Expert2 : TurningExpert {
 public:
  Expert2(Tactic tactic, const NoiseModel& noise, const WorldParams& w, std::uint64_t seed);
  // One physics step; `downed` is whether a shot of the previous step
  // downed a bot.
  Command control(double now, const Body& self, const BotField& field, bool downed);
  // Whether the enemy it believes it attends to is still up (Task 3).
  bool has_enemy(const BotField& field) const;

 private:
  enum class Mode { Search, Orient, Settle, Fire, Avoid };
  void plan(double now, const Body& self, const BotField& field);
  void begin_search(double now);
  void begin_orient(double rel, bool correction);
  bool friend_ahead(const Body& self, const BotField& field) const;
  // A live friend nearer than `range` whose disc, widened by 0.15 m,
  // covers the line of fire.
  bool friend_in_line(const Body& self, const BotField& field, double range) const;

  Delayed<Percept2> percept_{Percept2{}};
  Mode mode_ = Mode::Search;
  double settle_until_ = -1.0;
  bool kill_pending_ = false;
  bool started_ = false;
};

// Task 3: the Task 2 expert and the Task 1 expert in one head, each with its
// own percept, reaction delays and noise (its own seeded stream), stepped
// together every physics step; what it does is the Task 2 expert's when
// that one attends to an enemy (orient, fire when ahead, never with a
// friend ahead or in the line of fire), else the Task 1 expert's when that
// one attends to a vial (orient, run, pick up), else the Task 2 expert's
// search (turning, and turning away from a friend ahead).  The imitator's
// attention rule (features.hpp, attend3) is the same order: enemy, vial,
// friend, nothing.
class Expert3 {
 public:
  Expert3(Tactic tactic, const NoiseModel& noise, const WorldParams& w, std::uint64_t seed);
  // One physics step; `picked` as Expert1's, `downed` as Expert2's.
  Command control(double now, const Body& self, const VialField& vials, const BotField& bots,
                  int picked, bool downed);
  // Which of the two was followed at the last step: 2 (enemy), 1 (vial),
  // 0 (search).
  int last_driver() const { return driver_; }

 private:
  Expert2 fighter_;
  Expert1 collector_;
  int driver_ = 0;
};

}  // namespace arena
