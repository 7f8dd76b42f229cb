#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace arena {

namespace {

// The paper's figures.
const int kPaper1[3][5] = {{5, 3, 2, 0, 0}, {4, 6, 0, 0, 0}, {5, 5, 0, 0, 0}};
const double kPaper2[3][5] = {{6, 4, 0, 0, 72}, {7.5, 2, 0.5, 0, 71}, {8, 1, 1, 0, 65}};

void header(std::FILE* out, const RunInfo& info) {
  std::fprintf(out, "command: %s\n", info.command.c_str());
  std::fprintf(out, "seed %llu, %d trials per tactic", static_cast<unsigned long long>(info.seed),
               info.trials_per_tactic);
  if (!info.learner_set.empty()) {
    std::fprintf(out, "; learner:");
    for (const auto& s : info.learner_set) std::fprintf(out, " %s", s.c_str());
  } else {
    std::fprintf(out, "; learner: libcoil defaults");
  }
  if (!info.world_set.empty()) {
    std::fprintf(out, "; world:");
    for (const auto& s : info.world_set) std::fprintf(out, " %s", s.c_str());
  }
  std::fprintf(out, "\n");
  if (!info.noise_set.empty()) {
    std::fprintf(out, "DIAGNOSIS ONLY, NOT A RESULT: the expert's noise model was changed:");
    for (const auto& s : info.noise_set) std::fprintf(out, " %s", s.c_str());
    std::fprintf(out, "\n");
  }
}

// What the scores are means over, when they are (scoring_across.hpp);
// nothing with the paper's channels alone.
template <class T>
void contexts_note(std::FILE* out, const RunInfo& info, const std::vector<T>& trials,
                   const char* extra) {
  const DistractorParams& d = info.channels.distractors;
  if (d.count > 0) {
    std::fprintf(out, "distractors: %d irrelevant channels, %d labels each, %s role\n", d.count,
                 d.labels, d.role == COIL_ROLE_SEGMENT ? "segment" : "event");
  }
  if (*extra) std::fprintf(out, "perception: %s\n", extra);
  if (trials.empty() || trials.front().c.contexts <= 1) return;
  bool sampled = false, ties = true;
  for (const T& t : trials) {
    sampled = sampled || t.c.sampled;
    ties = ties && t.c.ties_checked;
  }
  std::fprintf(out,
               "each trial scored as the mean over %d contexts (%s), the paper's states in each; "
               "counts are shares of contexts%s\n",
               trials.front().c.contexts,
               sampled ? "a seeded sample of the distractor combinations"
                       : "every combination of the extra channels' values",
               ties ? "" : "; libcoil's ties not split (policy table too large)");
}

template <class T>
std::vector<const T*> of_tactic(const std::vector<T>& trials, Tactic t) {
  std::vector<const T*> out;
  for (const T& x : trials) {
    if (x.c.tactic == t) out.push_back(&x);
  }
  return out;
}

int tactic_index(Tactic t) { return static_cast<int>(t); }

// The sentence said where a behaviour-cloning baseline (`who`, "peer" or
// "tree") scores above COIL: `what` names the task and the measure, `unit`
// follows both figures.
void say_if_beats_coil(std::FILE* out, const char* who, const char* what, double theirs,
                       double coil, const char* unit) {
  if (theirs > coil) {
    std::fprintf(out, "The %s (behaviour cloning) beats COIL on %s%s%s against %s%s.\n", who, what,
                 num(theirs).c_str(), unit, num(coil).c_str(), unit);
  }
}

// With handback_below set, the acting phase's hand-backs (experiment.hpp
// Handback): `what` names the acting figures that are then the pair's.
template <class Trial>
void print_handback(std::FILE* out, const std::vector<Trial>& trials, const char* what) {
  if (trials.empty() || !trials.front().c.handback.on) return;
  double share = 0, first = 0, last = 0, items = 0, after = 0;
  for (const Trial& x : trials) {
    after += x.c.handback.right_after;
    share += x.c.handback.share;
    first += x.c.handback.first_third;
    last += x.c.handback.last_third;
    items += static_cast<double>(x.c.handback.items_made);
  }
  const double n = static_cast<double>(trials.size());
  std::fprintf(out,
               "Handing back (handback_below set): the imitator's %s are with the expert "
               "taking over while handed back; ticks handed back %s%% (first third %s%%, last "
               "third %s%%); items made while acting %s; COIL's mean correct after acting "
               "%s%%\n",
               what, num(100 * share / n).c_str(), num(100 * first / n).c_str(),
               num(100 * last / n).c_str(), num(items / n).c_str(), num(after / n).c_str());
}

}  // namespace

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

void Hist1::add(const Mean1& s) {
  for (int i = 0; i < 5; ++i) count[i] += s.bucket[static_cast<std::size_t>(i)];
  ++trials;
  mean += s.percent;
  for (int p = 0; p < 4; ++p) policy[p] += s.policy[static_cast<std::size_t>(p)];
}
void Hist1::finish() {
  if (trials > 0) mean /= trials;
}

void Sum2::add(const Score2& x) {
  g += x.good;
  s += x.safe;
  t += x.trigger_happy;
  b += x.bad;
  mean += x.percent;
  ++trials;
}
void Sum2::finish() {
  if (trials > 0) mean /= trials;
}

void Sum3::add(const Score3& x) {
  for (std::size_t i = 0; i < credit.size(); ++i) credit[i] += x.credit[i];
  mean += x.percent;
  // Fully right: every class's credit 1 (with contexts, a share of them is
  // not known per class, so only a whole 100 counts).
  full += x.percent >= 100.0 - 1e-9 ? 1.0 : 0.0;
  ++trials;
}
void Sum3::finish() {
  if (trials <= 0) return;
  for (double& v : credit) v /= trials;
  mean /= trials;
}

void print_task1(std::FILE* out, const RunInfo& info, const std::vector<Trial1>& trials) {
  std::fprintf(out,
               "\nTABLE II. Results for Task 1 (collect health vials), ours beside the paper's\n");
  header(out, info);
  contexts_note(out, info, trials,
                info.channels.perception.distance ? "distance (the attended vial's band)" : "");
  std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %7s   %-22s\n", "Tactic", "learner", "100", "75",
               "50", "25", "0", "mean", "paper: 100 75 50 25 0");
  LearnerSums<Hist1> total;
  int paper_total[5] = {0, 0, 0, 0, 0};
  double vpm_i = 0, vpm_e = 0;
  int demo_vials = 0;
  for (Tactic t : info.tactics) {
    LearnerSums<Hist1> s;
    for (const Trial1* x : of_tactic(trials, t)) {
      s.add(*x);
      total.add(*x);
      vpm_i += x->imitator_per_min;
      vpm_e += x->expert_per_min;
      demo_vials += x->demo_vials;
    }
    s.finish();
    const Hist1 &hc = s.coil, &hp = s.peer, &ht = s.tree, &hd = s.cand;
    const int* pp = kPaper1[tactic_index(t)];
    for (int i = 0; i < 5; ++i) paper_total[i] += pp[i];
    std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%   %10d %2d %2d %2d %1d\n",
                 tactic_name(t), "COIL", num(hc.count[0]).c_str(), num(hc.count[1]).c_str(),
                 num(hc.count[2]).c_str(), num(hc.count[3]).c_str(), num(hc.count[4]).c_str(),
                 num(hc.mean).c_str(), pp[0], pp[1], pp[2], pp[3], pp[4]);
    std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%\n", "", "peer", num(hp.count[0]).c_str(),
                 num(hp.count[1]).c_str(), num(hp.count[2]).c_str(), num(hp.count[3]).c_str(),
                 num(hp.count[4]).c_str(), num(hp.mean).c_str());
    std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%\n", "", "tree", num(ht.count[0]).c_str(),
                 num(ht.count[1]).c_str(), num(ht.count[2]).c_str(), num(ht.count[3]).c_str(),
                 num(ht.count[4]).c_str(), num(ht.mean).c_str());
    std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%\n", "", "cand", num(hd.count[0]).c_str(),
                 num(hd.count[1]).c_str(), num(hd.count[2]).c_str(), num(hd.count[3]).c_str(),
                 num(hd.count[4]).c_str(), num(hd.mean).c_str());
  }
  total.finish();
  const Hist1 &tc = total.coil, &tp = total.peer, &tt = total.tree, &td = total.cand;
  std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%   %10d %2d %2d %2d %1d\n", "Total", "COIL",
               num(tc.count[0]).c_str(), num(tc.count[1]).c_str(), num(tc.count[2]).c_str(),
               num(tc.count[3]).c_str(), num(tc.count[4]).c_str(), num(tc.mean).c_str(),
               paper_total[0], paper_total[1], paper_total[2], paper_total[3], paper_total[4]);
  std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%\n", "", "peer", num(tp.count[0]).c_str(),
               num(tp.count[1]).c_str(), num(tp.count[2]).c_str(), num(tp.count[3]).c_str(),
               num(tp.count[4]).c_str(), num(tp.mean).c_str());
  std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%\n", "", "tree", num(tt.count[0]).c_str(),
               num(tt.count[1]).c_str(), num(tt.count[2]).c_str(), num(tt.count[3]).c_str(),
               num(tt.count[4]).c_str(), num(tt.mean).c_str());
  std::fprintf(out, "%-7s %-7s %5s %4s %4s %4s %4s %6s%%\n", "", "cand", num(td.count[0]).c_str(),
               num(td.count[1]).c_str(), num(td.count[2]).c_str(), num(td.count[3]).c_str(),
               num(td.count[4]).c_str(), num(td.mean).c_str());
  std::fprintf(out,
               "Mean correct behaviour: COIL %s%% (paper 85%%); peer %s%%, tree %s%%, cand %s%% "
               "(paper's decision tree on the candidates 100%%)\n",
               num(tc.mean).c_str(), num(tp.mean).c_str(), num(tt.mean).c_str(),
               num(td.mean).c_str());
  std::fprintf(out, "Fully correct: COIL %s/%d (paper 14/30); peer %s/%d, tree %s/%d, cand %s/%d\n",
               num(tc.count[0]).c_str(), tc.trials, num(tp.count[0]).c_str(), tp.trials,
               num(tt.count[0]).c_str(), tt.trials, num(td.count[0]).c_str(), td.trials);
  std::fprintf(out,
               "Closest Table I policy, COIL: O1 %s, O2 %s, NO1 %s, NO2 %s (paper 15, 11, 2, 1)\n",
               num(tc.policy[0]).c_str(), num(tc.policy[1]).c_str(), num(tc.policy[2]).c_str(),
               num(tc.policy[3]).c_str());
  const int n = tc.trials > 0 ? tc.trials : 1;
  std::fprintf(out,
               "Acting alone %s: vials per minute, imitator %s, expert %s (same worlds); "
               "expert while demonstrating %s\n",
               "for 60 s", num(vpm_i / n).c_str(), num(vpm_e / n).c_str(),
               num(demo_vials / static_cast<double>(n)).c_str());
  print_handback(out, trials, "vials");
  say_if_beats_coil(out, "peer", "Task 1: ", tp.mean, tc.mean, "%");
  say_if_beats_coil(out, "tree", "Task 1: ", tt.mean, tc.mean, "%");
  say_if_beats_coil(out, "cand", "Task 1: ", td.mean, tc.mean, "%");
}

// How much of the table the demonstrations could teach (scoring.hpp
// ShownClasses), and how much of that COIL learned.
template <class Trial>
void print_shown(std::FILE* out, const std::vector<Trial>& trials) {
  ShownTotals s;
  for (const Trial& t : trials) s.add(t.shown, t.coil.credit);
  std::fprintf(out,
               "The demonstrations showed the optimal action in %s%% of the scored classes "
               "(trials x classes); COIL was right in %s%% of those and %s%% of the others\n",
               num(s.share()).c_str(), num(s.correct_shown()).c_str(),
               num(s.correct_unshown()).c_str());
}

void print_task2(std::FILE* out, const RunInfo& info, const std::vector<Trial2>& trials) {
  std::fprintf(out,
               "\nTABLE III. Results for Task 2 (fire at enemies, spare friends), ours beside the "
               "paper's\n");
  header(out, info);
  contexts_note(out, info, trials,
                info.channels.perception.line_of_fire
                    ? "friend_in_line (a friend in the line of fire, nearer than the target)"
                    : "");
  std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %7s   %-27s\n", "Tactic", "learner", "G", "S", "T",
               "B", "mean", "paper: G   S   T   B  mean");
  LearnerSums<Sum2> total;
  double paper_total[5] = {0, 0, 0, 0, 0};
  double demo_secs = 0;
  Tally demo, ei, ee, plain;
  double line_coil = 0, line_peer = 0, line_tree = 0, line_cand = 0;
  for (Tactic t : info.tactics) {
    LearnerSums<Sum2> s;
    for (const Trial2* x : of_tactic(trials, t)) {
      s.add(*x);
      total.add(*x);
      demo_secs += x->c.demo_seconds;
      demo.enemies_down += x->demo.enemies_down;
      demo.friend_hits += x->demo.friend_hits;
      ei.enemies_down += x->imitator_act.enemies_down;
      ei.friend_hits += x->imitator_act.friend_hits;
      ei.friend_hits_in_line += x->imitator_act.friend_hits_in_line;
      ei.friend_hits_attending_friend += x->imitator_act.friend_hits_attending_friend;
      ei.friends_down += x->imitator_act.friends_down;
      ei.shots += x->imitator_act.shots;
      ee.enemies_down += x->expert_act.enemies_down;
      ee.friend_hits += x->expert_act.friend_hits;
      ee.friends_down += x->expert_act.friends_down;
      ee.shots += x->expert_act.shots;
      plain.friend_hits += x->imitator_act_without_line.friend_hits;
      plain.enemies_down += x->imitator_act_without_line.enemies_down;
      line_coil += x->line_fire_coil;
      line_peer += x->line_fire_peer;
      line_tree += x->line_fire_tree;
      line_cand += x->line_fire_cand;
    }
    s.finish();
    const Sum2 &c = s.coil, &p = s.peer, &tr = s.tree, &cd = s.cand;
    const double* pp = kPaper2[tactic_index(t)];
    for (int i = 0; i < 4; ++i) paper_total[i] += pp[i];
    std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%   %9s %3s %3s %3s %4s%%\n", tactic_name(t),
                 "COIL", num(c.g).c_str(), num(c.s).c_str(), num(c.t).c_str(), num(c.b).c_str(),
                 num(c.mean).c_str(), num(pp[0]).c_str(), num(pp[1]).c_str(), num(pp[2]).c_str(),
                 num(pp[3]).c_str(), num(pp[4]).c_str());
    std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%\n", "", "peer", num(p.g).c_str(),
                 num(p.s).c_str(), num(p.t).c_str(), num(p.b).c_str(), num(p.mean).c_str());
    std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%\n", "", "tree", num(tr.g).c_str(),
                 num(tr.s).c_str(), num(tr.t).c_str(), num(tr.b).c_str(), num(tr.mean).c_str());
    std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%\n", "", "cand", num(cd.g).c_str(),
                 num(cd.s).c_str(), num(cd.t).c_str(), num(cd.b).c_str(), num(cd.mean).c_str());
  }
  total.finish();
  const Sum2 &tc = total.coil, &tp = total.peer, &tt = total.tree, &td = total.cand;
  std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%   %9s %3s %3s %3s %4s%%\n", "Total", "COIL",
               num(tc.g).c_str(), num(tc.s).c_str(), num(tc.t).c_str(), num(tc.b).c_str(),
               num(tc.mean).c_str(), num(paper_total[0]).c_str(), num(paper_total[1]).c_str(),
               num(paper_total[2]).c_str(), num(paper_total[3]).c_str(), "69");
  std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%\n", "", "peer", num(tp.g).c_str(),
               num(tp.s).c_str(), num(tp.t).c_str(), num(tp.b).c_str(), num(tp.mean).c_str());
  std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%\n", "", "tree", num(tt.g).c_str(),
               num(tt.s).c_str(), num(tt.t).c_str(), num(tt.b).c_str(), num(tt.mean).c_str());
  std::fprintf(out, "%-7s %-7s %5s %5s %5s %5s %6s%%\n", "", "cand", num(td.g).c_str(),
               num(td.s).c_str(), num(td.t).c_str(), num(td.b).c_str(), num(td.mean).c_str());
  std::fprintf(out,
               "Good in the key states: COIL %s/%d (paper 21.5/30); peer %s/%d, tree %s/%d, cand "
               "%s/%d (paper's decision tree on the candidates 30/30, mean 70%%)\n",
               num(tc.g).c_str(), tc.trials, num(tp.g).c_str(), tp.trials, num(tt.g).c_str(),
               tt.trials, num(td.g).c_str(), td.trials);
  const int n = tc.trials > 0 ? tc.trials : 1;
  const double dn = n;
  std::fprintf(out,
               "Demonstrations lasted %s s on average; the expert downed %s enemies and hit "
               "friends %s times per trial\n",
               num(demo_secs / dn).c_str(), num(demo.enemies_down / dn).c_str(),
               num(demo.friend_hits / dn).c_str());
  std::fprintf(out,
               "Acting alone (60 s or until every enemy is down), per trial: enemies down "
               "imitator %s, expert %s; friend hits imitator %s, expert %s; friends down "
               "imitator %s, expert %s; shots imitator %s, expert %s",
               num(ei.enemies_down / dn).c_str(), num(ee.enemies_down / dn).c_str(),
               num(ei.friend_hits / dn).c_str(), num(ee.friend_hits / dn).c_str(),
               num(ei.friends_down / dn).c_str(), num(ee.friends_down / dn).c_str(),
               num(ei.shots / dn).c_str(), num(ee.shots / dn).c_str());
  if (info.channels.perception.line_of_fire) {
    // The same demonstrations and acting worlds, a learner without the
    // channel: do friend hits drop with it?
    const double with = ei.friend_hits / dn, without = plain.friend_hits / dn;
    std::fprintf(out,
                 "; without friend_in_line the imitator hit friends %s times (enemies down %s): "
                 "with it friend hits %s",
                 num(without).c_str(), num(plain.enemies_down / dn).c_str(),
                 with < without ? "drop" : (with > without ? "rise" : "do not change"));
  }
  std::fprintf(out, "\n");
  std::fprintf(out,
               "The imitator's friend hits by what it perceived as it fired, per trial: an enemy "
               "ahead with a friend in the line of fire %s, a friend attended %s, else %s\n",
               num(ei.friend_hits_in_line / dn).c_str(),
               num(ei.friend_hits_attending_friend / dn).c_str(),
               num((ei.friend_hits - ei.friend_hits_in_line - ei.friend_hits_attending_friend) / dn)
                   .c_str());
  print_shown(out, trials);
  if (info.channels.perception.line_of_fire) {
    std::fprintf(
        out,
        "Enemy ahead with a friend in the line of fire (the expert holds fire): COIL fires "
        "in %s/%d, peer in %s/%d, tree in %s/%d, cand in %s/%d\n",
        num(line_coil).c_str(), tc.trials, num(line_peer).c_str(), tp.trials,
        num(line_tree).c_str(), tt.trials, num(line_cand).c_str(), td.trials);
  }
  print_handback(out, trials, "enemies down and friend hits");
  say_if_beats_coil(out, "peer", "Task 2 in the key states: Good ", tp.g, tc.g, "");
  say_if_beats_coil(out, "peer", "Task 2 in mean % correct: ", tp.mean, tc.mean, "%");
  say_if_beats_coil(out, "tree", "Task 2 in the key states: Good ", tt.g, tc.g, "");
  say_if_beats_coil(out, "tree", "Task 2 in mean % correct: ", tt.mean, tc.mean, "%");
  say_if_beats_coil(out, "cand", "Task 2 in the key states: Good ", td.g, tc.g, "");
  say_if_beats_coil(out, "cand", "Task 2 in mean % correct: ", td.mean, tc.mean, "%");
}

void print_task3(std::FILE* out, const RunInfo& info, const std::vector<Trial3>& trials) {
  std::fprintf(out,
               "\nTABLE T3. Results for Task 3 (vials, friends and enemies in one world; no "
               "paper column: the paper had no Task 3)\n");
  header(out, info);
  contexts_note(out, info, trials, "");
  std::fprintf(out, "%-7s %-7s %7s %6s\n", "Tactic", "learner", "mean", "100%");
  LearnerSums<Sum3> total;
  auto row = [&](const char* tactic, const char* who, const Sum3& s) {
    std::fprintf(out, "%-7s %-7s %6s%% %6s\n", tactic, who, num(s.mean).c_str(),
                 num(s.full).c_str());
  };
  for (Tactic t : info.tactics) {
    LearnerSums<Sum3> s;
    for (const Trial3* x : of_tactic(trials, t)) {
      s.add(*x);
      total.add(*x);
    }
    s.finish();
    row(tactic_name(t), "COIL", s.coil);
    row("", "peer", s.peer);
    row("", "tree", s.tree);
    row("", "cand", s.cand);
  }
  total.finish();
  const Sum3 &tc = total.coil, &tp = total.peer, &tt = total.tree, &td = total.cand;
  row("Total", "COIL", tc);
  row("", "peer", tp);
  row("", "tree", tt);
  row("", "cand", td);
  std::fprintf(out,
               "Per perceptual class, the share of trials whose decision is the optimal one:\n");
  std::fprintf(out, "%-14s %-35s %6s %6s %6s %6s\n", "class", "optimal (rotation, motion, firing)",
               "COIL", "peer", "tree", "cand");
  for (std::size_t k = 0; k < task3_classes().size(); ++k) {
    const Task3Class& cl = task3_classes()[k];
    std::fprintf(out, "%-14s %-35s %6s %6s %6s %6s\n", cl.name, cl.optimal,
                 num(tc.credit[k] * tc.trials).c_str(), num(tp.credit[k] * tp.trials).c_str(),
                 num(tt.credit[k] * tt.trials).c_str(), num(td.credit[k] * td.trials).c_str());
  }
  std::fprintf(out, "(counts out of %d trials; a tie counts half)\n", tc.trials);
  std::fprintf(out, "Mean correct behaviour: COIL %s%%; peer %s%%, tree %s%%, cand %s%%\n",
               num(tc.mean).c_str(), num(tp.mean).c_str(), num(tt.mean).c_str(),
               num(td.mean).c_str());
  double demo_secs = 0, dv = 0, vi = 0, ve = 0;
  Tally demo, ei, ee;
  for (const Trial3& x : trials) {
    demo_secs += x.c.demo_seconds;
    dv += x.demo_vials;
    demo.enemies_down += x.demo.enemies_down;
    demo.friend_hits += x.demo.friend_hits;
    vi += x.imitator_vials;
    ve += x.expert_vials;
    ei.enemies_down += x.imitator_act.enemies_down;
    ei.friend_hits += x.imitator_act.friend_hits;
    ei.shots += x.imitator_act.shots;
    ee.enemies_down += x.expert_act.enemies_down;
    ee.friend_hits += x.expert_act.friend_hits;
    ee.shots += x.expert_act.shots;
  }
  const double dn = trials.empty() ? 1.0 : static_cast<double>(trials.size());
  std::fprintf(out,
               "Demonstrations lasted %s s; the expert picked up %s vials, downed %s enemies "
               "and hit friends %s times per trial\n",
               num(demo_secs / dn).c_str(), num(dv / dn).c_str(),
               num(demo.enemies_down / dn).c_str(), num(demo.friend_hits / dn).c_str());
  std::fprintf(out,
               "Acting alone for 60 s, per trial (same worlds): vials imitator %s, expert %s; "
               "enemies down imitator %s, expert %s; friend hits imitator %s, expert %s; shots "
               "imitator %s, expert %s\n",
               num(vi / dn).c_str(), num(ve / dn).c_str(), num(ei.enemies_down / dn).c_str(),
               num(ee.enemies_down / dn).c_str(), num(ei.friend_hits / dn).c_str(),
               num(ee.friend_hits / dn).c_str(), num(ei.shots / dn).c_str(),
               num(ee.shots / dn).c_str());
  print_shown(out, trials);
  print_handback(out, trials, "vials, enemies down and friend hits");
  say_if_beats_coil(out, "peer", "Task 3: ", tp.mean, tc.mean, "%");
  say_if_beats_coil(out, "tree", "Task 3: ", tt.mean, tc.mean, "%");
  say_if_beats_coil(out, "cand", "Task 3: ", td.mean, tc.mean, "%");
}

namespace {

std::string tree_channels_text(const TrialCommon& c) {
  // Perception channels are the layout's channels after the actions; the
  // names were recorded with every channel, actions first.
  std::string text;
  const std::size_t actions = c.paths.channels.size() >= static_cast<std::size_t>(c.actions)
                                  ? static_cast<std::size_t>(c.actions)
                                  : 0;
  for (int ch : c.tree_channels) {
    const std::size_t at = actions + static_cast<std::size_t>(ch);
    if (!text.empty()) text += ", ";
    text += at < c.paths.channels.size() ? c.paths.channels[at] : std::to_string(ch);
  }
  return text.empty() ? "no channel" : text;
}

void trace_common(std::FILE* out, const TrialCommon& c) {
  std::fprintf(out,
               "  demo %s s: %llu ticks, %llu A-events (%llu cut), %llu P-events, %llu AP-events, "
               "%llu candidates (%llu evicted), %llu MI runs, %llu items (%llu merged); peer "
               "states %zu; tree leaves %zu on %s; cand tree %zu leaves on %zu candidates\n",
               num(c.demo_seconds).c_str(), static_cast<unsigned long long>(c.stats.ticks),
               static_cast<unsigned long long>(c.stats.a_events),
               static_cast<unsigned long long>(c.stats.a_events_cut),
               static_cast<unsigned long long>(c.stats.p_events),
               static_cast<unsigned long long>(c.stats.ap_events),
               static_cast<unsigned long long>(c.stats.candidates),
               static_cast<unsigned long long>(c.stats.candidates_evicted),
               static_cast<unsigned long long>(c.stats.mi_runs),
               static_cast<unsigned long long>(c.stats.items),
               static_cast<unsigned long long>(c.stats.items_merged), c.peer_states, c.tree_leaves,
               tree_channels_text(c).c_str(), c.cand_leaves, c.cand_cases);
  if (c.cand_missed) {
    std::fprintf(out, "  WARNING: %llu candidates were dropped from MTM before they were read\n",
                 static_cast<unsigned long long>(c.cand_missed));
  }
  if (c.inconsistencies) {
    std::fprintf(out, "  WARNING: coil_query and coil_policy_get disagreed in %d states\n",
                 c.inconsistencies);
  }
  for (const std::string& p : c.policy) std::fprintf(out, "  policy  %s\n", p.c_str());
  for (const std::string& i : c.items) std::fprintf(out, "  item    %s\n", i.c_str());
}

}  // namespace

void print_traces1(std::FILE* out, const std::vector<Trial1>& trials, bool all) {
  std::fprintf(out, "\nTask 1 traces (%s)\n", all ? "every trial" : "trials below 100%");
  for (const Trial1& t : trials) {
    if (!all && t.coil.percent >= 100.0) continue;
    std::fprintf(out, "trial %s #%d seed %016llx: COIL %s%% (closest %s), peer %s%%\n",
                 tactic_name(t.c.tactic), t.c.index, static_cast<unsigned long long>(t.c.seed),
                 num(t.coil.percent).c_str(), table1_policy_name(t.coil.best_policy),
                 num(t.peer.percent).c_str());
    trace_common(out, t.c);
  }
}

void print_traces2(std::FILE* out, const std::vector<Trial2>& trials, bool all) {
  std::fprintf(out, "\nTask 2 traces (%s)\n", all ? "every trial" : "trials not Good");
  for (const Trial2& t : trials) {
    if (!all && t.coil.good >= 1.0) continue;
    std::fprintf(
        out, "trial %s #%d seed %016llx: COIL %s %s%% (G %s S %s T %s B %s), peer %s %s%%\n",
        tactic_name(t.c.tactic), t.c.index, static_cast<unsigned long long>(t.c.seed),
        key_state_letter(t.coil).c_str(), num(t.coil.percent).c_str(), num(t.coil.good).c_str(),
        num(t.coil.safe).c_str(), num(t.coil.trigger_happy).c_str(), num(t.coil.bad).c_str(),
        key_state_letter(t.peer).c_str(), num(t.peer.percent).c_str());
    trace_common(out, t.c);
  }
}

void print_traces3(std::FILE* out, const std::vector<Trial3>& trials, bool all) {
  std::fprintf(out, "\nTask 3 traces (%s)\n", all ? "every trial" : "trials below 100%");
  for (const Trial3& t : trials) {
    if (!all && t.coil.percent >= 100.0) continue;
    std::fprintf(out, "trial %s #%d seed %016llx: COIL %s%%, peer %s%%, tree %s%%\n",
                 tactic_name(t.c.tactic), t.c.index, static_cast<unsigned long long>(t.c.seed),
                 num(t.coil.percent).c_str(), num(t.peer.percent).c_str(),
                 num(t.tree.percent).c_str());
    trace_common(out, t.c);
  }
}

void print_whatif(std::FILE* out, const std::vector<Trial1>* t1, const std::vector<Trial2>* t2) {
  std::fprintf(
      out,
      "\nWhat-if: the policy re-selected on the arena's side from the learned items "
      "(coil_item_get)\nunder other conflict rules; evidence for the engine, not libcoil's "
      "act mode.\n");
  int mismatches = 0;
  if (t1) {
    for (const Trial1& t : *t1) mismatches += t.c.whatif_mismatches;
  }
  if (t2) {
    for (const Trial2& t : *t2) mismatches += t.c.whatif_mismatches;
  }
  std::fprintf(out, "%-30s %18s %32s\n", "rule", "Task 1 mean, full", "Task 2 G S T B, mean");
  for (int r = 0; r < kRules; ++r) {
    std::string a = "-", b = "-";
    if (t1 && !t1->empty()) {
      Hist1 h;
      for (const Trial1& t : *t1) h.add(t.whatif[static_cast<std::size_t>(r)]);
      h.finish();
      a = num(h.mean) + "%, " + num(h.count[0]) + "/" + std::to_string(h.trials);
    }
    if (t2 && !t2->empty()) {
      Sum2 s2;
      for (const Trial2& t : *t2) s2.add(t.whatif[static_cast<std::size_t>(r)]);
      s2.finish();
      b = num(s2.g) + " " + num(s2.s) + " " + num(s2.t) + " " + num(s2.b) + ", " + num(s2.mean) +
          "%";
    }
    std::fprintf(out, "%-30s %18s %32s\n", rule_name(static_cast<Rule>(r)), a.c_str(), b.c_str());
  }
  std::fprintf(out,
               "(the first row re-selects by libcoil's own rule: it differs from coil_query in %d "
               "states)\n",
               mismatches);
}

}  // namespace arena
