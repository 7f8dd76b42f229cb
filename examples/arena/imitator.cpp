#include "imitator.hpp"

#define COIL_EXPERIMENTAL_API
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "coil/coil_experimental.h"

namespace arena {

namespace {

ChannelSpec action(const char* name, std::vector<double> labels, std::vector<std::string> names) {
  ChannelSpec c;
  c.name = name;
  c.kind = COIL_KIND_ACTION;
  c.labels = std::move(labels);
  c.label_names = std::move(names);
  c.rest = 0.0;
  return c;
}

ChannelSpec bearing(int role) {
  ChannelSpec c;
  c.name = "bearing";
  c.kind = COIL_KIND_PERCEPTION;
  c.labels = {-1.0, 0.0, 1.0, 100.0};
  c.label_names = {"item anticlockwise", "item ahead", "item clockwise", "no item visible"};
  c.role = role;
  c.rest = 100.0;
  return c;
}

bool same_actions(const double* a, const double* b, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

}  // namespace

std::vector<ChannelSpec> task1_channels() {
  return {action("rotation", {-1, 0, 1}, {"anticlockwise", "none", "clockwise"}),
          action("motion", {-1, 0, 1}, {"other than forward", "none", "forward"}),
          bearing(COIL_ROLE_EVENT)};
}

std::vector<ChannelSpec> task2_channels() {
  ChannelSpec aff;
  aff.name = "affiliation";
  aff.kind = COIL_KIND_PERCEPTION;
  aff.labels = {0.0, 1.0, 2.0};
  aff.label_names = {"none", "friend", "enemy"};
  aff.role = COIL_ROLE_EVENT;
  aff.rest = 0.0;
  aff.scale = COIL_SCALE_NOMINAL;
  return {action("rotation", {-1, 0, 1}, {"anticlockwise", "none", "clockwise"}),
          action("firing", {0, 1}, {"not firing", "firing"}), bearing(COIL_ROLE_SEGMENT), aff};
}

std::vector<ChannelSpec> task3_channels() {
  ChannelSpec kind;
  kind.name = "kind";
  kind.kind = COIL_KIND_PERCEPTION;
  kind.labels = {kKindNone, kKindVial, kKindFriend, kKindEnemy};
  kind.label_names = {"none", "vial", "friend", "enemy"};
  kind.role = COIL_ROLE_EVENT;
  kind.rest = kKindNone;
  kind.scale = COIL_SCALE_NOMINAL;
  return {action("rotation", {-1, 0, 1}, {"anticlockwise", "none", "clockwise"}),
          action("motion", {-1, 0, 1}, {"other than forward", "none", "forward"}),
          action("firing", {0, 1}, {"not firing", "firing"}), bearing(COIL_ROLE_EVENT), kind};
}

void Learner::check(coil_status s, const char* what) const {
  if (s == COIL_OK) return;
  throw std::runtime_error(std::string(what) + ": " + coil_status_get_string(s) + ": " +
                           coil_error_get(h_));
}

Learner::Learner(const std::vector<ChannelSpec>& channels, const LearnerSettings& settings)
    : specs_(channels) {
  for (ChannelSpec& c : specs_) {
    auto it = settings.channels.find(c.name);
    if (it == settings.channels.end()) continue;
    if (it->second.has_weight) c.weight = it->second.weight;
    if (it->second.has_scale) c.scale = it->second.scale;
  }
  std::vector<coil_channel_def> defs(specs_.size());
  std::vector<std::vector<const char*>> names(specs_.size());
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const ChannelSpec& c = specs_[i];
    coil_channel_def& d = defs[i];
    if (coil_channel_def_init(&d, sizeof d) != COIL_OK) {
      throw std::runtime_error(std::string("coil_channel_def_init: ") + coil_error_get(nullptr));
    }
    d.kind = c.kind;
    d.name = c.name.c_str();
    d.labels = c.labels.data();
    for (const std::string& n : c.label_names) names[i].push_back(n.c_str());
    d.label_names = names[i].empty() ? nullptr : names[i].data();
    d.label_count = static_cast<uint32_t>(c.labels.size());
    d.role = c.role;
    d.rest = c.rest;
    d.scale = c.scale;
    d.snap = 0;
    d.weight = c.weight;
    (c.kind == COIL_KIND_ACTION ? action_idx_ : perception_idx_)
        .push_back(static_cast<uint32_t>(i));
  }
  coil_status s =
      coil_create(&settings.config, defs.data(), static_cast<uint32_t>(defs.size()), &h_);
  if (s != COIL_OK) {
    throw std::runtime_error(std::string("coil_create: ") + coil_status_get_string(s) + ": " +
                             coil_error_get(nullptr));
  }
  actions_buf_.assign(action_idx_.size(), 0.0);
}

Learner::~Learner() {
  coil_destroy(h_);  // stops a recording left running
  if (record_file_ != nullptr) std::fclose(record_file_);
}

namespace {
int32_t write_to_file(void* user, const void* data, uint64_t size) {
  std::FILE* f = static_cast<std::FILE*>(user);
  return std::fwrite(data, 1, static_cast<std::size_t>(size), f) == size ? 0 : 1;
}
}  // namespace

void Learner::record_start(const std::string& path) {
  record_file_ = std::fopen(path.c_str(), "wb");
  if (record_file_ == nullptr) throw std::runtime_error("cannot write " + path);
  record_path_ = path;
  check(coil_recording_start(h_, write_to_file, record_file_), "coil_recording_start");
}

void Learner::record_stop() {
  const coil_status s = coil_recording_stop(h_);
  const bool closed = std::fclose(record_file_) == 0;
  record_file_ = nullptr;
  check(s, "coil_recording_stop");
  if (!closed) throw std::runtime_error("cannot write " + record_path_);
}

void Learner::observe(double t, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    check(coil_channel_push(h_, static_cast<uint32_t>(i), values[i]), "coil_channel_push");
  }
  check(coil_step(h_, t, nullptr), "coil_step");
  policy_loaded_ = false;
  gather_candidates();
}

std::vector<int> Learner::usable_channels() const {
  std::uint64_t mask = 0;
  check(coil_experimental_usable_channels(h_, &mask), "coil_experimental_usable_channels");
  std::vector<int> out;
  for (int i = 0; i < 64; ++i)
    if ((mask >> i) & 1) out.push_back(i);
  return out;
}

void Learner::set_mode(int mode) {
  check(coil_mode_set(h_, mode), "coil_mode_set");
  policy_loaded_ = false;
  gather_candidates();
}

void Learner::gather_candidates() {
  const coil_stats st = stats();
  const std::uint64_t made = st.candidates - candidates_seen_;
  candidates_seen_ = st.candidates;
  if (made == 0) return;
  uint32_t held = 0;
  check(coil_experimental_candidate_count(h_, &held), "coil_experimental_candidate_count");
  const std::uint64_t readable = made < held ? made : held;
  candidates_missed_ += made - readable;
  candidate_labels_.assign(specs_.size(), 0.0);
  for (std::uint64_t k = held - readable; k < held; ++k) {
    coil_experimental_candidate c{};
    c.struct_size = sizeof c;
    c.labels = candidate_labels_.data();
    c.label_capacity = static_cast<uint32_t>(candidate_labels_.size());
    check(coil_experimental_candidate_get(h_, static_cast<uint32_t>(k), &c),
          "coil_experimental_candidate_get");
    SymbolicCandidate sc;
    sc.motivation = c.kind == COIL_ITEM_MOTIVATION;
    for (uint32_t g : perception_idx_) sc.perception.push_back(candidate_labels_[g]);
    for (uint32_t g : action_idx_)
      sc.actions.push_back(std::isnan(candidate_labels_[g]) ? specs_[g].rest
                                                            : candidate_labels_[g]);
    candidates_.push_back(std::move(sc));
  }
}

Choice Learner::act(double t, const std::vector<double>& perception, int* outcome) {
  for (std::size_t i = 0; i < perception.size(); ++i) {
    check(coil_channel_push(h_, perception_idx_[i], perception[i]), "coil_channel_push");
  }
  coil_decision d{};
  d.struct_size = sizeof d;
  d.actions = actions_buf_.data();
  d.actions_capacity = static_cast<uint32_t>(actions_buf_.size());
  check(coil_step(h_, t, &d), "coil_step");
  if (outcome) *outcome = d.outcome;
  Choice c;
  c.decided = true;  // whatever came out is executed, rest labels included
  c.actions.assign(actions_buf_.begin(), actions_buf_.end());
  return c;
}

Choice Learner::act_all(double t, const std::vector<double>& values, int* outcome) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    check(coil_channel_push(h_, static_cast<uint32_t>(i), values[i]), "coil_channel_push");
  }
  coil_decision d{};
  d.struct_size = sizeof d;
  d.actions = actions_buf_.data();
  d.actions_capacity = static_cast<uint32_t>(actions_buf_.size());
  check(coil_step(h_, t, &d), "coil_step");
  policy_loaded_ = false;  // it may have learned
  *outcome = d.outcome;
  Choice c;
  c.decided = true;
  c.actions.assign(actions_buf_.begin(), actions_buf_.end());
  return c;
}

void Learner::load_policy() {
  policy_loaded_ = true;
  // The table's size first: the product of the perception channels' label
  // counts (coil_policy_get refuses more than 2^32 rows).
  std::uint64_t want = 1;
  for (uint32_t i : perception_idx_) {
    want *= specs_[i].labels.size();
    if (want > kMaxPolicyRows) break;
  }
  policy_rows_ok_ = want <= kMaxPolicyRows;
  if (!policy_rows_ok_) {
    rows_ = 0;
    return;
  }
  coil_policy_table t{};
  t.struct_size = sizeof t;
  coil_status s = coil_policy_get(h_, &t);
  if (s != COIL_ERR_BUFFER_TOO_SMALL && s != COIL_OK) check(s, "coil_policy_get");
  rows_ = t.row_count;
  const std::size_t np = perception_idx_.size(), na = action_idx_.size();
  p_perception_.assign(rows_ * np, 0.0);
  p_actions_.assign(rows_ * na, 0.0);
  p_ru_actions_.assign(rows_ * na, 0.0);
  p_mi_.assign(rows_, 0.0);
  p_ru_mi_.assign(rows_, 0.0);
  p_outcome_.assign(rows_, 0);
  p_item_.assign(rows_, COIL_NO_ITEM);
  p_ru_item_.assign(rows_, COIL_NO_ITEM);
  t = coil_policy_table{};
  t.struct_size = sizeof t;
  t.row_capacity = rows_;
  t.perception = p_perception_.data();
  t.actions = p_actions_.data();
  t.outcome = p_outcome_.data();
  t.item_id = p_item_.data();
  t.mutual_information = p_mi_.data();
  t.runner_up_actions = p_ru_actions_.data();
  t.runner_up_item_id = p_ru_item_.data();
  t.runner_up_mutual_information = p_ru_mi_.data();
  check(coil_policy_get(h_, &t), "coil_policy_get");
}

std::size_t Learner::row_of(const std::vector<double>& perception) const {
  // Odometer order: the last perception channel varies fastest.
  std::size_t row = 0;
  for (std::size_t k = 0; k < perception_idx_.size(); ++k) {
    const std::vector<double>& labels = specs_[perception_idx_[k]].labels;
    std::size_t idx = labels.size();
    for (std::size_t j = 0; j < labels.size(); ++j) {
      if (labels[j] == perception[k]) idx = j;
    }
    if (idx == labels.size()) return rows_;  // not a declared label: no row
    row = row * labels.size() + idx;
  }
  return row;
}

StateDecision Learner::decide(const std::vector<double>& perception) {
  if (!policy_loaded_) load_policy();
  coil_decision d{};
  d.struct_size = sizeof d;
  d.actions = actions_buf_.data();
  d.actions_capacity = static_cast<uint32_t>(actions_buf_.size());
  check(coil_query(h_, perception.data(), static_cast<uint32_t>(perception.size()), &d),
        "coil_query");
  StateDecision out;
  // The SVII-A tree's leaf (COIL_NO_MATCH_TREE) is a decision too; hold
  // and random are not (they are not learned).
  out.best.decided = d.outcome == COIL_OUTCOME_MATCHED || d.outcome == COIL_OUTCOME_REPEATED ||
                     d.outcome == COIL_OUTCOME_TREE;
  out.confidence = d.confidence;
  out.best.actions.assign(actions_buf_.begin(), actions_buf_.end());
  const std::size_t np = perception_idx_.size(), na = action_idx_.size();
  if (rows_ == 0) return out;  // no table: too many states
  const std::size_t r = row_of(perception);
  if (r >= rows_) return out;  // an undeclared label
  if (!same_actions(&p_perception_[r * np], perception.data(), np)) {
    throw std::runtime_error(
        "coil_policy_get's rows are not in the odometer order the arena expects");
  }
  if (p_item_[r] != d.item_id || !same_actions(&p_actions_[r * na], actions_buf_.data(), na)) {
    ++inconsistencies_;
  }
  if (out.best.decided && p_ru_item_[r] != COIL_NO_ITEM) {
    double a = p_mi_[r], b = p_ru_mi_[r];
    if (std::fabs(a - b) <= 1e-9 * std::fmax(1.0, std::fabs(a))) {
      out.tie = true;
      out.runner_up.decided = true;
      out.runner_up.actions.assign(p_ru_actions_.begin() + static_cast<long>(r * na),
                                   p_ru_actions_.begin() + static_cast<long>((r + 1) * na));
    }
  }
  return out;
}

std::vector<ItemTrace> Learner::items() const {
  uint32_t n = 0;
  check(coil_item_count(h_, &n), "coil_item_count");
  std::vector<ItemTrace> out(n);
  for (uint32_t i = 0; i < n; ++i) {
    ItemTrace& it = out[i];
    it.prototype.assign(specs_.size(), 0.0);
    it.info.struct_size = sizeof it.info;
    it.info.prototype = it.prototype.data();
    it.info.prototype_capacity = static_cast<uint32_t>(it.prototype.size());
    check(coil_item_get(h_, i, &it.info), "coil_item_get");
    it.info.prototype = nullptr;
  }
  return out;
}

coil_stats Learner::stats() const {
  coil_stats s{};
  s.struct_size = sizeof s;
  check(coil_stats_get(h_, &s), "coil_stats_get");
  return s;
}

std::string Learner::describe(const ItemTrace& item) const {
  const coil_item_info& i = item.info;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%c#%u I=%.4f support=%u r_a=%.3g r_p=%.3g t=%.1f",
                i.kind == COIL_ITEM_MOTIVATION ? 'M' : 'E', i.id, i.mutual_information, i.support,
                i.radius_a, i.radius_p, i.created_at);
  std::string out = buf;
  auto span = [&](uint64_t mask, const char* tag) {
    out += std::string("  ") + tag + "{";
    bool first = true;
    for (std::size_t c = 0; c < specs_.size(); ++c) {
      if (!(mask >> c & 1u)) continue;
      std::snprintf(buf, sizeof buf, "%s%s=%.3g", first ? "" : " ", specs_[c].name.c_str(),
                    item.prototype[c]);
      out += buf;
      first = false;
    }
    out += "}";
  };
  span(i.a_span, "A");
  span(i.p_span, "P");
  return out;
}

void follow(Body& me, const Body& expert, const WorldParams& w, double dt) {
  const double fx = std::cos(expert.heading), fy = std::sin(expert.heading);
  const double rx = fy, ry = -fx;  // the expert's right
  double tx = expert.x - w.follow_back * fx + w.follow_side * rx;
  double ty = expert.y - w.follow_back * fy + w.follow_side * ry;
  clamp_to_cavern(tx, ty, w.bot_radius, w);
  double dx = tx - me.x, dy = ty - me.y;
  double d = std::hypot(dx, dy);
  double step = w.follower_speed * dt;
  if (d > step) {
    dx *= step / d;
    dy *= step / d;
  }
  me.x += dx;
  me.y += dy;
  clamp_to_cavern(me.x, me.y, w.bot_radius, w);
  double turn = wrap(expert.heading - me.heading);
  double max_turn = w.follower_turn * dt;
  if (turn > max_turn) turn = max_turn;
  if (turn < -max_turn) turn = -max_turn;
  me.heading = wrap(me.heading + turn);
}

Command execute(const Choice& c, int task, const WorldParams& w) {
  Command cmd;
  if (c.actions.size() < 2) return cmd;
  // Rotation label 1 is clockwise: a negative (anticlockwise-positive) rate.
  cmd.turn = -c.actions[0] * w.turn_rate;
  if (task == 3) {
    cmd.speed = c.actions[1] * w.run_speed;
    cmd.fire = c.actions.size() >= 3 && c.actions[2] == 1.0;
  } else if (task == 1) {
    cmd.speed = c.actions[1] * w.run_speed;
  } else {
    cmd.fire = c.actions[1] == 1.0;
  }
  return cmd;
}

}  // namespace arena
