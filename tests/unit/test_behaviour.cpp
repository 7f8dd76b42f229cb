// Long-term memory and action selection (DESIGN.md step 5 end, step 6,
// §V-F): filing and merging M-E items, and choosing among the items whose
// P-category contains the perceptual state.
#include <cmath>

#include "behaviour/act.hpp"
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// A-side: 0 rotation, 1 motion (-1/0/1, rest 0).  P-side: 0 bearing
// (-1/0/1/100), 1 affiliation (nominal none / friend / enemy).
// Ordinal coordinates are label positions on [0, 1] (rotation -1/0/1 at
// 0/0.5/1; bearing -1/0/1/100 at 0, 1/101, 2/101, 1), so radii and
// distances are in label units divided by the channel's range (2 for
// rotation and motion, 101 for bearing).
std::vector<ChannelSpec> specs() {
  return {action("rotation", {-1, 0, 1}, 0), action("motion", {-1, 0, 1}, 0),
          perception("bearing", {-1, 0, 1, 100}, 100),
          perception("affiliation", {0, 1, 2}, 0, COIL_ROLE_SEGMENT, COIL_SCALE_NOMINAL)};
}
constexpr unsigned kR = 0, kM = 1, kB = 0, kAff = 1;
const Span R = bit(kR), M = bit(kM), B = bit(kB), AFF = bit(kAff);
constexpr Label kFriend = 1, kEnemy = 2;

class LtmBox {
 public:
  LtmBox(const Channels& ch, std::uint32_t capacity)
      : ch_(ch),
        mem_(std::size_t(capacity) * (sizeof(Item) + 8 * (ch.a().dims + ch.p().dims)) + 4096),
        scratch_(select_scratch_bytes(capacity, ch.a().channel_count) + 4096) {
    if (!ltm.init(mem_.arena(), capacity, ch.a().dims, ch.p().dims)) std::abort();
  }

  Ltm::Added add(bool motivation, Span as, const Value& a, Span ps, const Value& p, double ra,
                 double rp, double mi, std::uint32_t support = 1, double created = 0.0) {
    Item it{0, motivation, as, ps, a.data(), p.data(), ra, rp, mi, support, created};
    return ltm.add(ch_.a(), ch_.p(), it);
  }

  struct Choice {
    int item, runner_up;
    std::vector<Label> actions, runner_up_actions;
    double confidence;
  };
  Choice select(const Value& state, bool fallback = true, int rule = COIL_CONFLICT_HIGHEST_MI) {
    const std::uint32_t na = ch_.a().channel_count;
    Choice c{-2, -2, std::vector<Label>(na, 99), std::vector<Label>(na, 99), -1.0};
    Selection sel;
    sel.actions = c.actions.data();
    sel.runner_up_actions = c.runner_up_actions.data();
    const SelectParams params{fallback, rule};
    select_action(ltm, ch_.a(), ch_.p(), state.data(), nullptr, params, scratch_.arena(), &sel);
    assert_int_equal(scratch_.arena().used(), 0);
    c.item = sel.item;
    c.runner_up = sel.runner_up;
    c.confidence = sel.confidence;
    return c;
  }

  Ltm ltm;

 private:
  const Channels& ch_;
  Memory mem_;
  Memory scratch_;
};

// Common values.
struct Vals {
  explicit Vals(const Channels& ch)
      : cw(ch.a()),
        cw75(ch.a()),
        acw(ch.a()),
        fwd(ch.a()),
        b_cw(ch.p()),
        b_ahead(ch.p()),
        b_cw_enemy(ch.p()),
        friend_(ch.p()) {
    cw.pure(kR, kPos);
    cw75.label_mean(kR, 0.75);  // position 0.875
    acw.pure(kR, kNeg);
    fwd.pure(kM, kPos);
    b_cw.pure(kB, kBCw);
    b_ahead.pure(kB, kBAhead);
    b_cw_enemy.pure(kB, kBCw).pure(kAff, kEnemy);
    friend_.pure(kAff, kFriend);
  }
  Value cw, cw75, acw, fwd, b_cw, b_ahead, b_cw_enemy, friend_;
};

// A perceptual state: every perception channel at a pure label.
Value state(const Channels& ch, Label bearing, Label affiliation = 0) {
  Value s(ch.p());
  s.pure(kB, bearing).pure(kAff, affiliation);
  return s;
}

// ------------------------------------------------------------ LTM

// add() copies the prototypes and numbers the items.
void test_ltm_add_copies(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  Value a(ch.a());
  a.pure(kR, kPos);
  assert_true(l.add(true, R, a, B, v.b_cw, 0, 0, 0.5, 2, 7.0) == Ltm::Added::added);
  a.pure(kR, kNeg);  // the caller's buffer changes; the item does not
  assert_int_equal(l.ltm.size(), 1);
  Item it = l.ltm.at(0);
  assert_int_equal(it.id, 1);
  assert_true(it.motivation);
  assert_int_equal(it.a_span, R);
  assert_int_equal(it.p_span, B);
  assert_true(it.a[ch.a().slots[kR].offset] == 1.0);          // label 1: position 1
  assert_true(it.p[ch.p().slots[kB].offset] == 2.0 / 101.0);  // label 1: (1 - -1) / 101
  assert_true(near(ch.p().summary(kB, it.p), 1.0));
  assert_true(it.mi == 0.5 && it.support == 2 && it.created_at == 7.0);
  assert_true(l.add(true, R, v.acw, B, v.b_cw, 0, 0, 0.5) == Ltm::Added::added);
  assert_int_equal(l.ltm.at(1).id, 2);
}

// Same kind, same spans, the new prototypes inside the existing item's
// A-unit and P-category (distance <= radius): support added, higher I
// kept, the existing prototype and radii unchanged.  In labels:
//   item: rotation 1 (r_a 0.5) | bearing 1 (r_p 0), I 0.4, support 2.
//   + rotation 0.75 | bearing 1, I 0.3, support 3 -> merged: 5, I 0.4
//   + rotation 0.5  | bearing 1, I 0.9, support 1 -> merged (d = 0.5): 6, 0.9
//   + rotation 0.25 | bearing 1 -> outside the A-unit: a new item
//   + rotation 1    | bearing 0 -> outside the P-category: a new item
// In positions (rotation's range 2) r_a is 0.25 and the distances 0.125,
// 0.25 (on the boundary: merged), 0.375.
void test_ltm_merge(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 8);
  Value r50(ch.a()), r25(ch.a());
  r50.label_mean(kR, 0.5);
  r25.label_mean(kR, 0.25);
  assert_true(ch.a().distance(R, v.cw.data(), r50.data()) == 0.25);
  l.add(true, R, v.cw, B, v.b_cw, 0.5 / 2.0, 0.0, 0.4, 2);
  assert_true(l.add(true, R, v.cw75, B, v.b_cw, 0.1, 0.0, 0.3, 3) == Ltm::Added::merged);
  assert_int_equal(l.ltm.size(), 1);
  assert_int_equal(l.ltm.at(0).support, 5);
  assert_true(l.ltm.at(0).mi == 0.4);
  assert_true(l.add(true, R, r50, B, v.b_cw, 0.0, 0.0, 0.9, 1) == Ltm::Added::merged);
  Item it = l.ltm.at(0);
  assert_int_equal(it.support, 6);
  assert_true(it.mi == 0.9);
  assert_true(it.a[0] == 1.0 && it.radius_a == 0.25 && it.radius_p == 0.0);
  assert_true(l.add(true, R, r25, B, v.b_cw, 0.0, 0.0, 0.9) == Ltm::Added::added);
  assert_true(l.add(true, R, v.cw, B, v.b_ahead, 0.0, 0.0, 0.9) == Ltm::Added::added);
  assert_int_equal(l.ltm.size(), 3);
}

// A Motivation item and an Expectation item never merge, nor do items
// whose spans differ, whatever their prototypes.
void test_ltm_no_merge_across_kind_or_span(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 8);
  l.add(true, R, v.cw, B, v.b_cw, 1.0, 1.0, 0.5);
  assert_true(l.add(false, R, v.cw, B, v.b_cw, 1.0, 1.0, 0.5) == Ltm::Added::added);
  assert_true(l.add(true, R | M, v.cw, B, v.b_cw, 1.0, 1.0, 0.5) == Ltm::Added::added);
  assert_true(l.add(true, R, v.cw, B | AFF, v.b_cw, 1.0, 1.0, 0.5) == Ltm::Added::added);
  assert_int_equal(l.ltm.size(), 4);
  assert_true(l.add(false, R, v.cw, B, v.b_cw, 0.0, 0.0, 0.1) == Ltm::Added::merged);
  assert_int_equal(l.ltm.at(1).support, 2);
  assert_int_equal(l.ltm.at(0).support, 1);
}

// A full LTM forgets the item of least support x I, or refuses a newcomer
// worth no more than that; the survivors keep their age order; ids go on
// (from 1: 0 is COIL_NO_ITEM).
void test_ltm_eviction(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 2);
  assert_true(l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.5, 1) == Ltm::Added::added);   // 0.5
  assert_true(l.add(true, R, v.acw, B, v.b_cw, 0, 0, 0.5, 3) == Ltm::Added::added);  // 1.5
  // Worth 1.0: takes the place of the first (0.5), although it is newer.
  assert_true(l.add(true, M, v.fwd, B, v.b_ahead, 0, 0, 0.5, 2) == Ltm::Added::added_evicting);
  assert_int_equal(l.ltm.size(), 2);
  assert_int_equal(l.ltm.at(0).id, 2);
  assert_int_equal(l.ltm.at(1).id, 3);
  assert_true(l.ltm.at(1).a[ch.a().slots[kM].offset] == 1.0);
  // Worth 0.1, then exactly the least (1.0): refused, nothing changes.
  assert_true(l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.1, 1) == Ltm::Added::refused);
  assert_true(l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.25, 4) == Ltm::Added::refused);
  assert_int_equal(l.ltm.at(0).id, 2);
  assert_int_equal(l.ltm.at(1).id, 3);
  // Worth more than the least: the evicted one's twin is new again.
  assert_true(l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.5, 4) == Ltm::Added::added_evicting);
  assert_int_equal(l.ltm.at(0).id, 2);
  assert_int_equal(l.ltm.at(1).id, 4);
}

// ------------------------------------------------------------ selection

// No items: no decision, every action at rest.
void test_select_empty(void**) {
  Channels ch(specs());
  LtmBox l(ch, 4);
  auto c = l.select(state(ch, kBCw));
  assert_int_equal(c.item, -1);
  assert_int_equal(c.runner_up, -1);
  assert_true(c.actions[kR] == kRest && c.actions[kM] == kRest);
  assert_true(c.runner_up_actions[kR] == kRest && c.runner_up_actions[kM] == kRest);
}

// Motivation items first, even against an Expectation item of higher I.
void test_select_motivation_first(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  l.add(false, R, v.cw, B, v.b_cw, 0, 0, 0.9);
  l.add(true, R, v.acw, B, v.b_cw, 0, 0, 0.2);
  auto c = l.select(state(ch, kBCw));
  assert_int_equal(c.item, 1);
  assert_int_equal(c.actions[kR], kNeg);
  assert_int_equal(c.runner_up, -1);  // the runner-up comes from the same kind
}

// Highest I; the runner-up is the best item proposing another action.
void test_select_highest_mi(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.3);
  l.add(true, M, v.fwd, B, v.b_cw, 0, 0, 0.6);
  l.add(true, R, v.acw, B, v.b_cw, 0, 0, 0.5);
  auto c = l.select(state(ch, kBCw));
  assert_int_equal(c.item, 1);
  assert_true(c.actions[kR] == kRest && c.actions[kM] == kPos);
  assert_int_equal(c.runner_up, 2);
  assert_true(c.runner_up_actions[kR] == kNeg && c.runner_up_actions[kM] == kRest);
}

// Equal I: more items voting for the same action win.  Items 1 (rotation
// 1) and 2 (rotation 0.75 in labels, position 0.875, nearest label 1) both
// propose "turn clockwise" (2 votes); item 0,
// older, proposes anticlockwise (1 vote).  Of the two, the older.
void test_select_tie_votes(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  l.add(true, R, v.acw, B, v.b_cw, 0, 0, 0.5);
  l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.5);
  l.add(true, R, v.cw75, B, v.b_cw, 0, 0, 0.5);
  auto c = l.select(state(ch, kBCw));
  assert_int_equal(c.item, 1);
  assert_int_equal(c.actions[kR], kPos);
  assert_int_equal(c.runner_up, 0);
  assert_int_equal(c.runner_up_actions[kR], kNeg);
}

// Equal I and votes: the wider (more specific) P-span wins, then the
// older item.
void test_select_tie_span_then_older(void**) {
  Channels ch(specs());
  Vals v(ch);
  {
    LtmBox l(ch, 4);
    l.add(true, R, v.acw, B, v.b_cw, 0, 0, 0.5);
    l.add(true, R, v.cw, B | AFF, v.b_cw_enemy, 0, 0, 0.5);
    auto c = l.select(state(ch, kBCw, kEnemy));
    assert_int_equal(c.item, 1);
    assert_int_equal(c.actions[kR], kPos);
    assert_int_equal(c.runner_up, 0);
  }
  {
    LtmBox l(ch, 4);
    l.add(true, R, v.acw, B, v.b_cw, 0, 0, 0.5);
    l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.5);
    auto c = l.select(state(ch, kBCw, kEnemy));
    assert_int_equal(c.item, 0);
    assert_int_equal(c.actions[kR], kNeg);
    assert_int_equal(c.runner_up, 1);
  }
}

// COIL_CONFLICT_MOST_SPECIFIC ranks by P-span size first, then as usual.
void test_select_most_specific(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.9);
  l.add(true, R, v.acw, B | AFF, v.b_cw_enemy, 0, 0, 0.2);
  auto s = state(ch, kBCw, kEnemy);
  auto c = l.select(s, true, COIL_CONFLICT_HIGHEST_MI);
  assert_int_equal(c.item, 0);
  assert_int_equal(c.runner_up, 1);
  c = l.select(s, true, COIL_CONFLICT_MOST_SPECIFIC);
  assert_int_equal(c.item, 1);
  assert_int_equal(c.actions[kR], kNeg);
  assert_int_equal(c.runner_up, 0);
  // Where the specific item does not match, the general one decides.
  c = l.select(state(ch, kBCw, kFriend), true, COIL_CONFLICT_MOST_SPECIFIC);
  assert_int_equal(c.item, 0);
}

// COIL_CONFLICT_NARROWEST: the widest P-span first, then the smallest
// P-radius, then I.  Two items of the same span {bearing, affiliation}: a
// disjunctive one (radius 0.5 on two nominal channels: "clockwise OR
// enemy") of high I, and the exact one (radius 0) of low I.  The exact one
// wins; the paper's rule picks the disjunction.
void test_select_narrowest(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  l.add(true, R, v.acw, B | AFF, v.b_cw_enemy, 0, 0.5, 0.9);
  l.add(true, R, v.cw, B | AFF, v.b_cw_enemy, 0, 0.0, 0.2);
  auto s = state(ch, kBCw, kEnemy);
  auto c = l.select(s, true, COIL_CONFLICT_HIGHEST_MI);
  assert_int_equal(c.item, 0);
  c = l.select(s, true, COIL_CONFLICT_NARROWEST);
  assert_int_equal(c.item, 1);
  assert_int_equal(c.actions[kR], kPos);
  assert_int_equal(c.runner_up, 0);
  // A state only the disjunction holds: it decides.
  c = l.select(state(ch, kBCw, kFriend), true, COIL_CONFLICT_NARROWEST);
  assert_int_equal(c.item, 0);
  // A wider span still comes first: an item over one channel of radius 0
  // loses to the two-channel one of radius 0.5.
  LtmBox w(ch, 4);
  w.add(true, R, v.cw, B, v.b_cw, 0, 0.0, 0.9);
  w.add(true, R, v.acw, B | AFF, v.b_cw_enemy, 0, 0.5, 0.1);
  c = w.select(s, true, COIL_CONFLICT_NARROWEST);
  assert_int_equal(c.item, 1);
}

// No Motivation item matches: the Expectation items decide, unless the
// fallback is off.
void test_select_expectation_fallback(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  l.add(true, R, v.acw, B, v.b_ahead, 0, 0, 0.9);  // does not match bearing 1
  l.add(false, R, v.cw, B, v.b_cw, 0, 0, 0.3);
  l.add(false, M, v.fwd, B, v.b_cw, 0, 0, 0.1);
  auto on = l.select(state(ch, kBCw), true);
  assert_int_equal(on.item, 1);
  assert_int_equal(on.actions[kR], kPos);
  assert_int_equal(on.runner_up, 2);
  auto off = l.select(state(ch, kBCw), false);
  assert_int_equal(off.item, -1);
  assert_int_equal(off.runner_up, -1);
  assert_true(off.actions[kR] == kRest && off.actions[kM] == kRest);
  // Where a Motivation item matches, the fallback changes nothing.
  auto m = l.select(state(ch, kBAhead), true);
  assert_int_equal(m.item, 0);
}

// A matching Expectation item whose span strictly contains the Motivation
// winner's refines it (Task 2's enemy to the side: {enemy} -> fire matches,
// the expert was seen turning toward it); an Expectation item over the same
// or an unrelated span does not, nor does any with the fallback off.
void test_select_expectation_refines(void**) {
  Channels ch(specs());
  Vals v(ch);
  Value enemy(ch.p());
  enemy.pure(kAff, kEnemy);
  LtmBox l(ch, 8);
  l.add(true, M, v.fwd, AFF, enemy, 0, 0, 0.9);             // 0: {enemy} -> forward
  l.add(false, R, v.cw, B | AFF, v.b_cw_enemy, 0, 0, 0.2);  // 1: {cw, enemy} -> turn CW
  l.add(false, R, v.acw, AFF, enemy, 0, 0, 0.95);           // 2: same span as the winner
  l.add(false, R, v.acw, B, v.b_cw, 0, 0, 0.99);            // 3: not a superset
  auto c = l.select(state(ch, kBCw, kEnemy), true, COIL_CONFLICT_NARROWEST);
  assert_int_equal(c.item, 1);
  assert_true(c.actions[kR] == kPos && c.actions[kM] == kRest);
  assert_int_equal(c.runner_up, 0);  // the Motivation item it refined
  auto off = l.select(state(ch, kBCw, kEnemy), false, COIL_CONFLICT_NARROWEST);
  assert_int_equal(off.item, 0);
  assert_true(off.actions[kR] == kRest && off.actions[kM] == kPos);
  // Where the wider item does not match (enemy ahead), the winner stands.
  auto ahead = l.select(state(ch, kBAhead, kEnemy), true, COIL_CONFLICT_NARROWEST);
  assert_int_equal(ahead.item, 0);
  // A Motivation item over the wider span outranks the winner itself, and
  // then no Expectation item over that span refines it.
  l.add(true, M, v.fwd, B | AFF, v.b_cw_enemy, 0, 0, 0.3);  // 4
  auto wide = l.select(state(ch, kBCw, kEnemy), true, COIL_CONFLICT_NARROWEST);
  assert_int_equal(wide.item, 4);
  assert_true(wide.actions[kM] == kPos);
}

// The runner-up skips items proposing the winner's action.
void test_select_runner_up(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.9);
  l.add(true, R, v.cw75, B, v.b_cw, 0, 0, 0.8);
  l.add(true, M, v.fwd, B, v.b_cw, 0, 0, 0.3);
  auto c = l.select(state(ch, kBCw));
  assert_int_equal(c.item, 0);
  assert_int_equal(c.runner_up, 2);
  assert_true(c.runner_up_actions[kR] == kRest && c.runner_up_actions[kM] == kPos);
  LtmBox same(ch, 4);
  same.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.9);
  same.add(true, R, v.cw75, B, v.b_cw, 0, 0, 0.8);
  c = same.select(state(ch, kBCw));
  assert_int_equal(c.item, 0);
  assert_int_equal(c.runner_up, -1);
  assert_true(c.runner_up_actions[kR] == kRest && c.runner_up_actions[kM] == kRest);
}

// Confidence, by hand: each matching item's evidence is support x I (I
// clamped to 0..1); the choice's confidence is (the agreeing evidence plus
// a half) over (all of it plus one).
void test_select_confidence(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 8);
  l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.9, 4);      // 0: turn CW, evidence 3.6
  l.add(true, R, v.cw75, B, v.b_cw, 0, 0, 0.5, 2);    // 1: the same action (nearest label), 1.0
  l.add(true, M, v.fwd, B, v.b_cw, 0, 0, 0.3, 5);     // 2: forward, 1.5
  l.add(true, M, v.fwd, B, v.b_ahead, 0, 0, 0.8, 3);  // 3: does not match bearing CW
  auto c = l.select(state(ch, kBCw));
  assert_int_equal(c.item, 0);
  assert_true(std::fabs(c.confidence - ((3.6 + 1.0 + 0.5) / (3.6 + 1.0 + 1.5 + 1.0))) <= 1e-12);
  // Alone, one item of support 3 and I = 0.8: 2.9 / 3.4.
  auto ahead = l.select(state(ch, kBAhead));
  assert_int_equal(ahead.item, 3);
  assert_true(std::fabs(ahead.confidence - (2.9 / 3.4)) <= 1e-12);
  // Nothing matches: 0.
  auto none = l.select(state(ch, kBAcw));
  assert_int_equal(none.item, -1);
  assert_true(std::fabs(none.confidence - (0.0)) <= 0.0);
  // An I above 1 (a measure in bits) counts as 1.
  LtmBox bits(ch, 2);
  bits.add(true, R, v.cw, B, v.b_cw, 0, 0, 1.7, 2);
  assert_true(std::fabs(bits.select(state(ch, kBCw)).confidence - (2.5 / 3.0)) <= 1e-12);
}

// A refinement's confidence weighs the refiners and the Motivation winner
// it overrode.
void test_select_confidence_refined(void**) {
  Channels ch(specs());
  Vals v(ch);
  Value enemy(ch.p());
  enemy.pure(kAff, kEnemy);
  LtmBox l(ch, 4);
  l.add(true, M, v.fwd, AFF, enemy, 0, 0, 0.9, 2);             // 0: {enemy} -> forward, 1.8
  l.add(false, R, v.cw, B | AFF, v.b_cw_enemy, 0, 0, 0.5, 6);  // 1: refines: turn CW, 3.0
  auto c = l.select(state(ch, kBCw, kEnemy), true, COIL_CONFLICT_NARROWEST);
  assert_int_equal(c.item, 1);
  assert_true(std::fabs(c.confidence - (3.5 / (3.0 + 1.8 + 1.0))) <= 1e-12);
}

// Expectations, by hand: the Expectation items whose A-category holds the
// action and whose P-category does not hold the state predict; a next state
// in one of their P-categories meets the prediction; the best is the one of
// most support x I.
void test_predict(void**) {
  Channels ch(specs());
  Vals v(ch);
  Value b_none(ch.p());
  b_none.pure(kB, kBNone);
  LtmBox l(ch, 8);
  l.add(false, M, v.fwd, B, b_none, 0, 0, 0.9, 5);    // 0: forward -> nothing in view
  l.add(false, R, v.cw, B, v.b_cw, 0, 0, 0.4, 3);     // 1: turn CW -> item CW (1.2)
  l.add(false, R, v.cw, B, v.b_ahead, 0, 0, 0.4, 2);  // 2: turn CW -> item ahead (0.8)
  l.add(true, M, v.fwd, B, v.b_ahead, 0, 0, 0.8, 9);  // 3: a Motivation item: no prediction
  std::vector<Label> item_labels(std::size_t(l.ltm.size()) * ch.a().channel_count);
  item_actions(l.ltm, ch.a(), item_labels.data());
  const ActModel m{&l.ltm,
                   &ch.a(),
                   &ch.p(),
                   SelectParams{true, COIL_CONFLICT_NARROWEST},
                   COIL_NO_MATCH_NONE,
                   item_labels.data(),
                   0.0,
                   nullptr,
                   nullptr};
  std::vector<double> state(ch.p().dims), next(ch.p().dims), action(ch.a().dims);
  std::vector<std::uint64_t> matched(matched_words(l.ltm.size()));
  const ActWork work{state.data(), matched.data(), action.data(), next.data()};
  const Label forward[2] = {kRest, kPos}, turn_cw[2] = {kPos, kRest}, rest[2] = {kRest, kRest};
  const Label ahead[2] = {kBAhead, 0}, none[2] = {kBNone, 0}, acw[2] = {kBAcw, 0},
              cw[2] = {kBCw, 0};
  Prediction p = predict(m, ahead, forward, none, work);
  assert_true(p.made && p.met && p.best == 0);
  p = predict(m, none, turn_cw, acw, work);  // CW or ahead predicted; ACW is neither
  assert_true(p.made && !p.met && p.best == 1);
  p = predict(m, cw, turn_cw, ahead, work);  // item CW already seen: only item 2 predicts
  assert_true(p.made && p.met && p.best == 2);
  p = predict(m, ahead, rest, none, work);  // resting predicts nothing
  assert_true(!p.made && !p.met && p.best == -1);
  p = predict(m, none, forward, nullptr, work);  // already nothing in view
  assert_true(!p.made && p.best == -1);
}

// Channels outside the A-span get their rest label, whatever the
// prototype's coordinates there; inside it, the label nearest the mean.
void test_select_outside_span_rest(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  Value a(ch.a());
  a.label_mean(kR, 0.75).label_mean(kM, -1.0);  // motion not in the span
  l.add(true, R, a, B, v.b_cw, 0, 0, 0.5);
  auto c = l.select(state(ch, kBCw));
  assert_int_equal(c.item, 0);
  assert_int_equal(c.actions[kR], kPos);
  assert_int_equal(c.actions[kM], kRest);
  Label out[2] = {9, 9};
  item_action(ch.a(), l.ltm.at(0), out);
  assert_true(out[kR] == kPos && out[kM] == kRest);
  // With both channels spanned, both are decided.
  Value b(ch.a());
  b.label_mean(kR, -0.6).label_mean(kM, 0.9);
  Item it{0, true, R | M, B, b.data(), v.b_cw.data(), 0, 0, 0.5, 1, 0};
  item_action(ch.a(), it, out);
  assert_true(out[kR] == kNeg && out[kM] == kPos);
}

// The P-category contains the state when the distance over the item's
// P-span is at most r_p; channels outside the span do not count.  Bearing
// radii and distances are the label figures over its range 101.
void test_select_p_category(void**) {
  Channels ch(specs());
  Vals v(ch);
  {
    LtmBox l(ch, 4);
    l.add(true, R, v.cw, B, v.b_cw, 0, 1.0 / 101.0, 0.5);  // bearing 1, r_p 1 (/ 101)
    assert_int_equal(l.select(state(ch, kBCw, kEnemy)).item, 0);
    assert_int_equal(l.select(state(ch, kBAhead)).item, 0);  // d = 1 (/ 101): on the boundary
    assert_int_equal(l.select(state(ch, kBAcw)).item, -1);   // d = 2 (/ 101)
    assert_int_equal(l.select(state(ch, kBNone)).item, -1);  // d = 99 (/ 101)
    LtmBox wider(ch, 4);
    wider.add(true, R, v.cw, B, v.b_cw, 0, 99.0 / 101.0, 0.5);  // r_p 99 (/ 101)
    assert_int_equal(wider.select(state(ch, kBNone)).item, 0);
    assert_int_equal(wider.select(state(ch, kBAcw)).item, 0);
  }
  {
    LtmBox l(ch, 4);
    l.add(true, R, v.cw, AFF, v.friend_, 0, 0.0, 0.5);  // friend, r_p 0
    assert_int_equal(l.select(state(ch, kBNone, kFriend)).item, 0);
    assert_int_equal(l.select(state(ch, kBNone, kEnemy)).item, -1);
    LtmBox wide(ch, 4);
    wide.add(true, R, v.cw, AFF, v.friend_, 0, 1.0, 0.5);  // every affiliation
    assert_int_equal(wide.select(state(ch, kBNone, kEnemy)).item, 0);
  }
}

// SelectParams::relevant: an item whose P-span holds a channel outside the
// relevant mask takes no part, however well it matches; the default mask
// (every channel) is the paper's rule.
//   item 0: bearing 1 -> turn clockwise, I 0.9
//   item 1: affiliation enemy -> turn anticlockwise, I 0.5
//   item 2: {bearing, affiliation} -> move forward, I 0.3
// State bearing 1, enemy: every item matches.
void test_select_relevant_mask(void**) {
  Channels ch(specs());
  Vals v(ch);
  LtmBox l(ch, 4);
  Value enemy(ch.p());
  enemy.pure(kAff, kEnemy);
  l.add(true, R, v.cw, B, v.b_cw, 0, 0, 0.9);
  l.add(true, R, v.acw, AFF, enemy, 0, 0, 0.5);
  l.add(true, M, v.fwd, B | AFF, v.b_cw_enemy, 0, 0, 0.3);
  const Value s = state(ch, kBCw, kEnemy);
  auto choose = [&](Span relevant, std::vector<Label>* actions) {
    const std::uint32_t na = ch.a().channel_count;
    actions->assign(na, 99);
    std::vector<Label> runner(na, 99);
    Memory scratch(select_scratch_bytes(4, na) + 4096);
    Selection sel;
    sel.actions = actions->data();
    sel.runner_up_actions = runner.data();
    SelectParams params{true, COIL_CONFLICT_HIGHEST_MI};
    params.relevant = relevant;
    select_action(l.ltm, ch.a(), ch.p(), s.data(), nullptr, params, scratch.arena(), &sel);
    return std::make_pair(sel.item, sel.runner_up);
  };
  std::vector<Label> act;
  auto c = choose(~Span(0), &act);
  assert_int_equal(c.first, 0);
  assert_int_equal(c.second, 1);
  assert_int_equal(act[kR], kPos);
  c = choose(AFF, &act);  // bearing not (yet) relevant: items 0 and 2 out
  assert_int_equal(c.first, 1);
  assert_int_equal(c.second, -1);
  assert_int_equal(act[kR], kNeg);
  c = choose(B, &act);  // affiliation not relevant: items 1 and 2 out
  assert_int_equal(c.first, 0);
  assert_int_equal(c.second, -1);
  c = choose(0, &act);  // nothing relevant: no decision, rest
  assert_int_equal(c.first, -1);
  assert_true(act[kR] == kRest && act[kM] == kRest);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ltm_add_copies),
      cmocka_unit_test(test_ltm_merge),
      cmocka_unit_test(test_ltm_no_merge_across_kind_or_span),
      cmocka_unit_test(test_ltm_eviction),
      cmocka_unit_test(test_select_empty),
      cmocka_unit_test(test_select_motivation_first),
      cmocka_unit_test(test_select_highest_mi),
      cmocka_unit_test(test_select_tie_votes),
      cmocka_unit_test(test_select_tie_span_then_older),
      cmocka_unit_test(test_select_most_specific),
      cmocka_unit_test(test_select_narrowest),
      cmocka_unit_test(test_select_expectation_fallback),
      cmocka_unit_test(test_select_expectation_refines),
      cmocka_unit_test(test_select_runner_up),
      cmocka_unit_test(test_select_confidence),
      cmocka_unit_test(test_select_confidence_refined),
      cmocka_unit_test(test_predict),
      cmocka_unit_test(test_select_outside_span_rest),
      cmocka_unit_test(test_select_p_category),
      cmocka_unit_test(test_select_relevant_mask),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
