// Episodic memory (recurrence/episode.hpp, the paper's §VII-B): counts of
// distinct coinciding pairs, looked up exactly; a full episode forgets the
// least counted, oldest pair.  Hand-computed cases, then the hash table
// against a literal list that applies the same rules.
#include <algorithm>

#include "recurrence/episode.hpp"
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// Task 2 channels.  A-side: 0 rotation, 1 firing.  P-side: 0 bearing
// (ordinal), 1 affiliation (nominal none / friend / enemy).
constexpr unsigned kR = 0, kF = 1, kB = 0, kAff = 1;
const Span R = bit(kR), F = bit(kF), B = bit(kB), AFF = bit(kAff);

// An AP-event's pairs, as the episode sees them.
class Ap {
 public:
  explicit Ap(const Channels& ch) : a_(64, ch.a().dims), p_(64, ch.p().dims) {}
  Ap& pair(Span as, const Value& av, Span ps, const Value& pv, bool perception_first = true) {
    std::uint32_t ia = a_.add(as, av, 0, 1);
    std::uint32_t ip = p_.add(ps, pv, 0, 1);
    triples_.push_back(Triple{ia, ip, perception_first});
    return *this;
  }
  const SubeventSet& a() const { return a_.set(); }
  const SubeventSet& p() const { return p_.set(); }
  const std::vector<Triple>& triples() const { return triples_; }
  std::uint32_t n() const { return static_cast<std::uint32_t>(triples_.size()); }

 private:
  Subevents a_, p_;
  std::vector<Triple> triples_;
};

class EpisodeBox {
 public:
  EpisodeBox(const Channels& ch, std::uint32_t capacity)
      : mem_(Episode::bytes(capacity, ch.a().dims, ch.p().dims)) {
    if (!ep.init(mem_.arena(), capacity, ch.a().dims, ch.p().dims)) std::abort();
    assert_false(mem_.arena().exhausted());  // bytes() is enough
  }
  std::vector<std::uint8_t> recurred(const Ap& x) const {
    std::vector<std::uint8_t> r(x.n() + 1, 7);
    ep.find_recurrences(x.a(), x.p(), x.triples().data(), x.n(), r.data());
    assert_int_equal(r.back(), 7);  // writes nothing past the triples
    r.pop_back();
    return r;
  }
  std::uint32_t push(const Ap& x) { return ep.push(x.a(), x.p(), x.triples().data(), x.n()); }
  Episode ep;

 private:
  Memory mem_;
};

struct Vals {
  explicit Vals(const Channels& ch)
      : cw(ch.a()),
        acw(ch.a()),
        fire(ch.a()),
        pcw(ch.p()),
        pahead(ch.p()),
        enemy(ch.p()),
        friend_(ch.p()) {
    cw.pure(kR, kPos);
    acw.pure(kR, kNeg);
    fire.pure(kF, 1);
    pcw.pure(kB, kBCw);
    pahead.pure(kB, kBAhead);
    enemy.pure(kAff, 2);
    friend_.pure(kAff, 1);
  }
  Value cw, acw, fire, pcw, pahead, enemy, friend_;
};

// By hand: a pair recurs in the AP-event after the one that first held it
// however far apart they are; one AP-event counts a pair once (the
// perception-first flag is not part of it); the same labels over another
// span are another pair.
void test_counts_by_hand(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  EpisodeBox e(ch, 16);
  Ap x1(ch);
  x1.pair(R, v.cw, B, v.pcw).pair(R, v.cw, B, v.pahead);
  assert_true((e.recurred(x1) == std::vector<std::uint8_t>{0, 0}));
  assert_int_equal(e.push(x1), 0);
  assert_int_equal(e.ep.size(), 2);
  // Many unrelated AP-events later (STM would have forgotten x1).
  for (int k = 0; k < 40; ++k) {
    Ap filler(ch);
    filler.pair(F, v.fire, AFF, v.enemy);
    e.push(filler);
  }
  assert_int_equal(e.ep.size(), 3);
  assert_int_equal(e.ep.count_of(F, v.fire.data(), AFF, v.enemy.data()), 40);
  Ap x2(ch);
  x2.pair(R, v.cw, B, v.pcw, true)
      .pair(R, v.cw, B, v.pcw, false)     // the same pair, other flag
      .pair(R, v.acw, B, v.pcw)           // new
      .pair(R | F, v.cw, B, v.pcw)        // another A-span: new
      .pair(R, v.cw, B | AFF, v.pahead);  // another P-span: new
  assert_true((e.recurred(x2) == std::vector<std::uint8_t>{1, 1, 0, 0, 0}));
  e.push(x2);
  assert_int_equal(e.ep.count_of(R, v.cw.data(), B, v.pcw.data()), 2);  // once for x2
  assert_int_equal(e.ep.count_of(R, v.cw.data(), B, v.pahead.data()), 1);
  assert_int_equal(e.ep.count_of(R, v.acw.data(), B, v.pcw.data()), 1);
  assert_int_equal(e.ep.count_of(R, v.acw.data(), B, v.pahead.data()), 0);
  assert_int_equal(e.ep.size(), 6);
}

// By hand: full, it forgets the pair seen in the fewest AP-events, the one
// last seen longest ago among those, never one the arriving AP-event has
// counted while another is left.
void test_forgets_least_counted_oldest(void**) {
  Channels ch(task2_specs());
  Vals v(ch);
  EpisodeBox e(ch, 3);
  Ap a(ch), b(ch), c(ch), d(ch);
  a.pair(R, v.cw, B, v.pcw);        // will be seen twice
  b.pair(R, v.acw, B, v.pcw);       // once, first
  c.pair(F, v.fire, AFF, v.enemy);  // once, later
  d.pair(F, v.fire, AFF, v.friend_);
  e.push(a);
  e.push(b);
  e.push(a);
  e.push(c);
  assert_int_equal(e.ep.size(), 3);
  assert_int_equal(e.push(d), 1);  // b goes: count 1, seen before c
  assert_int_equal(e.ep.count_of(R, v.acw.data(), B, v.pcw.data()), 0);
  assert_int_equal(e.ep.count_of(R, v.cw.data(), B, v.pcw.data()), 2);
  assert_int_equal(e.ep.count_of(F, v.fire.data(), AFF, v.enemy.data()), 1);
  assert_int_equal(e.ep.count_of(F, v.fire.data(), AFF, v.friend_.data()), 1);
  // An AP-event with as many new pairs as room: every older pair goes, the
  // one seen twice last, and the arriving ones are all kept.
  Ap big(ch);
  big.pair(R, v.acw, B, v.pahead).pair(R, v.acw, AFF, v.enemy).pair(R, v.cw, AFF, v.friend_);
  assert_int_equal(e.push(big), 3);
  assert_int_equal(e.ep.size(), 3);
  assert_int_equal(e.ep.count_of(R, v.acw.data(), B, v.pahead.data()), 1);
  assert_int_equal(e.ep.count_of(R, v.acw.data(), AFF, v.enemy.data()), 1);
  assert_int_equal(e.ep.count_of(R, v.cw.data(), AFF, v.friend_.data()), 1);
  assert_int_equal(e.ep.count_of(R, v.cw.data(), B, v.pcw.data()), 0);
}

// The hash table (probing, backward-shift deletion, the last entry moved
// into a forgotten one's place) against a literal list under the same
// rules: random AP-events over a small alphabet, small capacities so that
// forgetting and collisions are frequent.  After every AP-event, every
// pair of the alphabet has the list's count, and recurrences agree.
void test_against_a_literal_list(void**) {
  Channels ch(task2_specs());
  std::uint64_t seed = 777;
  auto next = [&seed](std::uint32_t n) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::uint32_t>((seed >> 33) % n);
  };
  // The alphabet: A-values and P-values over every span, pure labels.
  std::vector<std::pair<Span, Value>> as, ps;
  for (Label r = 0; r < 3; ++r)
    for (Label f = 0; f < 2; ++f) {
      Value x(ch.a());
      x.pure(kR, r).pure(kF, f);
      as.push_back({R | F, x});
    }
  for (Label r = 0; r < 3; ++r) {
    Value x(ch.a());
    x.pure(kR, r);
    as.push_back({R, x});
  }
  for (Label b = 0; b < 4; ++b)
    for (Label a = 0; a < 3; ++a) {
      Value x(ch.p());
      x.pure(kB, b).pure(kAff, a);
      ps.push_back({B | AFF, x});
    }
  for (Label b = 0; b < 4; ++b) {
    Value x(ch.p());
    x.pure(kB, b);
    ps.push_back({B, x});
  }
  struct Held {
    std::uint32_t a, p, count;
    std::uint64_t seen;  // list order is insertion order: the last tie-break
  };
  for (std::uint32_t capacity : {1u, 2u, 5u, 13u, 64u}) {
    EpisodeBox e(ch, capacity);
    std::vector<Held> list;
    std::uint64_t sequence = 0;
    for (int event = 0; event < 300; ++event) {
      Ap x(ch);
      std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
      const std::uint32_t n = 1 + next(6);
      for (std::uint32_t q = 0; q < n; ++q) {
        const std::uint32_t ia = next(static_cast<std::uint32_t>(as.size()));
        const std::uint32_t ip = next(static_cast<std::uint32_t>(ps.size()));
        x.pair(as[ia].first, as[ia].second, ps[ip].first, ps[ip].second, next(2) == 0);
        pairs.push_back({ia, ip});
      }
      auto find = [&](std::uint32_t ia, std::uint32_t ip) {
        return std::find_if(list.begin(), list.end(),
                            [&](const Held& h) { return h.a == ia && h.p == ip; });
      };
      const std::vector<std::uint8_t> got = e.recurred(x);
      for (std::uint32_t q = 0; q < n; ++q)
        assert_int_equal(got[q], find(pairs[q].first, pairs[q].second) != list.end() ? 1 : 0);
      // The literal rules.
      ++sequence;
      std::uint32_t forgotten = 0;
      for (const auto& pr : pairs) {
        auto it = find(pr.first, pr.second);
        if (it != list.end()) {
          if (it->seen != sequence) {
            ++it->count;
            it->seen = sequence;
          }
          continue;
        }
        if (list.size() == capacity) {
          auto worse = [&](const Held& x1, const Held& y1) {  // x1 goes before y1
            const bool nx = x1.seen == sequence, ny = y1.seen == sequence;
            if (nx != ny) return !nx;
            if (x1.count != y1.count) return x1.count < y1.count;
            return x1.seen < y1.seen;
          };
          list.erase(std::min_element(list.begin(), list.end(), worse));
          ++forgotten;
        }
        list.push_back(Held{pr.first, pr.second, 1, sequence});
      }
      assert_int_equal(e.push(x), forgotten);
      assert_int_equal(e.ep.size(), list.size());
      for (std::uint32_t ia = 0; ia < as.size(); ++ia)
        for (std::uint32_t ip = 0; ip < ps.size(); ++ip) {
          auto it = find(ia, ip);
          const std::uint32_t want = it == list.end() ? 0 : it->count;
          assert_int_equal(
              e.ep.count_of(as[ia].first, as[ia].second.data(), ps[ip].first, ps[ip].second.data()),
              want);
        }
    }
  }
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_counts_by_hand),
      cmocka_unit_test(test_forgets_least_counted_oldest),
      cmocka_unit_test(test_against_a_literal_list),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
