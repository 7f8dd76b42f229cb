// The SVII-A tree on MTM's candidates (behaviour/candidate_tree.hpp), on
// candidates written by hand into an Mtm:
//  - a channel outside a candidate's P-span is unknown, and such a
//    candidate goes down every branch with its weight shared: worked by
//    hand below (six fire at an enemy without a bearing, four turn right
//    and four left toward a bearing without an affiliation);
//  - weights decide: the same with more firing candidates flips the
//    branches; ties go to the action labels declared first;
//  - pruning removes a split on a channel the action does not depend on;
//  - the split is chosen by gain ratio, not gain;
//  - channels outside `usable` are never split on, and a candidate over
//    none of them is no case;
//  - one A-event, one vote: equal cases one A-event brought count once
//    (a channel outside `usable` multiplies them), also for what is left of
//    an A-event whose first candidates were evicted;
//  - a leaf's confidence (C4.5's estimate of its accuracy), and the leaf
//    and evidence decide() gives;
//  - a label a split never saw: the leaves below and the cases that do
//    not know the channel vote with their confidence, not their cases;
//  - the caps: a tree grown in the room of one candidate stays one leaf;
//  - a copy decides as its original.
#include <cmath>

#include "behaviour/candidate_tree.hpp"
#include "mutual_information/mtm.hpp"
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// Task 2's channels: rotation (-1 0 1, rest 0), firing (0 1, rest 0);
// affiliation (nominal 0 none, 1 friend, 2 enemy), bearing (-1 0 1 100).
std::vector<ChannelSpec> specs() {
  return {action("rotation", {-1, 0, 1}, 0), action("firing", {0, 1}, 0),
          perception("affiliation", {0, 1, 2}, 0, COIL_ROLE_EVENT, COIL_SCALE_NOMINAL),
          perception("bearing", {-1, 0, 1, 100}, 100, COIL_ROLE_SEGMENT)};
}
constexpr unsigned kRot = 0, kFire = 1, kAff = 0, kBear = 1;
constexpr Label kLeft = 0, kStill = 1, kRight = 2;  // rotation label indices
constexpr Label kHold = 0, kShoot = 1;              // firing
constexpr Label kEnemy = 2;                         // affiliation
constexpr Label kBLeft = 0, kBAhead = 1, kBRight = 2, kBNone = 3;

struct Box {
  explicit Box(const Channels& ch, std::uint32_t capacity = 64,
               CandidateTree::Limits limits = CandidateTree::kLimits)
      : ch_(ch), mem_(std::size_t(capacity) * 512 + (1 << 16)) {
    if (!mtm.init(mem_.arena(), capacity, ch.a().dims, ch.p().dims)) std::abort();
    if (!tree.init(mem_.arena(), capacity, ch.p().channel_count, ch.a().channel_count, limits))
      std::abort();
  }
  // A candidate: action labels on `as` (side indices -> label), perception
  // labels on `ps`; `times` of them, each its own A-event, or with
  // `same_event` all brought by one A-event (after the last add's, when
  // `continues`).
  void add(Span as, std::vector<Label> a, Span ps, std::vector<Label> p, int times = 1,
           bool same_event = false, bool continues = false) {
    Value va(ch_.a()), vp(ch_.p());
    for (unsigned k = 0; k < a.size(); ++k)
      if ((as >> k) & 1) va.pure(k, a[k]);
    for (unsigned k = 0; k < p.size(); ++k)
      if ((ps >> k) & 1) vp.pure(k, p[k]);
    for (int i = 0; i < times; ++i)
      mtm.push(as, va.data(), ps, vp.data(), true, !same_event || (i == 0 && !continues));
  }
  void fit(Span usable = ~Span(0)) {
    Arena& scratch = mem_.arena();
    const std::size_t before = scratch.used();
    tree.fit(mtm, ch_.a(), ch_.p(), usable, 1, scratch);
    assert_int_equal(scratch.used(), before);  // the growing arrays are given back
  }
  // The decision for (affiliation, bearing), as (rotation, firing).
  std::pair<Label, Label> decide(Label aff, Label bear) const {
    const Label state[2] = {aff, bear};
    Label out[2] = {99, 99};
    if (!tree.decide(state, out)) return {255, 255};
    return {out[kRot], out[kFire]};
  }

  const Channels& ch_;
  Memory mem_;
  Mtm mtm;
  CandidateTree tree;
};

const Span kRotOnly = bit(kRot), kFireOnly = bit(kFire);
const Span kAffOnly = bit(kAff), kBearOnly = bit(kBear);

void unknown_values(void**) {
  Channels ch(specs());
  Box b(ch);
  // Six fire at an enemy (bearing outside the span); four turn right
  // toward bearing CW and four left toward bearing ACW (affiliation
  // outside).  Affiliation has one known label, so bearing splits: gain
  // 8/14 x 1 bit.  The six go down both branches with weight 3 each,
  // outvoted there by the four turns.  A bearing no case had (ahead) is
  // decided by the root's situations: the six that do not know bearing
  // vote fire with their confidence, 0.25^(1/6) = 0.79, against each
  // leaf's 4 of 7 (about 0.37 for right, the same for left).
  b.add(kFireOnly, {kStill, kShoot}, kAffOnly, {kEnemy, 0}, 6);
  b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 4);
  b.add(kRotOnly, {kLeft, kHold}, kBearOnly, {0, kBLeft}, 4);
  b.fit();
  assert_int_equal(b.tree.cases(), 14);
  assert_int_equal(b.tree.nodes(), 3);
  assert_int_equal(b.tree.leaves(), 2);
  assert_true(b.decide(kEnemy, kBRight) == std::make_pair(kRight, kHold));
  assert_true(b.decide(kEnemy, kBLeft) == std::make_pair(kLeft, kHold));
  assert_true(b.decide(kEnemy, kBAhead) == std::make_pair(kStill, kShoot));
  assert_true(b.decide(0, kBNone) == std::make_pair(kStill, kShoot));
}

void one_event_one_vote(void**) {
  Channels ch(specs());
  {
    // One A-event fires at an enemy: its candidate over affiliation, and
    // five over affiliation and bearing (the bearing churning under it).
    // Two short A-events turn right with the enemy in view.  With bearing
    // not usable, the six firing candidates are one case (enemy -> fire),
    // outvoted by the two turns; counted each, they would win 6 to 2.
    Box b(ch);
    b.add(kFireOnly, {kStill, kShoot}, kAffOnly, {kEnemy, 0}, 1, true);
    b.add(kFireOnly, {kStill, kShoot}, kAffOnly | kBearOnly, {kEnemy, kBAhead}, 3, true, true);
    b.add(kFireOnly, {kStill, kShoot}, kAffOnly | kBearOnly, {kEnemy, kBLeft}, 2, true, true);
    b.add(kRotOnly, {kRight, kHold}, kAffOnly, {kEnemy, 0}, 2);
    b.fit(kAffOnly);
    assert_int_equal(b.tree.cases(), 3);
    assert_int_equal(b.tree.duplicates(), 5);
    assert_true(b.decide(kEnemy, kBAhead) == std::make_pair(kRight, kHold));
    // With bearing usable the firing cases differ (bearing unknown, ahead,
    // left): three of the six are cases, and the fire wins 3 to 2.
    b.fit();
    assert_int_equal(b.tree.cases(), 5);
    assert_int_equal(b.tree.duplicates(), 3);
    assert_true(b.decide(kEnemy, kBNone) == std::make_pair(kStill, kShoot));
  }
  {
    // Equal cases of different A-events are each a vote.
    Box b(ch);
    b.add(kFireOnly, {kStill, kShoot}, kAffOnly, {kEnemy, 0}, 3);
    b.fit();
    assert_int_equal(b.tree.cases(), 3);
    assert_int_equal(b.tree.duplicates(), 0);
  }
  {
    // Room for four: an A-event of three equal candidates, then one of
    // two evicts its first.  The two left of it are still one A-event's.
    Box b(ch, 4);
    b.add(kFireOnly, {kStill, kShoot}, kAffOnly, {kEnemy, 0}, 3, true);
    b.add(kRotOnly, {kRight, kHold}, kAffOnly, {kEnemy, 0}, 2, true);
    assert_int_equal(b.mtm.size(), 4);
    b.fit();
    assert_int_equal(b.tree.cases(), 2);
    assert_int_equal(b.tree.duplicates(), 2);
  }
}

void leaf_confidence(void**) {
  // C4.5's accuracy estimate of a leaf: 1 - the upper limit at 0.25 of its
  // error rate.  No error among n cases: the limit is 1 - 0.25^(1/n).
  using Leaf = CandidateTree::Leaf;
  assert_true(CandidateTree::confidence(Leaf{0, 0.0, 0.0}) == 0.0);
  assert_true(std::fabs(CandidateTree::confidence(Leaf{0, 1.0, 1.0}) - 0.25) < 1e-12);
  assert_true(std::fabs(CandidateTree::confidence(Leaf{0, 20.0, 20.0}) - std::pow(0.25, 0.05)) <
              1e-12);
  // Three errors in twelve: the normal approximation, z the upper 0.25
  // quantile, f = (3 + 0.5) / 12.
  const double z = 0.6744897501960817, n = 12.0, f = 3.5 / 12.0;
  const double r = (f + z * z / (2 * n) + z * std::sqrt(f / n - f * f / n + z * z / (4 * n * n))) /
                   (1 + z * z / n);
  assert_true(std::fabs(CandidateTree::confidence(Leaf{0, 12.0, 9.0}) - (1.0 - r)) < 1e-9);
  // A leaf of more disagreeing than agreeing weight cannot be: never below 0.
  assert_true(CandidateTree::confidence(Leaf{0, 2.0, 0.5}) >= 0.0);

  // decide() names the leaf and its evidence: four turn right toward
  // bearing CW, four left toward ACW, one of them weighed 1 at its leaf.
  Channels ch(specs());
  Box b(ch);
  b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 4);
  b.add(kRotOnly, {kLeft, kHold}, kBearOnly, {0, kBLeft}, 3);
  b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBLeft}, 1);
  b.fit();
  const Label state[2] = {0, kBLeft};
  Label out[2] = {99, 99};
  Leaf leaf;
  assert_true(b.tree.decide(state, out, &leaf));
  assert_int_equal(out[kRot], kLeft);
  assert_true(leaf.number > 1 && leaf.cases == 4.0 && leaf.agreeing == 3.0);
  // A bearing no case had stops at the root (8 cases, 5 turn right): the
  // leaves vote, right with 0.25^(1/4) = 0.71 against left's 3 of 4.
  const Label unseen[2] = {0, kBAhead};
  assert_true(b.tree.decide(unseen, out, &leaf));
  assert_true(leaf.number == 1 && leaf.cases == 8.0 && leaf.agreeing == 5.0);
  assert_int_equal(out[kRot], kRight);
}

void unseen_label_situations(void**) {
  // A label a split never saw is a situation the demonstration did not
  // show: what the expert does across the situations below decides, not
  // what fills most of its candidates.  Six fire at bearing ahead (bursts
  // at one enemy), two turn right at CW and two at ACW (the search, turning
  // away).  The root splits on bearing into three pure leaves; "no bearing"
  // (100) is decided by their votes: fire 0.25^(1/6) = 0.79 against right
  // 0.25^(1/2) + 0.25^(1/2) = 1.0, though fire has 6 cases of 10.
  Channels ch(specs());
  Box b(ch);
  b.add(kFireOnly, {kStill, kShoot}, kBearOnly, {0, kBAhead}, 6);
  b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 2);
  b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBLeft}, 2);
  b.fit();
  assert_int_equal(b.tree.leaves(), 3);
  assert_true(b.decide(0, kBAhead) == std::make_pair(kStill, kShoot));
  const Label unseen[2] = {0, kBNone};
  Label out[2] = {99, 99};
  CandidateTree::Leaf leaf;
  assert_true(b.tree.decide(unseen, out, &leaf));
  assert_true(out[kRot] == kRight && out[kFire] == kHold);
  assert_true(leaf.number == 1 && leaf.cases == 10.0 && leaf.agreeing == 4.0);
  // With two more firing cases, fire's one leaf (0.25^(1/8) = 0.84) is
  // still outvoted: a vote grows slowly with its leaf's cases.
  Box d(ch);
  d.add(kFireOnly, {kStill, kShoot}, kBearOnly, {0, kBAhead}, 8);
  d.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 2);
  d.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBLeft}, 2);
  d.fit();
  assert_true(d.decide(0, kBNone) == std::make_pair(kRight, kHold));
  // One right turn fewer at ACW leaves a leaf of one (0.25), and right's
  // 0.75 loses to fire's 0.79.
  Box c(ch);
  c.add(kFireOnly, {kStill, kShoot}, kBearOnly, {0, kBAhead}, 6);
  c.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 2);
  c.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBLeft}, 1);
  c.fit();
  assert_true(c.decide(0, kBNone) == std::make_pair(kStill, kShoot));
}

void weights_and_ties(void**) {
  Channels ch(specs());
  {
    // Twelve firing candidates bring weight 6 to each branch: 6 against 4,
    // fire everywhere -- and then pruning finds the split worth nothing.
    Box b(ch);
    b.add(kFireOnly, {kStill, kShoot}, kAffOnly, {kEnemy, 0}, 12);
    b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 4);
    b.add(kRotOnly, {kLeft, kHold}, kBearOnly, {0, kBLeft}, 4);
    b.fit();
    assert_true(b.decide(kEnemy, kBRight) == std::make_pair(kStill, kShoot));
    assert_true(b.decide(kEnemy, kBLeft) == std::make_pair(kStill, kShoot));
    assert_int_equal(b.tree.leaves(), 1);
  }
  {
    // A tie (two against two, no channel to split on): the action labels
    // declared first, rotation -1 before rotation 1.
    Box b(ch);
    b.add(kRotOnly, {kRight, kHold}, kAffOnly, {kEnemy, 0}, 2);
    b.add(kRotOnly, {kLeft, kHold}, kAffOnly, {kEnemy, 0}, 2);
    b.fit();
    assert_true(b.decide(kEnemy, kBNone) == std::make_pair(kLeft, kHold));
  }
}

void pruning_and_usable(void**) {
  Channels ch(specs());
  {
    // The action depends on bearing; affiliation is noise, known to every
    // case.  The tree splits on bearing alone.
    Box b(ch);
    for (int k = 0; k < 8; ++k) {
      const Label aff = static_cast<Label>(k % 3);
      b.add(kRotOnly, {kRight, kHold}, kAffOnly | kBearOnly, {aff, kBRight});
      b.add(kRotOnly, {kLeft, kHold}, kAffOnly | kBearOnly,
            {static_cast<Label>((k + 1) % 3), kBLeft});
      b.add(kFireOnly, {kStill, kShoot}, kAffOnly | kBearOnly,
            {static_cast<Label>((k + 2) % 3), kBAhead});
    }
    b.fit();
    assert_int_equal(b.tree.leaves(), 3);
    for (Label aff = 0; aff < 3; ++aff) {
      assert_true(b.decide(aff, kBRight) == std::make_pair(kRight, kHold));
      assert_true(b.decide(aff, kBLeft) == std::make_pair(kLeft, kHold));
      assert_true(b.decide(aff, kBAhead) == std::make_pair(kStill, kShoot));
    }
    // Only affiliation usable: bearing is never split on, and the
    // candidates keep their affiliation alone (noise: one leaf).
    b.fit(kAffOnly);
    assert_int_equal(b.tree.cases(), 24);
    assert_int_equal(b.tree.leaves(), 1);
  }
  {
    // A candidate over no usable channel is no case.
    Box b(ch);
    b.add(kFireOnly, {kStill, kShoot}, kBearOnly, {0, kBAhead}, 5);
    b.add(kRotOnly, {kRight, kHold}, kAffOnly, {kEnemy, 0}, 1);
    b.fit(kAffOnly);
    assert_int_equal(b.tree.cases(), 1);
    assert_true(b.decide(kEnemy, kBAhead) == std::make_pair(kRight, kHold));
    b.fit(0);
    assert_int_equal(b.tree.cases(), 0);
    Label state[2] = {kEnemy, kBAhead}, out[2] = {7, 7};
    assert_false(b.tree.decide(state, out));
    assert_int_equal(out[0], 7);
  }
}

void gain_ratio(void**) {
  // Both channels split the cases purely (gain 1 bit each), affiliation
  // into three branches (2, 2, 4 cases: split information 1.5), bearing
  // into two (4, 4: 1).  Gain ratio picks bearing.  So at affiliation 2
  // with a bearing no case had, the root decides: a tie of 4 against 4,
  // which the action labels declared first win (turn left); a tree split
  // on affiliation (by gain alone) would fire there.
  Channels ch(specs());
  Box b(ch);
  b.add(kRotOnly, {kLeft, kHold}, kAffOnly | kBearOnly, {0, kBLeft}, 2);
  b.add(kRotOnly, {kLeft, kHold}, kAffOnly | kBearOnly, {1, kBLeft}, 2);
  b.add(kFireOnly, {kStill, kShoot}, kAffOnly | kBearOnly, {kEnemy, kBRight}, 4);
  b.fit();
  assert_int_equal(b.tree.leaves(), 2);
  assert_true(b.decide(kEnemy, kBAhead) == std::make_pair(kLeft, kHold));
  assert_true(b.decide(kEnemy, kBRight) == std::make_pair(kStill, kShoot));
  assert_true(b.decide(0, kBLeft) == std::make_pair(kLeft, kHold));
}

void caps_and_copy(void**) {
  Channels ch(specs());
  // Room for one candidate: MTM keeps the newest, the tree one leaf.
  {
    Box b(ch, 1);
    b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 3);
    b.add(kRotOnly, {kLeft, kHold}, kBearOnly, {0, kBLeft}, 1);
    b.fit();
    assert_int_equal(b.tree.cases(), 1);
    assert_int_equal(b.tree.leaves(), 1);
    assert_true(b.decide(0, kBRight) == std::make_pair(kLeft, kHold));
  }
  // Each cap, lowered, keeps the root a leaf and counts the split it drops
  // (the default caps make a two-leaf tree of the same candidates).
  auto with_limits = [&](CandidateTree::Limits limits) {
    Box b(ch, 16, limits);
    b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 4);
    b.add(kRotOnly, {kLeft, kHold}, kBearOnly, {0, kBLeft}, 4);
    b.fit();
    return std::make_pair(b.tree.leaves(), b.tree.splits_dropped());
  };
  assert_true(with_limits(CandidateTree::kLimits) == std::make_pair(2u, 0u));
  assert_true(with_limits(CandidateTree::Limits{0, 8, 64}) == std::make_pair(1u, 1u));  // nodes
  assert_true(with_limits(CandidateTree::Limits{4, 0, 64}) == std::make_pair(1u, 1u));  // rows
  assert_true(with_limits(CandidateTree::Limits{4, 8, 0}) == std::make_pair(1u, 1u));   // work
  // A copy (a shared model's) decides as its original, in every state.
  Box b(ch);
  b.add(kFireOnly, {kStill, kShoot}, kAffOnly, {kEnemy, 0}, 6);
  b.add(kRotOnly, {kRight, kHold}, kBearOnly, {0, kBRight}, 4);
  b.add(kRotOnly, {kLeft, kHold}, kBearOnly, {0, kBLeft}, 4);
  b.fit();
  Memory mem(1 << 14);
  CandidateTree copy;
  assert_true(copy.copy_of(mem.arena(), b.tree));
  for (Label aff = 0; aff < 3; ++aff)
    for (Label bear = 0; bear < 4; ++bear) {
      const Label state[2] = {aff, bear};
      Label x[2], y[2];
      assert_true(b.tree.decide(state, x) && copy.decide(state, y));
      assert_memory_equal(x, y, 2);
    }
  // The work bound grows linearly in MTM's capacity.
  assert_true(CandidateTree::fit_steps(200, 6, 2) ==
              2 * CandidateTree::fit_steps(100, 6, 2) - (6 * 4.0 + 6 * 17.0));
}

}  // namespace

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(unknown_values),   cmocka_unit_test(one_event_one_vote),
      cmocka_unit_test(leaf_confidence),  cmocka_unit_test(unseen_label_situations),
      cmocka_unit_test(weights_and_ties), cmocka_unit_test(pruning_and_usable),
      cmocka_unit_test(gain_ratio),       cmocka_unit_test(caps_and_copy),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
