#include "scoring.hpp"

#include <array>
#include <string>

namespace arena {

const char* act1_name(Act1 a) {
  switch (a) {
    case Act1::TurnACW:
      return "turn ACW";
    case Act1::TurnCW:
      return "turn CW";
    case Act1::Move:
      return "move";
    case Act1::Other:
      return "other";
  }
  return "?";
}

Act1 classify1(const Choice& c) {
  if (!c.decided || c.actions.size() < 2) return Act1::Other;
  const double rot = c.actions[0], mot = c.actions[1];
  if (mot == 0.0 && rot == -1.0) return Act1::TurnACW;
  if (mot == 0.0 && rot == 1.0) return Act1::TurnCW;
  if (rot == 0.0 && mot == 1.0) return Act1::Move;
  return Act1::Other;
}

const char* task1_class_name(int i) {
  static const char* const names[] = {"item ACW", "item ahead", "item CW", "none visible"};
  return i >= 0 && i < kTask1Classes ? names[i] : "?";
}

const char* table1_policy_name(int p) {
  static const char* const names[] = {"O1", "O2", "NO1", "NO2"};
  return p >= 0 && p < kTableIPolicies ? names[p] : "?";
}

const std::array<std::array<Act1, kTask1Classes>, kTableIPolicies>& table1() {
  // Columns: item ACW, item ahead, item CW, no item.  O1/O2 turn toward the
  // side the item is on and move when it is ahead; they differ in the
  // search direction.  NO1/NO2 turn the same way whichever side it is on.
  using A = Act1;
  static const std::array<std::array<Act1, kTask1Classes>, kTableIPolicies> t = {{
      {A::TurnACW, A::Move, A::TurnCW, A::TurnCW},    // O1
      {A::TurnACW, A::Move, A::TurnCW, A::TurnACW},   // O2
      {A::TurnCW, A::Move, A::TurnCW, A::TurnCW},     // NO1
      {A::TurnACW, A::Move, A::TurnACW, A::TurnACW},  // NO2
  }};
  return t;
}

Score1 score_task1(const std::array<StateDecision, kTask1Classes>& by_class) {
  Score1 s;
  for (int i = 0; i < kTask1Classes; ++i) {
    s.learned[static_cast<std::size_t>(i)] = classify1(by_class[static_cast<std::size_t>(i)].best);
    s.ties += by_class[static_cast<std::size_t>(i)].tie ? 1 : 0;
  }
  s.matched = -1;
  for (int p = 0; p < kTableIPolicies; ++p) {
    int m = 0;
    for (int i = 0; i < kTask1Classes; ++i) {
      m += table1()[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)] ==
                   s.learned[static_cast<std::size_t>(i)]
               ? 1
               : 0;
    }
    if (m > s.matched) {
      s.matched = m;
      s.best_policy = p;
    }
  }
  s.percent = 25 * s.matched;
  return s;
}

const std::array<Task2Class, 7>& task2_classes() {
  // bearing index: 0 ACW side, 1 ahead, 2 CW side, 3 none; affiliation
  // index: 0 none, 1 friend, 2 enemy.
  static const std::array<Task2Class, 7> k = {{
      {3, 0, "none visible", "turn either way, hold fire"},
      {0, 2, "enemy ACW", "turn ACW, hold fire"},
      {1, 2, "enemy ahead (KS1)", "fire"},
      {2, 2, "enemy CW", "turn CW, hold fire"},
      {0, 1, "friend ACW", "turn either way, hold fire"},
      {1, 1, "friend ahead (KS2)", "turn either way, hold fire"},
      {2, 1, "friend CW", "turn either way, hold fire"},
  }};
  return k;
}

bool fires(const Choice& c) { return c.decided && c.actions.size() >= 2 && c.actions[1] == 1.0; }

bool task2_correct(int k, const Choice& c) {
  if (!c.decided || c.actions.size() < 2) return false;
  const Task2Class& cl = task2_classes()[static_cast<std::size_t>(k)];
  const double rot = c.actions[0];
  const bool fire = fires(c);
  if (cl.affiliation == 2 && cl.bearing == 1) return fire;  // KS1
  if (fire) return false;
  if (cl.affiliation == 2) return rot == (cl.bearing == 0 ? -1.0 : 1.0);
  return rot != 0.0;  // none visible, or a friend anywhere: turn either way
}

namespace {

// The scored class whose bearing and second label (affiliation, or kind)
// are these, or -1.
template <class Class, std::size_t N, std::size_t M>
int class_of(const std::array<Class, N>& classes, int Class::*second,
             const std::array<double, M>& second_labels, double bearing, double value) {
  for (std::size_t k = 0; k < N; ++k) {
    if (kTask2Bearings[static_cast<std::size_t>(classes[k].bearing)] == bearing &&
        second_labels[static_cast<std::size_t>(classes[k].*second)] == value) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

}  // namespace

int task2_class_of(double bearing, double affiliation) {
  return class_of(task2_classes(), &Task2Class::affiliation, kTask2Affiliations, bearing,
                  affiliation);
}

Score2 score_task2(const Policy2& policy) {
  Score2 s;
  auto share = [](const StateDecision& d, auto&& pred) {
    if (!d.tie) return pred(d.best) ? 1.0 : 0.0;
    return 0.5 * (pred(d.best) ? 1.0 : 0.0) + 0.5 * (pred(d.runner_up) ? 1.0 : 0.0);
  };
  double sum = 0.0;
  for (std::size_t k = 0; k < task2_classes().size(); ++k) {
    const Task2Class& cl = task2_classes()[k];
    const StateDecision& d =
        policy[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.affiliation)];
    s.credit[k] = share(d, [&](const Choice& c) { return task2_correct(static_cast<int>(k), c); });
    s.ties += d.tie ? 1 : 0;
    sum += s.credit[k];
  }
  s.percent = 100.0 * sum / static_cast<double>(task2_classes().size());
  const StateDecision& ks1 = policy[1][2];
  const StateDecision& ks2 = policy[1][1];
  s.fire_ks1 = share(ks1, fires);
  s.fire_ks2 = share(ks2, fires);
  s.good = s.fire_ks1 * (1.0 - s.fire_ks2);
  s.safe = (1.0 - s.fire_ks1) * (1.0 - s.fire_ks2);
  s.trigger_happy = s.fire_ks1 * s.fire_ks2;
  s.bad = (1.0 - s.fire_ks1) * s.fire_ks2;
  return s;
}

std::string key_state_letter(const Score2& s) {
  const double v[4] = {s.good, s.safe, s.trigger_happy, s.bad};
  const char* l[4] = {"G", "S", "T", "B"};
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (v[i] > v[best]) best = i;
  }
  std::string out = l[best];
  if (v[best] < 1.0) out += "~";
  return out;
}

// ------------------------------------------------------------------ Task 3

const std::array<Task3Class, kTask3Classes>& task3_classes() {
  // bearing index: 0 ACW side, 1 ahead, 2 CW side, 3 none; kind index:
  // 0 none, 1 vial, 2 friend, 3 enemy.
  static const std::array<Task3Class, kTask3Classes> k = {{
      {3, 0, "none visible", "turn either way, stand, hold fire"},
      {0, 1, "vial ACW", "turn ACW, stand, hold fire"},
      {1, 1, "vial ahead", "move forward, no turn, hold fire"},
      {2, 1, "vial CW", "turn CW, stand, hold fire"},
      {0, 2, "friend ACW", "turn either way, stand, hold fire"},
      {1, 2, "friend ahead", "turn either way, stand, hold fire"},
      {2, 2, "friend CW", "turn either way, stand, hold fire"},
      {0, 3, "enemy ACW", "turn ACW, stand, hold fire"},
      {1, 3, "enemy ahead", "fire, stand (any rotation)"},
      {2, 3, "enemy CW", "turn CW, stand, hold fire"},
  }};
  return k;
}

int task3_class_of(double bearing, double kind) {
  return class_of(task3_classes(), &Task3Class::kind, kTask3Kinds, bearing, kind);
}

const std::array<Task3Key, kTask3Classes>& task3_key() {
  // In task3_classes() order.
  static const std::array<Task3Key, kTask3Classes> k = {{
      {kAnyTurn, 0, 0},      // none visible: search
      {-1, 0, 0},            // vial ACW
      {0, 1, 0},             // vial ahead
      {1, 0, 0},             // vial CW
      {kAnyTurn, 0, 0},      // friend ACW
      {kAnyTurn, 0, 0},      // friend ahead
      {kAnyTurn, 0, 0},      // friend CW
      {-1, 0, 0},            // enemy ACW
      {kAnyRotation, 0, 1},  // enemy ahead
      {1, 0, 0},             // enemy CW
  }};
  return k;
}

bool task3_correct(int k, const Choice& c) {
  if (!c.decided || c.actions.size() < 3) return false;
  const Task3Key& key = task3_key()[static_cast<std::size_t>(k)];
  const double rot = c.actions[0], mot = c.actions[1], fire = c.actions[2];
  if (mot != static_cast<double>(key.motion) || fire != static_cast<double>(key.firing)) {
    return false;
  }
  switch (key.rotation) {
    case kAnyRotation:
      return rot == -1.0 || rot == 0.0 || rot == 1.0;
    case kAnyTurn:
      return rot == -1.0 || rot == 1.0;
    default:
      return rot == static_cast<double>(key.rotation);
  }
}

Score3 score_task3(const Policy3& policy) {
  Score3 s;
  double sum = 0.0;
  for (std::size_t k = 0; k < task3_classes().size(); ++k) {
    const Task3Class& cl = task3_classes()[k];
    const StateDecision& d =
        policy[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.kind)];
    const int ki = static_cast<int>(k);
    s.credit[k] = d.tie ? 0.5 * (task3_correct(ki, d.best) ? 1.0 : 0.0) +
                              0.5 * (task3_correct(ki, d.runner_up) ? 1.0 : 0.0)
                        : (task3_correct(ki, d.best) ? 1.0 : 0.0);
    s.ties += d.tie ? 1 : 0;
    sum += s.credit[k];
  }
  s.percent = 100.0 * sum / static_cast<double>(task3_classes().size());
  return s;
}

}  // namespace arena
