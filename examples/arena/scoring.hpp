// Scoring exactly as the paper (§VI), on any learned policy: COIL's, as
// coil_query and coil_policy_get report it, or the peer's.  Definitions in
// docs/ARENA.md, "Scoring".
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace arena {

// One decision for one perceptual state.
struct Choice {
  bool decided = false;         // false: no decision (the paper's null assignment)
  std::vector<double> actions;  // one label per action channel, declaration order
};

// The decision, and whether it shares the top with a different action: the
// paper's "decimals arise ..." -- such a state counts half for each action.
struct StateDecision {
  Choice best;
  double confidence = 0;  // COIL's (coil_decision.confidence); 0 for the peers
  bool tie = false;
  Choice runner_up;  // meaningful when tie
};

// ---------------------------------------------------------------- Task 1
// The paper's actions: what an (rotation, motion) decision amounts to.
enum class Act1 { TurnACW = 0, TurnCW = 1, Move = 2, Other = 3 };
const char* act1_name(Act1 a);  // "turn ACW", "turn CW", "move", "other"
// Turn ACW/CW: rotation -1/1 with motion 0; move: motion 1 with rotation 0;
// anything else (both at once, backward, rest labels, no decision): other.
Act1 classify1(const Choice& c);

// Perceptual classes in the paper's Table I column order.
constexpr int kTask1Classes = 4;
constexpr std::array<double, kTask1Classes> kTask1Bearings = {-1.0, 0.0, 1.0, 100.0};
const char* task1_class_name(int i);  // "item ACW", "item ahead", "item CW", "none"

// Table I: O1, O2, NO1, NO2.
constexpr int kTableIPolicies = 4;
const char* table1_policy_name(int p);
const std::array<std::array<Act1, kTask1Classes>, kTableIPolicies>& table1();

struct Score1 {
  std::array<Act1, kTask1Classes> learned{};
  int matched = 0;      // best number of matching pairs, 0..4
  int percent = 0;      // 25 x matched
  int best_policy = 0;  // the Table I policy matched best (ties: O1, O2, NO1, NO2)
  int ties = 0;         // states whose runner-up shared the top (not split in Task 1)
};
Score1 score_task1(const std::array<StateDecision, kTask1Classes>& by_class);

// ---------------------------------------------------------------- Task 2
// Bearing labels x affiliation labels, the odometer over both.
constexpr int kBearings = 4;      // -1, 0, 1, 100
constexpr int kAffiliations = 3;  // 0 none, 1 friend, 2 enemy
constexpr std::array<double, kBearings> kTask2Bearings = {-1.0, 0.0, 1.0, 100.0};
constexpr std::array<double, kAffiliations> kTask2Affiliations = {0.0, 1.0, 2.0};

// The seven classes that can occur (bearing 100 exactly when no target is
// visible); the other five are not scored.
struct Task2Class {
  int bearing;      // index into kTask2Bearings
  int affiliation;  // index into kTask2Affiliations
  const char* name;
  const char* optimal;  // the optimal action, in words
};
const std::array<Task2Class, 7>& task2_classes();

// Does choice c do the optimal thing in class k?  (actions: rotation, firing)
bool task2_correct(int k, const Choice& c);
bool fires(const Choice& c);
// The scored class (index into task2_classes()) of a perceptual state, or
// -1 for a state that cannot occur.
int task2_class_of(double bearing, double affiliation);

struct Score2 {
  double good = 0, safe = 0, trigger_happy = 0, bad = 0;  // sum to 1 (halves on ties)
  double fire_ks1 = 0, fire_ks2 = 0;                      // fraction firing in KS1, KS2
  std::array<double, 7> credit{};                         // per scored class, 0, 0.5 or 1
  double percent = 0;                                     // mean credit x 100
  int ties = 0;
};
// policy[b][a]: the decision at bearing index b, affiliation index a.
using Policy2 = std::array<std::array<StateDecision, kAffiliations>, kBearings>;
Score2 score_task2(const Policy2& policy);

// "G", "S", "T", "B" of the key states for a whole-number result; for
// split results the largest share.
std::string key_state_letter(const Score2& s);

// ---------------------------------------------------------------- Task 3
// Vials, friends and enemies in one world (docs/ARENA.md, "Task 3").  The
// kind channel's labels: what the expert attends to, enemy before vial
// before friend.  Labels are doubles (clang's -Wenum-float-conversion), so
// these are double constants, not an enum.
constexpr double kKindNone = 0;
constexpr double kKindVial = 1;
constexpr double kKindFriend = 2;
constexpr double kKindEnemy = 3;
constexpr int kKinds = 4;
constexpr std::array<double, kKinds> kTask3Kinds = {kKindNone, kKindVial, kKindFriend, kKindEnemy};

// The ten classes that can occur (bearing 100 exactly when the kind is
// none); the other six are not scored.  Actions: rotation, motion, firing.
struct Task3Class {
  int bearing;  // index into kTask2Bearings (-1, 0, 1, 100)
  int kind;     // index into kTask3Kinds
  const char* name;
  const char* optimal;  // the optimal action, in words
};
constexpr int kTask3Classes = 10;
const std::array<Task3Class, kTask3Classes>& task3_classes();

// The optimal policy as a key: per class, the rotation wanted (-1, 0, 1, or
// kAnyTurn: -1 or 1, kAnyRotation: any), the motion and the firing wanted.
constexpr int kAnyTurn = 2;      // rotation -1 or 1 (turn either way)
constexpr int kAnyRotation = 3;  // rotation not scored (fine aim while firing)
struct Task3Key {
  int rotation;  // -1, 0, 1, kAnyTurn, kAnyRotation
  int motion;    // 0 or 1
  int firing;    // 0 or 1
};
const std::array<Task3Key, kTask3Classes>& task3_key();

// Does choice c do the optimal thing in class k?  (actions: rotation,
// motion, firing; no decision is never right)
bool task3_correct(int k, const Choice& c);

struct Score3 {
  std::array<double, kTask3Classes> credit{};  // per class, 0, 0.5 or 1 (a mean across contexts)
  double percent = 0;                          // mean credit x 100
  int ties = 0;
};
// policy[b][k]: the decision at bearing index b, kind index k.
using Policy3 = std::array<std::array<StateDecision, kKinds>, kBearings>;
Score3 score_task3(const Policy3& policy);
int task3_class_of(double bearing, double kind);  // -1: a class not scored

// Which scored classes the demonstration *shows*: at least one tick, as the
// learner heard it, in that class with an action the key accepts.  A class
// never shown can be answered right only by chance or by a learner's bias
// (a search direction that happens to be the turn wanted), so the share shown
// says how much of a table the demonstration can teach at all, and COIL's
// credit on the shown classes how much of that it learned.
template <std::size_t N>
struct ShownClasses {
  std::array<bool, N> shown{};
  // A demonstration tick in class k (-1: not scored); right: its action
  // is one the key accepts there.
  void record(int k, bool right) {
    if (k >= 0 && right) shown[static_cast<std::size_t>(k)] = true;
  }
  double share() const;  // in %, of the N classes
  // Mean of credit over the shown classes (or the unshown: shown == false),
  // in %; -1 when there is none.
  double mean_credit(const std::array<double, N>& credit, bool over_shown) const;
};

// Over a run: the share of (trial, class) pairs shown, and COIL's mean
// credit on the pairs shown and on those not (in %; -1 when there is none).
struct ShownTotals {
  double pairs = 0, shown = 0, credit_shown = 0, credit_unshown = 0;
  template <std::size_t N>
  void add(const ShownClasses<N>& s, const std::array<double, N>& credit) {
    for (std::size_t k = 0; k < N; ++k) {
      pairs += 1;
      if (s.shown[k]) {
        shown += 1;
        credit_shown += credit[k];
      } else {
        credit_unshown += credit[k];
      }
    }
  }
  double share() const { return pairs > 0 ? 100.0 * shown / pairs : 0.0; }
  double correct_shown() const { return shown > 0 ? 100.0 * credit_shown / shown : -1.0; }
  double correct_unshown() const {
    return pairs > shown ? 100.0 * credit_unshown / (pairs - shown) : -1.0;
  }
};

template <std::size_t N>
double ShownClasses<N>::share() const {
  int n = 0;
  for (bool b : shown) n += b ? 1 : 0;
  return 100.0 * n / static_cast<double>(N);
}

template <std::size_t N>
double ShownClasses<N>::mean_credit(const std::array<double, N>& credit, bool over_shown) const {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < N; ++k) {
    if (shown[k] != over_shown) continue;
    sum += credit[k];
    ++n;
  }
  return n == 0 ? -1.0 : 100.0 * sum / n;
}

}  // namespace arena
