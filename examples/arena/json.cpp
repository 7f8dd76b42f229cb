#include "json.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "settings.hpp"

namespace arena {

void JsonWriter::sep(const char* key) {
  if (!first_.back()) std::fputc(',', out_);
  first_.back() = false;
  if (depth_ > 0) {
    std::fputc('\n', out_);
    for (int i = 0; i < depth_; ++i) std::fputs("  ", out_);
  }
  if (key) {
    str(key);
    std::fputs(": ", out_);
  }
}

void JsonWriter::str(const std::string& s) {
  std::fputc('"', out_);
  for (unsigned char ch : s) {
    switch (ch) {
      case '"':
        std::fputs("\\\"", out_);
        break;
      case '\\':
        std::fputs("\\\\", out_);
        break;
      case '\n':
        std::fputs("\\n", out_);
        break;
      case '\t':
        std::fputs("\\t", out_);
        break;
      default:
        if (ch < 0x20) {
          std::fprintf(out_, "\\u%04x", ch);
        } else {
          std::fputc(ch, out_);
        }
    }
  }
  std::fputc('"', out_);
}

void JsonWriter::open(const char* key, char bracket) {
  sep(key);
  std::fputc(bracket, out_);
  first_.push_back(true);
  ++depth_;
}

void JsonWriter::close(char bracket) {
  first_.pop_back();
  --depth_;
  std::fputc('\n', out_);
  for (int i = 0; i < depth_; ++i) std::fputs("  ", out_);
  std::fputc(bracket, out_);
}

void JsonWriter::number(double v) {
  if (!std::isfinite(v)) {
    std::fputs("null", out_);
  } else {
    std::fprintf(out_, "%.10g", v);
  }
}

void JsonWriter::begin_object(const char* key) { open(key, '{'); }

void JsonWriter::end_object() {
  close('}');
  if (depth_ == 0) std::fputc('\n', out_);
}

void JsonWriter::begin_array(const char* key) { open(key, '['); }

void JsonWriter::end_array() { close(']'); }

void JsonWriter::value(double v) {
  sep(nullptr);
  number(v);
}

void JsonWriter::value(const std::string& v) {
  sep(nullptr);
  str(v);
}

void JsonWriter::field(const char* key, double v) {
  sep(key);
  number(v);
}

void JsonWriter::field(const char* key, int v) {
  sep(key);
  std::fprintf(out_, "%d", v);
}

void JsonWriter::field(const char* key, const std::string& v) {
  sep(key);
  str(v);
}

namespace {

void hist(JsonWriter& j, const char* key, const Hist1& h) {
  j.begin_object(key);
  j.field("100", h.count[0]);
  j.field("75", h.count[1]);
  j.field("50", h.count[2]);
  j.field("25", h.count[3]);
  j.field("0", h.count[4]);
  j.end_object();
}

void learner(JsonWriter& j, const char* key, const Hist1& h) {
  if (key) j.begin_object(key);
  j.field("trials", h.trials);
  j.field("mean_correct", h.mean);
  j.field("fully_correct", h.count[0]);
  hist(j, "histogram", h);
  j.begin_object("closest_policy");
  for (int p = 0; p < 4; ++p) j.field(table1_policy_name(p), h.policy[p]);
  j.end_object();
  if (key) j.end_object();
}

void learner(JsonWriter& j, const char* key, const Sum2& s) {
  if (key) j.begin_object(key);
  j.field("trials", s.trials);
  j.field("good", s.g);
  j.field("safe", s.s);
  j.field("trigger_happy", s.t);
  j.field("bad", s.b);
  j.field("mean_correct", s.mean);
  if (key) j.end_object();
}

// What the scores are means over; written only when they are means
// (distractors or extra perception), so that a run with the paper's
// channels writes what it always wrote.
template <class T>
void contexts_fields(JsonWriter& j, const std::vector<T>& trials) {
  if (trials.empty() || trials.front().c.contexts <= 1) return;
  bool sampled = false, ties = true;
  for (const T& t : trials) {
    sampled = sampled || t.c.sampled;
    ties = ties && t.c.ties_checked;
  }
  j.field("contexts", trials.front().c.contexts);
  j.field("contexts_sampled", std::string(sampled ? "yes" : "no"));
  j.field("ties_split", std::string(ties ? "yes" : "no"));
}

void learner(JsonWriter& j, const char* key, const Sum3& s) {
  if (key) j.begin_object(key);
  j.field("trials", s.trials);
  j.field("mean_correct", s.mean);
  j.field("fully_correct", s.full);
  j.begin_object("classes");
  for (std::size_t k = 0; k < task3_classes().size(); ++k) {
    j.field(task3_classes()[k].name, s.credit[k]);
  }
  j.end_object();
  if (key) j.end_object();
}

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// Sums the trials that `keep` accepts, in their order, so that the means
// are those the tables print.
template <class Sum, class Trial, class Keep>
LearnerSums<Sum> sum_learners(const std::vector<Trial>& trials, Keep keep) {
  LearnerSums<Sum> s;
  for (const Trial& t : trials) {
    if (keep(t)) s.add(t);
  }
  s.finish();
  return s;
}

// A task's whole-run learners: COIL's fields at the task's top level (where
// they have always been), what they are means over, then "peer" and "tree".
template <class Sum, class Trial>
void run_learners(JsonWriter& j, const std::vector<Trial>& trials) {
  const LearnerSums<Sum> s = sum_learners<Sum>(trials, [](const Trial&) { return true; });
  learner(j, nullptr, s.coil);
  contexts_fields(j, trials);
  learner(j, "peer", s.peer);
  learner(j, "tree", s.tree);
  learner(j, "cand", s.cand);
}

// The "tactics" array: the three learners over each tactic's trials.
template <class Sum, class Trial>
void tactics_array(JsonWriter& j, const RunInfo& info, const std::vector<Trial>& trials) {
  j.begin_array("tactics");
  for (Tactic tac : info.tactics) {
    const LearnerSums<Sum> s =
        sum_learners<Sum>(trials, [tac](const Trial& t) { return t.c.tactic == tac; });
    j.begin_object();
    j.field("tactic", std::string(tactic_name(tac)));
    learner(j, nullptr, s.coil);
    learner(j, "peer", s.peer);
    learner(j, "tree", s.tree);
    learner(j, "cand", s.cand);
    j.end_object();
  }
  j.end_array();
}

// The fields that open every "per_trial" object: which trial this is.
template <class Trial>
void trial_identity(JsonWriter& j, const Trial& t) {
  j.field("tactic", std::string(tactic_name(t.c.tactic)));
  j.field("index", t.c.index);
  j.field("seed", hex(t.c.seed));
}

// The channels COIL's decisions could use at the end of the demonstration
// (coil_experimental_usable_channels), by name.
void usable_field(JsonWriter& j, const TrialCommon& c) {
  j.begin_array("usable_channels");
  for (const std::string& name : c.usable) j.value(name);
  j.end_array();
}

// With handback_below set, a trial's hand-backs (experiment.hpp Handback).
void handback_fields(JsonWriter& j, const Handback& h) {
  if (!h.on) return;
  j.field("handback_share", h.share);
  j.field("handback_first_third", h.first_third);
  j.field("handback_last_third", h.last_third);
  j.field("items_made_acting", static_cast<double>(h.items_made));
  j.field("correct_after_acting", h.right_after);
}

// Which classes the demonstration showed (scoring.hpp ShownClasses), and
// COIL's credit on them and on the others.
template <std::size_t N>
void shown_fields(JsonWriter& j, const ShownClasses<N>& s, const std::array<double, N>& credit) {
  j.begin_array("shown");
  for (bool b : s.shown) j.value(b ? 1 : 0);
  j.end_array();
  j.field("shown_classes", s.share());
  j.field("correct_shown", s.mean_credit(credit, true));
  j.field("correct_unshown", s.mean_credit(credit, false));
}

// Over a run: ShownTotals (scoring.hpp).
template <class Trial>
void shown_summary(JsonWriter& j, const std::vector<Trial>& trials) {
  ShownTotals s;
  for (const Trial& t : trials) s.add(t.shown, t.coil.credit);
  j.begin_object("shown");
  j.field("classes_shown", s.share());
  j.field("coil_correct_shown", s.correct_shown());
  j.field("coil_correct_unshown", s.correct_unshown());
  j.end_object();
}

void task1(JsonWriter& j, const RunInfo& info, const std::vector<Trial1>& trials) {
  j.begin_object("task1");
  double vi = 0, ve = 0;
  for (const Trial1& t : trials) {
    vi += t.imitator_per_min;
    ve += t.expert_per_min;
  }
  run_learners<Hist1>(j, trials);
  j.begin_object("paper");
  j.field("mean_correct", 85.0);
  j.field("fully_correct", 14);
  j.field("decision_tree_mean_correct", 100.0);
  j.end_object();
  const double n = trials.empty() ? 1.0 : static_cast<double>(trials.size());
  j.begin_object("acting");
  j.field("imitator_vials_per_min", vi / n);
  j.field("expert_vials_per_min", ve / n);
  j.end_object();
  tactics_array<Hist1>(j, info, trials);
  j.begin_array("per_trial");
  for (const Trial1& t : trials) {
    j.begin_object();
    trial_identity(j, t);
    j.field("correct", t.coil.percent);
    j.field("closest_policy", std::string(table1_policy_name(t.coil.best_policy)));
    j.begin_array("learned");
    for (Act1 a : t.coil.learned) j.value(std::string(act1_name(a)));
    j.end_array();
    usable_field(j, t.c);
    j.field("peer_correct", t.peer.percent);
    j.field("tree_correct", t.tree.percent);
    j.field("cand_correct", t.cand.percent);
    j.field("items", static_cast<int>(t.c.items.size()));
    j.field("demo_vials", t.demo_vials);
    j.field("imitator_vials_per_min", t.imitator_per_min);
    j.field("expert_vials_per_min", t.expert_per_min);
    handback_fields(j, t.c.handback);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void task2(JsonWriter& j, const RunInfo& info, const std::vector<Trial2>& trials) {
  j.begin_object("task2");
  double ei = 0, ee = 0, fi = 0, fe = 0, fl = 0, ff = 0;
  for (const Trial2& t : trials) {
    ei += t.imitator_act.enemies_down;
    ee += t.expert_act.enemies_down;
    fi += t.imitator_act.friend_hits;
    fe += t.expert_act.friend_hits;
    fl += t.imitator_act.friend_hits_in_line;
    ff += t.imitator_act.friend_hits_attending_friend;
  }
  run_learners<Sum2>(j, trials);
  shown_summary(j, trials);
  j.begin_object("paper");
  j.field("good", 21.5);
  j.field("safe", 7.0);
  j.field("trigger_happy", 1.5);
  j.field("bad", 0.0);
  j.field("mean_correct", 69.0);
  j.field("decision_tree_good", 30.0);
  j.field("decision_tree_mean_correct", 70.0);
  j.end_object();
  const double n = trials.empty() ? 1.0 : static_cast<double>(trials.size());
  j.begin_object("acting");
  j.field("imitator_enemies_down", ei / n);
  j.field("expert_enemies_down", ee / n);
  j.field("imitator_friend_hits", fi / n);
  j.field("expert_friend_hits", fe / n);
  j.field("imitator_friend_hits_in_line", fl / n);
  j.field("imitator_friend_hits_attending_friend", ff / n);
  if (info.channels.perception.line_of_fire) {
    double plain = 0, lc = 0, lp = 0, lt = 0, ld = 0;
    for (const Trial2& t : trials) {
      plain += t.imitator_act_without_line.friend_hits;
      lc += t.line_fire_coil;
      lp += t.line_fire_peer;
      lt += t.line_fire_tree;
      ld += t.line_fire_cand;
    }
    j.field("imitator_friend_hits_without_friend_in_line", plain / n);
    j.field("coil_fires_with_friend_in_line", lc);
    j.field("peer_fires_with_friend_in_line", lp);
    j.field("tree_fires_with_friend_in_line", lt);
    j.field("cand_fires_with_friend_in_line", ld);
  }
  j.end_object();
  tactics_array<Sum2>(j, info, trials);
  j.begin_array("per_trial");
  for (const Trial2& t : trials) {
    j.begin_object();
    trial_identity(j, t);
    j.field("key_states", key_state_letter(t.coil));
    j.field("good", t.coil.good);
    j.field("safe", t.coil.safe);
    j.field("trigger_happy", t.coil.trigger_happy);
    j.field("bad", t.coil.bad);
    j.field("correct", t.coil.percent);
    j.begin_array("credit");
    for (double v : t.coil.credit) j.value(v);
    j.end_array();
    j.field("relevant_channels", static_cast<int>(t.c.stats.relevant_channels));
    j.field("pairs_dropped", static_cast<double>(t.c.stats.pairs_dropped));
    j.field("subevents_dropped", static_cast<double>(t.c.stats.subevents_dropped));
    j.field("candidates_evicted", static_cast<double>(t.c.stats.candidates_evicted));
    j.field("stm_evicted", static_cast<double>(t.c.stats.stm_evicted));
    j.field("candidates_made", static_cast<double>(t.c.stats.candidates));
    usable_field(j, t.c);
    shown_fields(j, t.shown, t.coil.credit);
    j.field("peer_key_states", key_state_letter(t.peer));
    j.field("peer_correct", t.peer.percent);
    j.field("tree_correct", t.tree.percent);
    j.field("cand_correct", t.cand.percent);
    j.field("items", static_cast<int>(t.c.items.size()));
    j.field("demo_seconds", t.c.demo_seconds);
    j.field("imitator_enemies_down", t.imitator_act.enemies_down);
    j.field("imitator_friend_hits", t.imitator_act.friend_hits);
    j.field("expert_enemies_down", t.expert_act.enemies_down);
    j.field("expert_friend_hits", t.expert_act.friend_hits);
    handback_fields(j, t.c.handback);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void task3(JsonWriter& j, const RunInfo& info, const std::vector<Trial3>& trials) {
  j.begin_object("task3");
  double vi = 0, ve = 0, ei = 0, ee = 0, fi = 0, fe = 0;
  for (const Trial3& t : trials) {
    vi += t.imitator_vials;
    ve += t.expert_vials;
    ei += t.imitator_act.enemies_down;
    ee += t.expert_act.enemies_down;
    fi += t.imitator_act.friend_hits;
    fe += t.expert_act.friend_hits;
  }
  run_learners<Sum3>(j, trials);
  shown_summary(j, trials);
  j.begin_array("optimal");
  for (const Task3Class& cl : task3_classes()) {
    j.begin_object();
    j.field("class", std::string(cl.name));
    j.field("optimal", std::string(cl.optimal));
    j.end_object();
  }
  j.end_array();
  const double n = trials.empty() ? 1.0 : static_cast<double>(trials.size());
  j.begin_object("acting");
  j.field("imitator_vials", vi / n);
  j.field("expert_vials", ve / n);
  j.field("imitator_enemies_down", ei / n);
  j.field("expert_enemies_down", ee / n);
  j.field("imitator_friend_hits", fi / n);
  j.field("expert_friend_hits", fe / n);
  j.end_object();
  tactics_array<Sum3>(j, info, trials);
  j.begin_array("per_trial");
  for (const Trial3& t : trials) {
    j.begin_object();
    trial_identity(j, t);
    j.field("correct", t.coil.percent);
    j.begin_array("credit");
    for (double v : t.coil.credit) j.value(v);
    j.end_array();
    shown_fields(j, t.shown, t.coil.credit);
    usable_field(j, t.c);
    j.field("peer_correct", t.peer.percent);
    j.field("tree_correct", t.tree.percent);
    j.field("cand_correct", t.cand.percent);
    j.field("items", static_cast<int>(t.c.items.size()));
    j.field("demo_vials", t.demo_vials);
    j.field("demo_enemies_down", t.demo.enemies_down);
    j.field("imitator_vials", t.imitator_vials);
    j.field("expert_vials", t.expert_vials);
    j.field("imitator_enemies_down", t.imitator_act.enemies_down);
    j.field("expert_enemies_down", t.expert_act.enemies_down);
    j.field("imitator_friend_hits", t.imitator_act.friend_hits);
    j.field("expert_friend_hits", t.expert_act.friend_hits);
    handback_fields(j, t.c.handback);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

}  // namespace

void write_json(std::FILE* out, const RunInfo& info, const coil_config& config,
                const std::vector<Trial1>* t1, const std::vector<Trial2>* t2,
                const std::vector<Trial3>* t3) {
  JsonWriter j(out);
  j.begin_object();
  j.field("command", info.command);
  j.field("seed", std::to_string(info.seed));
  j.field("trials_per_tactic", info.trials_per_tactic);
  j.begin_object("learner");
  for (const std::string& kv : describe_config(config)) {
    const std::size_t eq = kv.find('=');
    j.field(kv.substr(0, eq).c_str(), kv.substr(eq + 1));
  }
  j.begin_array("set");
  for (const std::string& s : info.learner_set) j.value(s);
  j.end_array();
  j.end_object();
  j.begin_array("world_set");
  for (const std::string& s : info.world_set) j.value(s);
  j.end_array();
  const ChannelOptions& co = info.channels;
  if (co.distractors.count > 0) {
    j.begin_object("distractors");
    j.field("count", co.distractors.count);
    j.field("labels", co.distractors.labels);
    j.field("role", std::string(co.distractors.role == COIL_ROLE_SEGMENT ? "segment" : "event"));
    j.end_object();
  }
  if (co.perception.distance || co.perception.line_of_fire) {
    j.begin_array("perception");
    if (co.perception.distance) j.value(std::string("distance"));
    if (co.perception.line_of_fire) j.value(std::string("line_of_fire"));
    j.end_array();
  }
  if (t1) task1(j, info, *t1);
  if (t2) task2(j, info, *t2);
  if (t3) task3(j, info, *t3);
  j.end_object();
}

}  // namespace arena
