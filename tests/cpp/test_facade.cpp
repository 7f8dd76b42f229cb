// Tests of the C++ facade (include/coil/coil.hpp) over the shared library.
// Built twice: with exceptions and with -fno-exceptions (COIL_TEST_NO_EXCEPTIONS).
#include <cmath>
#define COIL_EXPERIMENTAL_API  // Config::experimental is tested too
#include <coil/coil.hpp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(COIL_TEST_NO_EXCEPTIONS)
static_assert(COIL_HPP_EXCEPTIONS == 0, "built with -fno-exceptions: the facade must not throw");
#else
static_assert(COIL_HPP_EXCEPTIONS == 1, "built with exceptions: value() throws");
#endif
static_assert(!std::is_copy_constructible_v<coil::Engine>, "Engine is move-only");
static_assert(!std::is_copy_assignable_v<coil::Engine>, "Engine is move-only");
static_assert(std::is_nothrow_move_constructible_v<coil::Engine>, "moves do not throw");
static_assert(std::is_nothrow_move_assignable_v<coil::Engine>, "moves do not throw");
static_assert(static_cast<int>(coil::Outcome::kHeld) == COIL_OUTCOME_HELD, "pinned values");
static_assert(static_cast<int>(coil::StatusCode::kInternal) == COIL_ERR_INTERNAL, "pinned");

#if defined(COIL_STATIC_DEFINE)
static const char* const kLinkage = "libcoil.a";
#else
static const char* const kLinkage = "libcoil.so";
#endif

static int failures = 0;
static const double kPi = std::acos(-1.0);
#define CHECK(cond)                                                          \
  do {                                                                       \
    if (!(cond)) {                                                           \
      std::fprintf(stderr, "%s:%d: CHECK(%s)\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                            \
    }                                                                        \
  } while (0)

static std::vector<coil::ChannelDef> task1_channels() {
  return {
      coil::ActionChannel("rotation", {-1, 0, 1}).rest(0),
      coil::ActionChannel("motion", {-1, 0, 1}).rest(0),
      coil::PerceptionChannel("bearing", {-1, 0, 1, 100}).role(coil::Role::kEvent).initial(100),
  };
}

static coil::Engine make_engine() {
  auto engine = coil::Engine::create(task1_channels());
  CHECK(engine.ok());
  return engine.ok() ? std::move(*engine) : coil::Engine();
}

static void feed_demo(coil::Engine& engine) {
  std::ifstream demo(COIL_TEST_DEMO);
  CHECK(demo.good());
  for (std::string line; std::getline(demo, line);) {
    std::istringstream in(line);
    double t, v[3];
    if (!(in >> t >> v[0] >> v[1] >> v[2])) continue;
    for (uint32_t c = 0; c < 3; ++c) CHECK(engine.push(c, v[c]).ok());
    CHECK(engine.step(t, nullptr).ok());
  }
}

static void test_version() {
  CHECK(coil::version() == coil_version_get());
  CHECK(std::strcmp(coil::version_string(), coil_version_get_string()) == 0);
  CHECK(coil::header_matches_library());
  CHECK(std::strcmp(coil::status_string(COIL_ERR_BAD_VALUE), coil_status_get_string(-6)) == 0);
}

static void test_config_has_the_c_defaults() {
  coil_config c;
  std::memset(&c, 0, sizeof c);
  CHECK(coil_config_init(&c, sizeof c) == COIL_OK);
  coil::Config config;
  CHECK(config.init_status() == COIL_OK);
  CHECK(std::memcmp(&c, &config.raw(), sizeof c) == 0);
  config.stm_capacity(7).no_match_policy(coil::NoMatch::kHold).expectation_fallback(false);
  CHECK(config.raw().stm_capacity == 7);
  CHECK(config.raw().no_match_policy == COIL_NO_MATCH_HOLD);
  CHECK(config.raw().expectation_fallback == 0);
}

static void test_channel_defs() {
  coil_channel_def c;
  CHECK(coil_channel_def_init(&c, sizeof c) == COIL_OK);
  coil::PerceptionChannel p("bearing", {-1, 0, 1, 100});
  p.initial(100).role(coil::Role::kSegment).label_names({"left", "ahead", "right", "none"});
  const coil_channel_def& d = p.raw();
  CHECK(d.struct_size == sizeof(coil_channel_def));
  CHECK(d.kind == COIL_KIND_PERCEPTION);
  CHECK(std::strcmp(d.name, "bearing") == 0);
  CHECK(d.label_count == 4 && d.labels[3] == 100);
  CHECK(d.rest == 100 && d.role == COIL_ROLE_SEGMENT);
  CHECK(d.label_names != nullptr && std::strcmp(d.label_names[2], "right") == 0);
  CHECK(d.weight == c.weight && d.scale == c.scale && d.snap == c.snap);  // C defaults
  coil::ActionChannel a("fire", {0, 1});
  CHECK(a.raw().kind == COIL_KIND_ACTION && a.raw().label_names == nullptr);
  coil::ChannelDef sliced = a.rest(0).weight(2);  // the typed builders slice to ChannelDef
  CHECK(sliced.raw().weight == 2 && sliced.kind() == coil::Kind::kAction);
  // The shared setters return the derived builder, so kind-specific ones
  // chain after them.
  coil::ActionChannel chained = coil::ActionChannel("turn", {-1, 0, 1}).snap(true).rest(0);
  coil::PerceptionChannel seen =
      coil::PerceptionChannel("p", {0, 1}).scale(coil::Scale::kNominal).initial(1);
  CHECK(chained.raw().snap == 1 && chained.raw().rest == 0);
  CHECK(seen.raw().scale == COIL_SCALE_NOMINAL && seen.raw().rest == 1);
}

static void test_experimental_and_clock() {
  coil::Config config;
  config.experimental(COIL_EXPERIMENTAL_KAPPA, 2.0);
  CHECK(config.init_status() == COIL_OK);
  double kappa = 0;
  CHECK(coil_config_get_experimental(&config.raw(), COIL_EXPERIMENTAL_KAPPA, &kappa) == COIL_OK);
  CHECK(kappa == 2.0);
  auto e = coil::Engine::create(task1_channels(), config);
  CHECK(e.ok());
  coil::Config bad;
  bad.experimental(COIL_EXPERIMENTAL_ITEM_PROTOTYPE, 9);  // out of range: reported by create
  auto refused = coil::Engine::create(task1_channels(), bad);
  CHECK(refused.code() == COIL_ERR_INVALID_ARGUMENT);
  CHECK(refused.error().message.find("COIL_EXPERIMENTAL_ITEM_PROTOTYPE") != std::string::npos);
  if (!e.ok()) return;
  CHECK(e->step(5.0, nullptr).ok());
  CHECK(e->step(1.0, nullptr).code() == COIL_ERR_TIMESTAMP);
  CHECK(e->reset_clock().ok());
  CHECK(e->step(1.0, nullptr).ok());
  CHECK(e->stats()->clock_resets == 1);
}

static void test_label_names_and_find_item() {
  auto e = coil::Engine::create({
      coil::ActionChannel("rotation", {-1, 0, 1}).rest(0).label_names({"ccw", "none", "cw"}),
      coil::ActionChannel("motion", {-1, 0, 1}).rest(0),
      coil::PerceptionChannel("bearing", {-1, 0, 1, 100}).initial(100),
  });
  CHECK(e.ok());
  if (!e.ok()) return;
  auto rotation = e->channel(0);
  CHECK(rotation.ok() && rotation->label_names.size() == 3 && rotation->label_names[2] == "cw");
  auto motion = e->channel(1);
  CHECK(motion.ok() && motion->label_names.empty());
  feed_demo(*e);
  auto items = e->items();
  CHECK(items.ok() && !items->empty());
  for (const coil::Item& it : *items) {
    auto found = e->find_item(it.id);
    CHECK(found.ok() && found->id == it.id && found->support == it.support);
  }
  CHECK(e->find_item(COIL_NO_ITEM).error().status() == coil::StatusCode::kNotFound);
}

static void test_create_errors() {
  auto bad = coil::Engine::create({coil::ActionChannel("", {-1, 0, 1}).rest(0),
                                   coil::PerceptionChannel("p", {0, 1}).initial(0)});
  CHECK(!bad.ok());
  CHECK(bad.code() == COIL_ERR_INVALID_ARGUMENT);
  CHECK(bad.error().status() == coil::StatusCode::kInvalidArgument);
  CHECK(!bad.error().message.empty());
  CHECK(std::strcmp(bad.error().name(), coil_status_get_string(COIL_ERR_INVALID_ARGUMENT)) == 0);
#if COIL_HPP_EXCEPTIONS
  bool thrown = false;
  try {
    (void)bad.value();
  } catch (const coil::Exception& e) {
    thrown = e.error().code == COIL_ERR_INVALID_ARGUMENT &&
             std::string(e.what()).find(bad.error().message) != std::string::npos;
  }
  CHECK(thrown);
#endif
  auto none = coil::Engine::create({});
  CHECK(!none.ok() && !none.error().message.empty());
}

static void test_ownership() {
  coil::Engine empty;
  CHECK(!empty && empty.get() == nullptr);
  coil::Engine a = make_engine();
  coil_t* raw = a.get();
  CHECK(raw != nullptr);
  coil::Engine b(std::move(a));
  CHECK(b.get() == raw && a.get() == nullptr);  // NOLINT: moved-from is empty
  a = std::move(b);
  CHECK(a.get() == raw && !b);
  coil_t* released = a.release();
  CHECK(released == raw && !a);
  coil::Engine adopted(released);  // and back: adopts and will destroy
  CHECK(adopted.channel_count() == 3 && adopted.action_count() == 2);
  a = make_engine();  // move-assigning over a live engine destroys the old one
  CHECK(a.get() != nullptr);
}

static void test_channels_and_errors() {
  coil::Engine e = make_engine();
  CHECK(e.channel_count() == 3);
  auto idx = e.find_channel("motion");
  CHECK(idx.ok() && *idx == 1);
  auto missing = e.find_channel("nope");
  CHECK(!missing.ok() && missing.code() == COIL_ERR_UNKNOWN_CHANNEL);
  auto info = e.channel(2);
  CHECK(info.ok() && info->name == "bearing" && info->kind == coil::Kind::kPerception);
  CHECK(info.ok() && info->labels == std::vector<double>({-1, 0, 1, 100}));
  CHECK(e.channel(3).code() == COIL_ERR_UNKNOWN_CHANNEL);
  coil::Status s = e.push(0, 0.5);
  CHECK(s.code() == COIL_ERR_BAD_VALUE);
  CHECK(!s.error().message.empty() && s.error().message == e.last_error());
  CHECK(e.push(9, 0).code() == COIL_ERR_UNKNOWN_CHANNEL);
  CHECK(e.step(1.0, nullptr).ok());
  CHECK(e.step(1.0).code() == COIL_ERR_TIMESTAMP);
  CHECK(e.step(std::nan("")).code() == COIL_ERR_TIMESTAMP);
  CHECK(e.set_mode(static_cast<coil::Mode>(7)).code() == COIL_ERR_INVALID_ARGUMENT);
  CHECK(e.mode().ok() && *e.mode() == coil::Mode::kObserve);
}

static void test_learning_matches_the_c_api() {
  coil::Engine e = make_engine();
  feed_demo(e);
  CHECK(e.set_mode(coil::Mode::kAct).ok());
  CHECK(e.mode().value_or(coil::Mode::kObserve) == coil::Mode::kAct);
  auto policy = e.policy();
  CHECK(policy.ok());
  if (!policy.ok()) return;
  CHECK(policy->perception_count == 1 && policy->action_count == 2);
  CHECK(policy->rows.size() == 4);
  // The same table straight from C.
  double perception[4], actions[8], mi[4];
  int32_t outcome[4];
  uint32_t item[4];
  coil_policy_table t{};
  t.struct_size = sizeof t;
  t.row_capacity = 4;
  t.perception = perception;
  t.actions = actions;
  t.mutual_information = mi;
  t.outcome = outcome;
  t.item_id = item;
  CHECK(coil_policy_get(e.get(), &t) == COIL_OK && t.row_count == 4);
  for (uint32_t r = 0; r < 4 && r < policy->rows.size(); ++r) {
    const coil::PolicyRow& row = policy->rows[r];
    CHECK(row.perception.size() == 1 && row.perception[0] == perception[r]);
    CHECK(row.actions.size() == 2 && row.actions[0] == actions[2 * r]);
    CHECK(row.actions[1] == actions[2 * r + 1]);
    CHECK(static_cast<int32_t>(row.outcome) == outcome[r] && row.item_id == item[r]);
    CHECK(row.mutual_information == mi[r]);
    CHECK(row.runner_up_actions.size() == 2);
    auto d = e.query(row.perception);
    CHECK(d.ok() && d->actions == row.actions && d->item_id == row.item_id);
  }
  CHECK(e.query({0, 0}).code() == COIL_ERR_WRONG_LENGTH);

  uint32_t n = 0;
  CHECK(coil_item_count(e.get(), &n) == COIL_OK);
  auto items = e.items();
  CHECK(items.ok() && items->size() == n);
  for (uint32_t i = 0; items.ok() && i < n; ++i) {
    double means[3];
    coil_item_info info{};
    info.struct_size = sizeof info;
    info.prototype = means;
    info.prototype_capacity = 3;
    CHECK(coil_item_get(e.get(), i, &info) == COIL_OK);
    const coil::Item& it = (*items)[i];
    CHECK(it.id == info.id && static_cast<int32_t>(it.kind) == info.kind);
    CHECK(it.support == info.support && it.a_span == info.a_span && it.p_span == info.p_span);
    CHECK(it.mutual_information == info.mutual_information && it.prototype.size() == 3);
  }
  CHECK(e.item(n).code() == COIL_ERR_OUT_OF_RANGE);
  auto stats = e.stats();
  CHECK(stats.ok() && stats->ticks > 0);

  // An act-mode step, reusing a Decision.
  coil::Decision d;
  CHECK(e.push(2, 0).ok());
  CHECK(e.step(1000.0, &d).ok());
  CHECK(d.outcome != coil::Outcome::kNone && d.actions.size() == 2);
  CHECK(d.actions == policy->rows[1].actions);  // bearing 0 is row 1
}

// Confidence and handing back through the facade: the policy row and the
// step agree on the confidence; under Config::handback_below the step hands
// back.
static void test_confidence_and_handback() {
  auto made = coil::Engine::create(task1_channels(), coil::Config().handback_below(1.0));
  CHECK(made.ok());
  if (!made.ok()) return;
  coil::Engine e = std::move(*made);
  feed_demo(e);
  CHECK(e.set_mode(coil::Mode::kAct).ok());
  auto policy = e.policy();
  CHECK(policy.ok() && policy->rows.size() == 4);
  if (!policy.ok() || policy->rows.size() != 4) return;
  const coil::PolicyRow& ahead = policy->rows[1];  // bearing 0
  CHECK(ahead.outcome == coil::Outcome::kMatched);
  CHECK(ahead.confidence > 0.0 && ahead.confidence < 1.0);
  coil::Decision d;
  CHECK(e.push(2, 0).ok());
  CHECK(e.step(1000.0, &d).ok());
  CHECK(d.outcome == coil::Outcome::kHandedBack);
  CHECK(d.confidence == ahead.confidence && d.actions == ahead.actions);
  CHECK(!d.surprise);  // a first decision has nothing to check
  auto stats = e.stats();
  CHECK(stats.ok() && stats->handbacks == 1 && stats->handback_ticks == 1);
}

// The SVII-A tree through the facade: after the demonstration's first 8 s
// (a few candidates; mtm_min lowered to 2, since the tree waits for mtm_min
// as the MI filter does) every state is decided, those no item matches
// from the tree's leaf.
static void test_tree_decisions() {
  auto made = coil::Engine::create(task1_channels(),
                                   coil::Config().no_match_policy(coil::NoMatch::kTree).mtm_min(2));
  CHECK(made.ok());
  if (!made.ok()) return;
  coil::Engine e = std::move(*made);
  std::ifstream demo(COIL_TEST_DEMO);
  for (std::string line; std::getline(demo, line);) {
    std::istringstream in(line);
    double t, v[3];
    if (!(in >> t >> v[0] >> v[1] >> v[2]) || t > 8.0) continue;
    for (uint32_t c = 0; c < 3; ++c) CHECK(e.push(c, v[c]).ok());
    CHECK(e.step(t, nullptr).ok());
  }
  CHECK(e.set_mode(coil::Mode::kAct).ok());
  int by_tree = 0;
  for (double bearing : {-1.0, 0.0, 1.0, 100.0}) {
    auto q = e.query({bearing});
    CHECK(q.ok());
    if (!q.ok()) continue;
    const coil::Decision& d = *q;
    CHECK(d.outcome == coil::Outcome::kTree || d.outcome == coil::Outcome::kMatched);
    if (d.outcome != coil::Outcome::kTree) continue;
    ++by_tree;
    CHECK(d.tree_leaf >= 1 && d.tree_leaf_agreeing > 0.0 &&
          d.tree_leaf_agreeing <= d.tree_leaf_cases);
    CHECK(d.confidence > 0.0 && d.confidence < 1.0);
  }
  CHECK(by_tree >= 1);
}

static void test_memory_estimate() {
  auto bytes = coil::Engine::memory_estimate(task1_channels());
  CHECK(bytes.ok() && *bytes > 0);
}

static void test_features() {
  auto w = coil::wrap_angle(3 * kPi);
  CHECK(w.ok() && std::fabs(*w - kPi) < 1e-12);
  CHECK(coil::turn(0.0, -0.5, 0.1, 0.1).value_or(0) == 1);
  CHECK(coil::motion(1, 0, 1, 0, 0.01, 0.5).value_or(0) == 1);
  CHECK(!coil::wrap_angle(std::nan("")).ok());
  coil::ViewCone cone;
  cone.half_angle = 1.0;
  cone.ahead_half_angle = 0.1;
  auto b = coil::bearing(0, 0, 0, cone, {10, -5, 10, 0});
  CHECK(b.ok() && b->label == static_cast<double>(COIL_BEARING_AHEAD) && b->target_index == 1);
  auto none = coil::bearing(0, 0, 0, cone, {});
  CHECK(none.ok() && none->label == static_cast<double>(COIL_BEARING_NONE) &&
        none->target_index == -1);
}

// Model files: save -> load gives the same decisions and the same bytes;
// a file the same; bad bytes and other channels refused with the sentence.
static void test_save_and_load() {
  coil::Engine e = make_engine();
  feed_demo(e);
  auto bytes = e.save();
  CHECK(bytes.ok() && !bytes->empty());
  auto loaded = coil::Engine::load(*bytes, task1_channels());
  CHECK(loaded.ok());
  if (!bytes.ok() || !loaded.ok()) return;
  CHECK(loaded->channel_count() == 3 && loaded->action_count() == 2);
  for (double bearing : {-1.0, 0.0, 1.0, 100.0}) {
    auto a = e.query({bearing});
    auto b = loaded->query({bearing});
    CHECK(a.ok() && b.ok());
    if (!a.ok() || !b.ok()) continue;
    CHECK(a->outcome == b->outcome && a->item_id == b->item_id && a->actions == b->actions);
  }
  auto again = loaded->save();
  CHECK(again.ok() && *again == *bytes);
  const std::string path = "facade_model_test.coil";
  CHECK(e.save_file(path).ok());
  auto from_file = coil::Engine::load_file(path);
  CHECK(from_file.ok());
  if (from_file.ok()) {
    auto b = from_file->save();
    CHECK(b.ok() && *b == *bytes);
  }
  std::remove(path.c_str());
  // Refusals.
  std::vector<std::uint8_t> bad(*bytes);
  bad[bad.size() / 2] ^= 0x40;
  auto refused = coil::Engine::load(bad);
  CHECK(refused.code() == COIL_ERR_BAD_MODEL);
  CHECK(refused.error().message.find("coil_load") != std::string::npos);
  CHECK(coil::Engine::load(std::vector<std::uint8_t>()).code() == COIL_ERR_BAD_MODEL);
  std::vector<coil::ChannelDef> other = task1_channels();
  other[0] = coil::ActionChannel("spin", {-1, 0, 1}).rest(0);
  auto schema = coil::Engine::load(*bytes, other);
  CHECK(schema.code() == COIL_ERR_MODEL_SCHEMA);
  auto missing = coil::Engine::load_file("no-such-dir/model.coil");
  CHECK(missing.code() == COIL_ERR_IO);
  CHECK(e.save_file("no-such-dir/model.coil").code() == COIL_ERR_IO);
  CHECK(std::string(e.last_error()).find("coil_save_file") != std::string::npos);
#if !defined(COIL_TEST_NO_EXCEPTIONS)
  bool thrown = false;
  try {
    (void)coil::Engine::load(bad).value();
  } catch (const coil::Exception& x) {
    thrown = x.error().code == COIL_ERR_BAD_MODEL;
  }
  CHECK(thrown);
#endif
}

// Recordings: record while observing into a string, read it back line by
// line, replay it into an engine made from its schema: the same model.
static int32_t append_to(void* user, const void* data, uint64_t size) {
  static_cast<std::string*>(user)->append(static_cast<const char*>(data),
                                          static_cast<std::size_t>(size));
  return 0;
}

static void test_recording() {
  coil::Engine e = make_engine();
  std::string text;
  CHECK(coil::recording_start(e, append_to, &text).ok());
  feed_demo(e);
  CHECK(coil::recording_stop(e).ok());
  CHECK(text.rfind("coil-recording 1\nchannels 3\n", 0) == 0);
  auto reader = coil::RecordingReader::open(text.data(), text.size());
  CHECK(reader.ok());
  if (!reader.ok()) return;
  CHECK(reader->channel_count() == 3);
  std::vector<coil_channel_def> defs = reader->channels();
  CHECK(defs.size() == 3 && std::strcmp(defs[2].name, "bearing") == 0 && defs[2].rest == 100);
  auto first = reader->next();
  CHECK(first.ok() && first->kind == coil::RecordingEntry::kTick && first->values.size() == 3);
  auto fresh = reader->create_engine();
  CHECK(fresh.ok());
  if (!fresh.ok()) return;
  // The first tick by hand, the rest by replay.
  for (uint32_t c = 0; c < 3; ++c) CHECK(fresh->push(c, first->values[c]).ok());
  CHECK(fresh->step(first->timestamp, nullptr).ok());
  CHECK(reader->replay_into(*fresh).ok());
  auto end = reader->next();
  CHECK(end.ok() && end->kind == coil::RecordingEntry::kEnd && end->values.empty());
  auto a = e.save();
  auto b = fresh->save();
  CHECK(a.ok() && b.ok() && *a == *b);
  // Refusals carry the sentence.
  const std::string bad = "coil-recording 9\n";
  auto refused = coil::RecordingReader::open(bad.data(), bad.size());
  CHECK(refused.code() == COIL_ERR_BAD_RECORDING);
  CHECK(refused.error().message.find("line 1: format version 9") != std::string::npos);
  CHECK(coil::RecordingReader::open_file("no-such-dir/x.rec").code() == COIL_ERR_IO);
  CHECK(coil::recording_stop(e).code() == COIL_ERR_INVALID_ARGUMENT);
}

// One model, many actors: coil::Model / coil::Actor decide as the
// learner in act mode; a model with live actors is not destroyed.
static void test_models_and_actors() {
  coil::Engine e = make_engine();
  feed_demo(e);
  CHECK(e.set_mode(coil::Mode::kAct).ok());  // files the last A-event: then the snapshot
  auto model = coil::Model::from(e);
  CHECK(model.ok());
  if (!model.ok()) return;
  CHECK(model->channel_count().ok() && *model->channel_count() == 3);
  auto bearing = model->find_channel("bearing");
  CHECK(bearing.ok() && *bearing == 2);
  auto missing = model->find_channel("nope");
  CHECK(!missing.ok() && missing.code() == COIL_ERR_UNKNOWN_CHANNEL &&
        missing.error().message.find("nope") != std::string::npos);
  CHECK(model->actor_bytes().ok() && *model->actor_bytes() > 0);
  auto bytes = e.save();
  CHECK(bytes.ok());
  auto loaded = coil::Model::load(*bytes);
  CHECK(loaded.ok() && *loaded->item_count() == *model->item_count());
  auto actor = model->actor(0x5EED);
  auto other = loaded->actor(0x5EED);
  CHECK(actor.ok() && other.ok());
  if (!actor.ok() || !other.ok() || !loaded.ok()) return;
  CHECK(*model->actor_count() == 1);
  double t = 1000;
  for (double b : {-1.0, 0.0, 0.0, 1.0, 100.0, -1.0}) {
    auto q = e.query({b});
    auto aq = actor->query({b});
    CHECK(q.ok() && aq.ok() && q->item_id == aq->item_id && q->actions == aq->actions &&
          q->mutual_information == aq->mutual_information);
    CHECK(e.push(2, b).ok() && actor->push(2, b).ok() && other->push(2, b).ok());
    t += 0.1;
    auto d = e.step(t);
    auto a = actor->step(t);
    auto o = other->step(t);
    CHECK(d.ok() && a.ok() && o.ok());
    if (!d.ok() || !a.ok() || !o.ok()) continue;
    CHECK(d->outcome == a->outcome && d->item_id == a->item_id && d->actions == a->actions &&
          d->mutual_information == a->mutual_information);
    CHECK(o->outcome == a->outcome && o->actions == a->actions);
  }
  auto refused = actor->push(0, 1);  // an action channel
  CHECK(!refused.ok() && refused.code() == COIL_ERR_INVALID_ARGUMENT &&
        refused.error().message.find("action channel") != std::string::npos);
  CHECK(coil_model_destroy(model->get()) == COIL_ERR_INVALID_ARGUMENT);  // actor alive
  coil::Actor moved = std::move(*actor);
  CHECK(moved && !*actor);
  moved = coil::Actor();
  CHECK(*model->actor_count() == 0);
}

int main() {
  test_version();
  test_config_has_the_c_defaults();
  test_channel_defs();
  test_create_errors();
  test_ownership();
  test_channels_and_errors();
  test_learning_matches_the_c_api();
  test_memory_estimate();
  test_features();
  test_experimental_and_clock();
  test_label_names_and_find_item();
  test_save_and_load();
  test_recording();
  test_models_and_actors();
  test_confidence_and_handback();
  test_tree_decisions();
  if (failures != 0) {
    std::fprintf(stderr, "%d checks failed\n", failures);
    return 1;
  }
  std::printf("test_facade (%s, %s): all checks passed\n",
              COIL_HPP_EXCEPTIONS ? "exceptions" : "no exceptions", kLinkage);
  return 0;
}
