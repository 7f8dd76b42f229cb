// libFuzzer target: shared models and actors (docs/ACTORS.md).
//
// The input drives a learner on the README's channels plus a nominal
// perception (a no-match policy, a seed, a demonstration of up to 400
// ticks), then a model made from it (and one read back from its saved
// bytes) and a few actors stepping through a sequence of operations:
// pushes to declared, undeclared and action channels with labels,
// off-label values and NaN; steps with increasing, equal, earlier and
// non-finite timestamps; queries with right and wrong counts; clock
// resets; actors made and destroyed; a model destroyed under its actors.
//
// Checked on every call: the status the header promises, a sentence on
// every failure, and that actor 0 (seeded with the learner's seed, given
// every operation the learner in act mode is given) decides exactly as the
// learner.  A broken promise traps.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "coil/coil.h"

namespace {

[[noreturn]] void broken() { __builtin_trap(); }
void expect(bool ok) {
  if (!ok) broken();
}
// The status is `want`, and a failure says something.
void expect_status(coil_status got, coil_status want) {
  expect(got == want);
  if (got != COIL_OK) expect(coil_error_get(nullptr)[0] != '\0');
}

struct Input {
  const uint8_t* data;
  size_t size, at = 0;
  uint8_t byte() { return at < size ? data[at++] : 0; }
  bool more() const { return at < size; }
};

const double kMoves[] = {-1, 0, 1}, kBearings[] = {-1, 0, 1, 100}, kSeen[] = {0, 1, 2};
enum { kChannels = 4, kBearing = 2, kSeenChannel = 3, kMaxActors = 5 };

coil_t* learn(Input& in, uint64_t* seed) {
  static const char* const names[] = {"rotation", "motion", "bearing", "seen"};
  coil_channel_def ch[kChannels];
  for (int i = 0; i < kChannels; i++) {
    coil_channel_def_init(&ch[i], sizeof ch[i]);
    ch[i].name = names[i];
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].labels = i < 2 ? kMoves : i == kBearing ? kBearings : kSeen;
    ch[i].label_count = i < 2 ? 3 : i == kBearing ? 4 : 3;
    ch[i].rest = i == kBearing ? 100 : 0;
    ch[i].scale = i == kSeenChannel ? COIL_SCALE_NOMINAL : COIL_SCALE_ORDINAL;
  }
  coil_config cfg;
  coil_config_init(&cfg, sizeof cfg);
  cfg.no_match_policy = in.byte() % 4;
  cfg.seed = *seed = in.byte();
  coil_t* h = nullptr;
  expect_status(coil_create(&cfg, ch, kChannels, &h), COIL_OK);
  const unsigned ticks = unsigned(in.byte()) * 2u;
  for (unsigned t = 0; t < ticks && in.more(); t++) {
    const uint8_t b = in.byte();
    coil_channel_push(h, 0, kMoves[b % 3]);
    coil_channel_push(h, 1, kMoves[(b / 3) % 3]);
    coil_channel_push(h, kBearing, kBearings[(b / 9) % 4]);
    coil_channel_push(h, kSeenChannel, kSeen[(b / 36) % 3]);
    expect_status(coil_step(h, t / 10.0, nullptr), COIL_OK);
  }
  expect_status(coil_mode_set(h, COIL_MODE_ACT), COIL_OK);
  // An actor starts at the rest labels; so does the learner's act state.
  expect_status(coil_channel_push(h, kBearing, 100), COIL_OK);
  expect_status(coil_channel_push(h, kSeenChannel, 0), COIL_OK);
  return h;
}

bool same(const coil_decision& a, const coil_decision& b) {
  return a.outcome == b.outcome && a.item_id == b.item_id && a.item_kind == b.item_kind &&
         std::memcmp(&a.mutual_information, &b.mutual_information, sizeof(double)) == 0 &&
         a.action_count == b.action_count && a.actions[0] == b.actions[0] &&
         a.actions[1] == b.actions[1];
}

struct Bot {
  coil_actor* actor = nullptr;
  double last_t = 0;
  bool has_t = false;
};

double value_of(uint8_t b) {
  switch (b % 8) {
    case 0:
      return NAN;
    case 1:
      return 0.5;  // off-label
    default:
      return kBearings[b % 4];
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Input in{data, size};
  uint64_t seed = 0;
  coil_t* learner = learn(in, &seed);
  coil_model* model = nullptr;
  expect_status(coil_model_create(learner, &model), COIL_OK);
  uint64_t bytes = 0;
  expect(coil_save(learner, nullptr, 0, &bytes) == COIL_ERR_BUFFER_TOO_SMALL);
  std::vector<unsigned char> saved(bytes);
  expect_status(coil_save(learner, saved.data(), bytes, &bytes), COIL_OK);
  coil_model* loaded = nullptr;
  expect_status(coil_model_load(saved.data(), bytes, nullptr, &loaded), COIL_OK);

  Bot bots[kMaxActors];
  coil_actor_options o;
  coil_actor_options_init(&o, sizeof o);
  o.seed = seed;
  expect_status(coil_actor_create(in.byte() & 1 ? loaded : model, &o, &bots[0].actor), COIL_OK);
  double learner_t = 0;
  bool learner_has_t = false;
  double la[2], aa[2];
  for (unsigned op = 0; op < 2000 && in.more(); op++) {
    const uint8_t code = in.byte(), arg = in.byte();
    const unsigned k = code % kMaxActors;
    Bot& bot = bots[k];
    coil_decision ld{}, ad{};
    ld.struct_size = ad.struct_size = sizeof ad;
    ld.actions = la;
    ad.actions = aa;
    ld.actions_capacity = ad.actions_capacity = 2;
    switch ((code / kMaxActors) % 7) {
      case 0: {  // make or destroy an actor (never actor 0)
        if (k == 0) break;
        if (bot.actor != nullptr) {
          expect_status(coil_actor_destroy(bot.actor), COIL_OK);
          bot = Bot{};
        } else {
          o.seed = arg;
          expect_status(coil_actor_create(arg & 1 ? model : loaded, &o, &bot.actor), COIL_OK);
        }
        break;
      }
      case 1: {  // a push, maybe to a wrong channel
        const uint32_t channel = arg % 6;
        const double v = channel == kSeenChannel ? kSeen[arg % 3] : value_of(arg / 6);
        coil_status want = COIL_OK;
        if (channel >= kChannels)
          want = COIL_ERR_UNKNOWN_CHANNEL;
        else if (channel < 2)
          want = COIL_ERR_INVALID_ARGUMENT;
        else if (std::isnan(v) || v == 0.5)
          want = COIL_ERR_BAD_VALUE;
        if (bot.actor == nullptr) {
          expect_status(coil_actor_channel_push(nullptr, channel, v), COIL_ERR_NULL_ARGUMENT);
          break;
        }
        expect_status(coil_actor_channel_push(bot.actor, channel, v), want);
        if (k == 0 && want == COIL_OK)
          expect_status(coil_channel_push(learner, channel, v), COIL_OK);
        break;
      }
      case 2:
      case 3: {  // a step: forward, equal, earlier or not finite
        if (bot.actor == nullptr) break;
        double t = bot.last_t + 0.1 * (arg % 4);
        if (arg % 16 == 15) t = INFINITY;
        if (arg % 16 == 14) t = bot.last_t - 1;
        const bool ok = std::isfinite(t) && (!bot.has_t || t > bot.last_t);
        expect_status(coil_actor_step(bot.actor, t, &ad), ok ? COIL_OK : COIL_ERR_TIMESTAMP);
        if (!ok) break;
        bot.last_t = t;
        bot.has_t = true;
        if (k != 0) break;
        expect(!learner_has_t || t > learner_t);
        expect_status(coil_step(learner, t, &ld), COIL_OK);
        learner_t = t;
        learner_has_t = true;
        expect(same(ld, ad));
        break;
      }
      case 4: {  // a query, sometimes of the wrong length
        if (bot.actor == nullptr) break;
        const double p[3] = {kBearings[arg % 4], kSeen[(arg / 4) % 3], 0};
        const uint32_t n = arg % 9 == 0 ? 3 : 2;
        expect_status(coil_actor_query(bot.actor, p, n, &ad),
                      n == 2 ? COIL_OK : COIL_ERR_WRONG_LENGTH);
        if (k == 0 && n == 2) {
          expect_status(coil_query(learner, p, 2, &ld), COIL_OK);
          expect(same(ld, ad));
        }
        break;
      }
      case 5:  // a clock reset
        if (bot.actor == nullptr) break;
        expect_status(coil_actor_clock_reset(bot.actor), COIL_OK);
        bot.has_t = false;
        if (k == 0) {
          expect_status(coil_clock_reset(learner), COIL_OK);
          learner_has_t = false;
        }
        break;
      default: {  // a model destroyed under its actors is refused
        coil_model* m = arg & 1 ? model : loaded;
        uint32_t live = 0;
        expect_status(coil_model_get_actor_count(m, &live), COIL_OK);
        if (live > 0) expect_status(coil_model_destroy(m), COIL_ERR_INVALID_ARGUMENT);
        break;
      }
    }
  }
  for (Bot& b : bots) expect_status(coil_actor_destroy(b.actor), COIL_OK);
  uint32_t live = 1;
  expect_status(coil_model_get_actor_count(model, &live), COIL_OK);
  expect(live == 0);
  expect_status(coil_model_destroy(model), COIL_OK);
  expect_status(coil_model_destroy(loaded), COIL_OK);
  expect_status(coil_destroy(learner), COIL_OK);
  return 0;
}
