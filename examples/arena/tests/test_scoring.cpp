// The scorer on the paper's Table I policies, on hand-made wrong ones, on
// the Task 2 key states and the tie rule; and the peer's counting.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "check.hpp"
#include "peer.hpp"
#include "scoring.hpp"

using namespace arena;

namespace {

StateDecision act(double rot, double second, bool decided = true) {
  StateDecision d;
  d.best.decided = decided;
  d.best.actions = {rot, second};
  return d;
}

StateDecision of(Act1 a) {
  switch (a) {
    case Act1::TurnACW:
      return act(-1, 0);
    case Act1::TurnCW:
      return act(1, 0);
    case Act1::Move:
      return act(0, 1);
    case Act1::Other:
      break;
  }
  return act(0, 0, false);
}

std::array<StateDecision, 4> policy1(Act1 a, Act1 b, Act1 c, Act1 d) {
  return {of(a), of(b), of(c), of(d)};
}

void test_table1() {
  for (int p = 0; p < kTableIPolicies; ++p) {
    const auto& row = table1()[static_cast<std::size_t>(p)];
    Score1 s = score_task1(policy1(row[0], row[1], row[2], row[3]));
    CHECK(s.matched == 4);
    CHECK(s.percent == 100);
    CHECK(s.best_policy == p);
  }
  // The optimal policies turn toward the side the item is on.
  CHECK(table1()[0][0] == Act1::TurnACW && table1()[0][2] == Act1::TurnCW);
  CHECK(table1()[1][0] == Act1::TurnACW && table1()[1][2] == Act1::TurnCW);
  // The non-optimal ones turn the same way for both sides.
  CHECK(table1()[2][0] == table1()[2][2] && table1()[3][0] == table1()[3][2]);
  CHECK(table1()[2][0] != table1()[3][0]);
}

void test_wrong1() {
  using A = Act1;
  // Nothing learned: only no-decisions.
  CHECK(score_task1(policy1(A::Other, A::Other, A::Other, A::Other)).percent == 0);
  // Turn away from the item: sides swapped, moving right, search CW.
  // Against O1 {ACW, move, CW, CW}: ahead and search match -> 50 %;
  // NO1 {CW, move, CW, CW}: side ACW matches? no: CW vs our ACW... compute:
  // ours {CW, move, ACW, CW}: O1 2, O2 1, NO1 3, NO2 2 -> 75 %, NO1.
  Score1 s = score_task1(policy1(A::TurnCW, A::Move, A::TurnACW, A::TurnCW));
  CHECK(s.percent == 75);
  CHECK(s.best_policy == 2);
  // Moving when the item is to the side, standing still when it is ahead.
  s = score_task1(policy1(A::Move, A::Other, A::Move, A::TurnACW));
  CHECK(s.percent == 25);
  CHECK(s.best_policy == 1);
  // One pair wrong.
  s = score_task1(policy1(A::TurnACW, A::TurnCW, A::TurnCW, A::TurnACW));
  CHECK(s.percent == 75);
  CHECK(s.best_policy == 1);
  // Turning while moving is neither a turn nor a move in the paper's terms.
  StateDecision both = act(1, 1);
  CHECK(classify1(both.best) == A::Other);
  CHECK(classify1(act(0, -1).best) == A::Other);
  CHECK(classify1(act(-1, 0, false).best) == A::Other);
  // Not 100 % only because of one no-decision.
  auto p = policy1(A::TurnACW, A::Move, A::TurnCW, A::TurnCW);
  p[3] = act(1, 0, false);
  CHECK(score_task1(p).percent == 75);
}

Policy2 optimal2() {
  Policy2 p;
  for (auto& row : p) {
    for (auto& d : row) d = act(1, 0);  // turn CW, hold fire
  }
  p[0][2] = act(-1, 0);  // enemy ACW: turn ACW
  p[1][2] = act(0, 1);   // enemy ahead: fire
  p[2][2] = act(1, 0);   // enemy CW: turn CW
  return p;
}

void test_task2() {
  Score2 s = score_task2(optimal2());
  CHECK(s.good == 1.0 && s.safe == 0.0 && s.trigger_happy == 0.0 && s.bad == 0.0);
  CHECK(s.percent == 100.0);

  // Fires at anything ahead: trigger-happy, one class wrong of seven.
  Policy2 p = optimal2();
  p[1][1] = act(0, 1);
  s = score_task2(p);
  CHECK(s.trigger_happy == 1.0 && s.good == 0.0);
  CHECK(s.percent > 85.7 && s.percent < 85.8);

  // Fires at friends, not at enemies: bad.
  p = optimal2();
  p[1][1] = act(0, 1);
  p[1][2] = act(1, 0);
  s = score_task2(p);
  CHECK(s.bad == 1.0);

  // Holds fire everywhere, no decision in KS1: safe.
  p = optimal2();
  p[1][2] = act(0, 0, false);
  s = score_task2(p);
  CHECK(s.safe == 1.0);

  // Turning away from an enemy is wrong; firing while turning toward is wrong.
  p = optimal2();
  p[0][2] = act(1, 0);
  p[2][2] = act(1, 1);
  s = score_task2(p);
  CHECK(s.good == 1.0);
  CHECK(s.percent > 71.4 && s.percent < 71.5);

  // A tie in KS1 between firing and turning counts half: Good 0.5, Safe 0.5.
  p = optimal2();
  p[1][2].tie = true;
  p[1][2].runner_up.decided = true;
  p[1][2].runner_up.actions = {1, 0};
  s = score_task2(p);
  CHECK(s.good == 0.5 && s.safe == 0.5);
  CHECK(s.credit[2] == 0.5);
  CHECK(s.ties == 1);
  // Standing still when nothing is visible is wrong.
  p = optimal2();
  p[3][0] = act(0, 0);
  CHECK(score_task2(p).credit[0] == 0.0);
  // The five impossible classes are not scored.
  p = optimal2();
  p[3][1] = act(0, 1);
  p[3][2] = act(0, 1);
  p[0][0] = act(0, 1);
  CHECK(score_task2(p).percent == 100.0);
}

void test_peer() {
  Cloner c;
  for (int i = 0; i < 5; ++i) c.record({0.0}, {0.0, 1.0});
  for (int i = 0; i < 3; ++i) c.record({0.0}, {1.0, 0.0});
  c.record({1.0}, {1.0, 0.0});
  c.record({1.0}, {0.0, 0.0});
  StateDecision d = c.decide({0.0});
  CHECK(d.best.decided && d.best.actions == std::vector<double>({0.0, 1.0}) && !d.tie);
  d = c.decide({1.0});
  CHECK(d.best.decided && d.tie);
  CHECK(!c.decide({100.0}).best.decided);
  CHECK(c.states() == 2);
}

// Which classes a demonstration showed: a tick counts only in a scored class
// and with an action the key accepts there; the credit is split by it.
void test_shown() {
  CHECK(task2_class_of(100.0, 0.0) == 0);
  CHECK(task2_class_of(0.0, 2.0) == 2);
  CHECK(task2_class_of(1.0, 1.0) == 6);
  CHECK(task2_class_of(100.0, 2.0) == -1);  // cannot occur
  CHECK(task2_class_of(0.0, 0.0) == -1);
  CHECK(task3_class_of(0.0, kKindVial) == 2);
  CHECK(task3_class_of(100.0, kKindEnemy) == -1);
  ShownClasses<7> s;
  const auto tick = [&](double b, double a, double rot, double fire) {
    const int k = task2_class_of(b, a);
    s.record(k, k >= 0 && task2_correct(k, Choice{true, {rot, fire}}));
  };
  tick(0.0, 2.0, 0.0, 1.0);    // enemy ahead, fires: KS1 shown
  tick(-1.0, 2.0, 0.0, 0.0);   // enemy ACW, holds still: not the key's
  tick(-1.0, 2.0, 1.0, 0.0);   // turns away from it: not either
  tick(1.0, 2.0, 1.0, 0.0);    // enemy CW, turns CW: shown
  tick(100.0, 2.0, 1.0, 0.0);  // cannot occur: ignored
  CHECK(s.shown[2] && s.shown[3]);
  CHECK(!s.shown[0] && !s.shown[1] && !s.shown[4] && !s.shown[5] && !s.shown[6]);
  CHECK(s.share() == 100.0 * 2 / 7);
  const std::array<double, 7> credit = {0, 1, 1, 0.5, 1, 1, 0};
  CHECK(s.mean_credit(credit, true) == 75.0);   // (1 + 0.5) / 2
  CHECK(s.mean_credit(credit, false) == 60.0);  // (0 + 1 + 1 + 1 + 0) / 5
  ShownTotals t;
  t.add(s, credit);
  t.add(ShownClasses<7>{}, credit);  // a trial that showed nothing
  CHECK(t.share() == 100.0 * 2 / 14);
  CHECK(t.correct_shown() == 75.0);
  CHECK(t.correct_unshown() == 100.0 * (3 + 4.5) / 12);
  CHECK(ShownTotals{}.correct_shown() == -1.0);
}

}  // namespace

int main() {
  test_table1();
  test_wrong1();
  test_task2();
  test_peer();
  test_shown();
  return checks_exit_status("arena scoring");
}
