// Recurrence filtering (DESIGN.md step 4, §V-D): short-term memory and the
// test of a new AP-event's coinciding pairs against every AP-event in it.
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// Task 2 channels.  A-side: 0 rotation, 1 firing.  P-side: 0 bearing
// (ordinal), 1 affiliation (nominal none / friend / enemy).
constexpr unsigned kR = 0, kF = 1, kB = 0, kAff = 1;

// An AP-event as STM sees it: its A- and P-subevent values and the
// coinciding pairs between them (intervals play no part here).
class Ap {
 public:
  explicit Ap(const Channels& ch) : a_(32, ch.a().dims), p_(32, ch.p().dims) {}
  Ap& pair(Span as, const Value& av, Span ps, const Value& pv, bool perception_first = true) {
    std::uint32_t ia = a_.add(as, av, 0, 1);
    std::uint32_t ip = p_.add(ps, pv, 0, 1);
    triples_.push_back(Triple{ia, ip, perception_first});
    return *this;
  }
  const SubeventSet& a() const { return a_.set(); }
  const SubeventSet& p() const { return p_.set(); }
  const std::vector<Triple>& triples() const { return triples_; }

 private:
  Subevents a_, p_;
  std::vector<Triple> triples_;
};

class StmBox {
 public:
  StmBox(const Channels& ch, std::uint32_t capacity, std::uint32_t pair_capacity)
      : ch_(ch),
        mem_(std::size_t(capacity) * pair_capacity * (64 + 8 * (ch.a().dims + ch.p().dims)) + 4096),
        scratch_(Stm::scratch_bytes(32, pair_capacity) + 4096) {
    if (!stm.init(mem_.arena(), capacity, pair_capacity, ch.a().dims, ch.p().dims)) std::abort();
  }
  std::vector<std::uint8_t> recurred(const Ap& x, double t_a = 0.0, double t_p = 0.0) {
    std::vector<std::uint8_t> r(x.triples().size() + 1, 7);
    const RecurrenceParams params{t_a, t_p};
    stm.find_recurrences(ch_.a(), ch_.p(), params, x.a(), x.p(), x.triples().data(),
                         static_cast<std::uint32_t>(x.triples().size()), scratch_.arena(),
                         r.data());
    assert_int_equal(scratch_.arena().used(), 0);  // released
    r.pop_back();
    return r;
  }
  bool push(const Ap& x, std::uint64_t* dropped = nullptr) {
    std::uint64_t d = 0;
    bool evicted = stm.push(x.a(), x.p(), x.triples().data(),
                            static_cast<std::uint32_t>(x.triples().size()), dropped ? dropped : &d);
    return evicted;
  }
  Stm stm;

 private:
  const Channels& ch_;
  Memory mem_;
  Memory scratch_;
};

struct Vals {
  explicit Vals(const Channels& ch)
      : cw(ch.a()), acw(ch.a()), cw_fire(ch.a()), pcw(ch.p()), pahead(ch.p()), enemy(ch.p()) {
    cw.pure(kR, kPos);
    acw.pure(kR, kNeg);
    cw_fire.pure(kR, kPos).pure(kF, 1);
    pcw.pure(kB, kBCw);
    pahead.pure(kB, kBAhead);
    enemy.pure(kAff, 2);
  }
  Value cw, acw, cw_fire, pcw, pahead, enemy;
};

const Span R = bit(kR), F = bit(kF), B = bit(kB), AFF = bit(kAff);

// An empty STM: nothing recurs (and every flag is written).
void test_empty_stm(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 4, 8);
  Ap x(ch);
  x.pair(R, v.cw, B, v.pcw);
  auto r = s.recurred(x);
  assert_int_equal(r.size(), 1);
  assert_int_equal(r[0], 0);
}

// t_a = t_p = 0 (the paper): the same pair recurs; a pair differing on
// either side does not.
void test_match_equal(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 4, 8);
  Ap y(ch);
  y.pair(R, v.cw, B, v.pcw);
  assert_false(s.push(y));
  assert_int_equal(s.stm.size(), 1);
  Ap x(ch);
  x.pair(R, v.cw, B, v.pcw).pair(R, v.cw, B, v.pahead).pair(R, v.acw, B, v.pcw);
  auto r = s.recurred(x);
  assert_int_equal(r[0], 1);
  assert_int_equal(r[1], 0);
  assert_int_equal(r[2], 0);
}

// Spans must be equal: {rotation, firing} with firing at 0 against
// {rotation} is at distance 0 over rotation, yet never matches; likewise
// {bearing, affiliation} against {bearing}.
void test_match_needs_equal_spans(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 4, 8);
  Ap y(ch);
  y.pair(R | F, v.cw, B, v.pcw).pair(R, v.cw, B | AFF, v.pcw);
  s.push(y);
  Ap x(ch);
  x.pair(R, v.cw, B, v.pcw);
  assert_int_equal(s.recurred(x)[0], 0);
  Ap x2(ch);
  x2.pair(R | F, v.cw, B | AFF, v.pcw);
  assert_int_equal(s.recurred(x2)[0], 0);
  Ap x3(ch);
  x3.pair(R | F, v.cw, B, v.pcw).pair(R, v.cw, B | AFF, v.pcw);
  auto r = s.recurred(x3);
  assert_int_equal(r[0], 1);
  assert_int_equal(r[1], 1);
}

// d <= t on each side.  Y: rotation mean 0.75, bearing mean 0.5,
// affiliation (0, 0.75, 0.25).  X: rotation 1, bearing 1, pure friend.
//   d_a = 0.25, d_p(bearing) = 0.5, d_p(affiliation) = (0 + 0.25 + 0.25)/2
//   = 0.25.
void test_match_thresholds(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 4, 8);
  Value ya(ch.a()), yp(ch.p()), yaff(ch.p()), xfriend(ch.p());
  ya.mean(kR, 0.75);
  yp.mean(kB, 0.5);
  yaff.fractions(kAff, {0.0, 0.75, 0.25});
  xfriend.pure(kAff, 1);
  Ap y(ch);
  y.pair(R, ya, B, yp).pair(R, ya, AFF, yaff);
  s.push(y);
  Ap x(ch);
  x.pair(R, v.cw, B, v.pcw).pair(R, v.cw, AFF, xfriend);
  auto r = s.recurred(x, 0.0, 0.0);
  assert_true(r[0] == 0 && r[1] == 0);
  r = s.recurred(x, 0.2, 1.0);  // A-side too far
  assert_true(r[0] == 0 && r[1] == 0);
  r = s.recurred(x, 0.25, 0.4);  // bearing too far, affiliation near enough
  assert_true(r[0] == 0 && r[1] == 1);
  r = s.recurred(x, 0.25, 0.5);  // d <= t: both
  assert_true(r[0] == 1 && r[1] == 1);
  r = s.recurred(x, 0.25, 0.2);
  assert_true(r[0] == 0 && r[1] == 0);
}

// The partners must coincide too: Y holds (cw, ahead) and (acw, cw) -- a
// match for X's cw and for X's bearing cw, but not as one pair -- so X's
// (cw, bearing cw) does not recur until an AP-event with that pair comes.
// X's pairs are tested each on its own: (cw, ahead) recurs, and so does
// (acw, cw); X's flag plays no part in the test.
void test_partners_must_coincide(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 4, 8);
  Ap y(ch);
  y.pair(R, v.cw, B, v.pahead).pair(R, v.acw, B, v.pcw);
  s.push(y);
  Ap x(ch);
  x.pair(R, v.cw, B, v.pcw).pair(R, v.cw, B, v.pahead, false).pair(R, v.acw, B, v.pcw);
  auto r = s.recurred(x);
  assert_int_equal(r[0], 0);
  assert_int_equal(r[1], 1);
  assert_int_equal(r[2], 1);
  Ap y2(ch);
  y2.pair(R, v.cw, B, v.pcw, false);
  s.push(y2);
  r = s.recurred(x);
  assert_int_equal(r[0], 1);
}

// A pair recurs if it recurs with any entry, not only the newest.
void test_matches_any_entry(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 4, 8);
  Ap y1(ch), y2(ch), y3(ch);
  y1.pair(R, v.cw, B, v.pcw);
  y2.pair(R, v.acw, B, v.pahead);
  y3.pair(R | F, v.cw_fire, AFF, v.enemy);
  s.push(y1);
  s.push(y2);
  s.push(y3);
  Ap x(ch);
  x.pair(R, v.cw, B, v.pcw).pair(R, v.acw, B, v.pahead).pair(R | F, v.cw_fire, AFF, v.enemy);
  auto r = s.recurred(x);
  assert_true(r[0] == 1 && r[1] == 1 && r[2] == 1);
}

// STM of capacity 2 drops its oldest entry.
void test_eviction_of_oldest(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 2, 8);
  Ap y1(ch), y2(ch), y3(ch), y4(ch);
  y1.pair(R, v.cw, B, v.pcw);
  y2.pair(R, v.acw, B, v.pcw);
  y3.pair(R, v.cw, B, v.pahead);
  y4.pair(R, v.acw, B, v.pahead);
  assert_false(s.push(y1));
  assert_false(s.push(y2));
  assert_true(s.push(y3));  // y1 goes
  assert_int_equal(s.stm.size(), 2);
  Ap x1(ch), x2(ch), x3(ch);
  x1.pair(R, v.cw, B, v.pcw);
  x2.pair(R, v.acw, B, v.pcw);
  x3.pair(R, v.cw, B, v.pahead);
  assert_int_equal(s.recurred(x1)[0], 0);
  assert_int_equal(s.recurred(x2)[0], 1);
  assert_int_equal(s.recurred(x3)[0], 1);
  assert_true(s.push(y4));  // y2 goes
  assert_int_equal(s.recurred(x2)[0], 0);
  assert_int_equal(s.recurred(x3)[0], 1);
  s.stm.clear();
  assert_int_equal(s.stm.size(), 0);
  assert_int_equal(s.recurred(x3)[0], 0);
}

// An entry keeps at most pair_capacity distinct pairs; the rest are
// counted as dropped and never recur.  The same pair with the other flag
// is the same pair (not stored twice, not dropped).
void test_pair_capacity(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  StmBox s(ch, 4, 2);
  Ap y(ch);
  y.pair(R, v.cw, B, v.pcw)
      .pair(R, v.cw, B, v.pcw, false)
      .pair(R, v.acw, B, v.pcw)
      .pair(R | F, v.cw_fire, B, v.pcw)
      .pair(R, v.acw, B, v.pahead);
  std::uint64_t dropped = 10;
  s.push(y, &dropped);
  assert_int_equal(dropped, 12);
  Ap x(ch);
  x.pair(R, v.cw, B, v.pcw)
      .pair(R, v.acw, B, v.pcw)
      .pair(R | F, v.cw_fire, B, v.pcw)
      .pair(R, v.acw, B, v.pahead);
  auto r = s.recurred(x);
  assert_true(r[0] == 1 && r[1] == 1 && r[2] == 0 && r[3] == 0);
}

// The fast search (values compared only within their span, match lists)
// against the definition, literally: triple (a, p) of X recurs when some
// pair (a', p') kept by an STM entry has span(a') = span(a), span(p') =
// span(p), d_a <= t_a and d_p <= t_p.  Random AP-events over Task 2's
// channels with every span and coarse random values, so that equal values,
// near values and different spans all occur; STM wraps (capacity 3 of 7
// pushed) and no entry drops a pair (pair capacity 32 > 6 pairs).
void test_against_definition(void**) {
  Channels ch(task2_specs());
  std::uint64_t seed = 12345;
  auto next = [&seed](std::uint32_t n) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::uint32_t>((seed >> 33) % n);
  };
  auto random_value = [&](const SideSpace& side, Span& span) {
    span = 1 + next(3);  // {0}, {1} or {0, 1}
    Value v(side);
    for (std::uint32_t k = 0; k < 2; ++k) {
      if (!(span >> k & 1)) continue;
      const ChannelSlot& c = side.slots[k];
      if (c.scale == Scale::ordinal) {
        v.mean(k, next(5) / 4.0);
      } else {
        const double f = next(3) / 2.0;
        std::vector<double> fr(c.dims, 0.0);
        fr[next(c.dims)] += f;
        fr[next(c.dims)] += 1.0 - f;
        v.fractions(k, fr);
      }
    }
    return v;
  };
  struct Pair {
    Span as, ps;
    std::vector<double> a, p;
  };
  for (int round = 0; round < 40; ++round) {
    const double t_a = next(3) / 4.0, t_p = next(3) / 4.0;
    StmBox s(ch, 3, 32);
    std::vector<std::vector<Pair>> pushed;
    std::vector<Pair> xs;
    for (int e = 0; e < 8; ++e) {
      Ap ap(ch);
      std::vector<Pair> pairs;
      const std::uint32_t n = 1 + next(6);
      for (std::uint32_t q = 0; q < n; ++q) {
        Pair pr;
        Value av = random_value(ch.a(), pr.as);
        Value pv = random_value(ch.p(), pr.ps);
        pr.a.assign(av.data(), av.data() + ch.a().dims);
        pr.p.assign(pv.data(), pv.data() + ch.p().dims);
        ap.pair(pr.as, av, pr.ps, pv, next(2) == 0);
        pairs.push_back(pr);
      }
      if (e < 7) {
        s.push(ap);
        pushed.push_back(pairs);
        continue;
      }
      std::vector<std::uint8_t> got = s.recurred(ap, t_a, t_p);
      for (std::size_t t = 0; t < pairs.size(); ++t) {
        bool want = false;
        for (std::size_t y = pushed.size() - 3; y < pushed.size(); ++y)
          for (const Pair& q : pushed[y])
            want = want || (q.as == pairs[t].as && q.ps == pairs[t].ps &&
                            ch.a().distance(q.as, q.a.data(), pairs[t].a.data()) <= t_a &&
                            ch.p().distance(q.ps, q.p.data(), pairs[t].p.data()) <= t_p);
        assert_int_equal(got[t], want ? 1 : 0);
      }
    }
  }
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_empty_stm),
      cmocka_unit_test(test_match_equal),
      cmocka_unit_test(test_match_needs_equal_spans),
      cmocka_unit_test(test_match_thresholds),
      cmocka_unit_test(test_partners_must_coincide),
      cmocka_unit_test(test_matches_any_entry),
      cmocka_unit_test(test_eviction_of_oldest),
      cmocka_unit_test(test_pair_capacity),
      cmocka_unit_test(test_against_definition),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
