// The imitator's sensors.  Everything the learner hears passes through
// here, and through libcoil's feature helpers (coil_feature_*): the
// expert's rotation and motion from its observed pose, and the bearing (and
// for Task 2 the affiliation) of the target nearest the centre of the
// expert's view, computed with the expert's pose as observer but only over
// the targets the imitator itself can see (expert-centric coordinates, as
// in the paper).
#pragma once

#include <string>
#include <vector>

#include "coil/coil.h"
#include "scoring.hpp"
#include "task1.hpp"
#include "task2.hpp"
#include "world.hpp"

namespace arena {

// Thresholds of the feature helpers.
struct FeatureParams {
  double turn_dead_band = deg(10.0);    // rad/s: slower turns are "not rotating"
  double motion_dead_band = 0.5;        // m/s: slower is "not moving"
  double forward_half_angle = deg(45);  // displacement within this of the heading: forward
};

// Sets one FeatureParams field by name (angles in degrees, turn_dead_band
// in degrees per second); false if unknown or not a number.
bool set_feature_param(FeatureParams& f, const std::string& name, const std::string& value,
                       std::string* error);

// Affiliation labels of Task 2 (a nominal channel).
enum : int { kAffNone = 0, kAffFriend = 1, kAffEnemy = 2 };

struct Bearing {
  double label = COIL_BEARING_NONE;
  int target = -1;  // index into the field's list, or -1
};

// The view cone the bearing helper is given (the world's cone).
coil_view_cone make_cone(const WorldParams& w);

// The bearing class of the target nearest the centre of `observer`'s view,
// over the candidate targets (x, y pairs; `index` maps them to the field).
Bearing bearing_of(const Body& observer, const coil_view_cone& cone, const std::vector<double>& xy,
                   const std::vector<int>& index);

// --perception distance (Task 1): the attended vial's distance from the
// observer in bands, an ordinal channel whose labels are band indices, so
// that one band's step weighs as much as a nominal mismatch and "nothing
// visible" is one step past the farthest band (not a far-off 100, which
// makes every category holding it near-universal; see docs/ARENA.md).
// Labels are doubles, as every coil label is, so the bands are double
// constants rather than an enum (clang's -Wenum-float-conversion).
constexpr double kDistWithin2 = 0;   // at most 2 m
constexpr double kDistWithin5 = 1;   // 2 to 5 m
constexpr double kDistWithin10 = 2;  // 5 to 10 m
constexpr double kDistFar = 3;       // beyond 10 m
constexpr double kDistNone = 4;      // nothing visible
double distance_band(double metres);

// --perception line_of_fire (Task 2): 1 when a live friend the observer can
// see, other than the attended target, is nearer than that target and its
// disc (plus the expert's 0.15 m margin) covers the observer's heading;
// 0 otherwise, and when nothing is attended.  `xy`/`index` are the visible
// targets (positions from `xy`, teams from the field), `attended` an index
// into the field or -1.
double friend_in_line(const Body& observer, const BotField& field, const std::vector<double>& xy,
                      const std::vector<int>& index, int attended, const WorldParams& w);

// Labels of the channels, in the order the learner declares them (the
// --perception ones only when that option is on).
struct Task1Labels {
  double rotation = 0, motion = 0, bearing = COIL_BEARING_NONE;
  double distance = kDistNone;
};
struct Task2Labels {
  double rotation = 0, firing = 0, bearing = COIL_BEARING_NONE, affiliation = kAffNone;
  double friend_in_line = 0;
};
// What a shooter perceived as it fired, for classing its friend hits
// (docs/ARENA.md "Acting"): an enemy ahead with a friend in the line of
// fire (the state the expert holds fire in), a friend attended, or else.
enum class ShotContext { InLine, AttendingFriend, Other };
ShotContext shot_context(const Task2Labels& seen);
// Task 3: the kind is one of kKindNone, kKindVial, kKindFriend, kKindEnemy
// (scoring.hpp).
struct Task3Labels {
  double rotation = 0, motion = 0, firing = 0, bearing = COIL_BEARING_NONE, kind = 0;
};

// Task 3's attention, the expert's (expert.hpp, Expert3): the enemy
// nearest the centre of the observer's view if one is in view, else the
// vial nearest the centre, else the friend nearest the centre, else
// nothing.  Each group is given to the bearing helper in that order, over
// the candidates (x, y pairs) of that group; the first that yields a target
// decides the bearing and the kind.
struct Candidates3 {
  std::vector<double> enemy_xy, vial_xy, friend_xy;
  std::vector<int> enemy, vial, friend_;
  void clear();
};
void attend3(const Body& observer, const coil_view_cone& cone, const Candidates3& c,
             double& bearing, double& kind);

// What the imitator makes of the expert, one sensor cycle at a time.
class ExpertObserver {
 public:
  ExpertObserver(const WorldParams& w, const FeatureParams& f)
      : w_(&w), f_(f), cone_(make_cone(w)) {}
  Task1Labels observe1(const Body& imitator, const Body& expert, const VialField& field);
  Task2Labels observe2(const Body& imitator, const Body& expert, bool expert_firing,
                       const BotField& field);
  Task3Labels observe3(const Body& imitator, const Body& expert, bool expert_firing,
                       const VialField& vials, const BotField& bots);

 private:
  void motion_labels(const Body& expert, double& rotation, double* motion);
  const WorldParams* w_;
  FeatureParams f_;
  coil_view_cone cone_;
  bool primed_ = false;
  Body last_;
  std::vector<double> xy_;
  std::vector<int> index_;
  Candidates3 c3_;
};

// The imitator's own perception while it acts alone (rotation, motion and
// firing are left 0).
Task1Labels own_perception1(const Body& self, const VialField& field, const WorldParams& w);
Task2Labels own_perception2(const Body& self, const BotField& field, const WorldParams& w);
Task3Labels own_perception3(const Body& self, const VialField& vials, const BotField& bots,
                            const WorldParams& w);

}  // namespace arena
