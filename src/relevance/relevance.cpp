#include "relevance/relevance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace coil {

double normal_quantile(double p) {
  // Acklam's algorithm: a rational approximation in the central region and
  // in each tail.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  if (!(p > 0.0)) return -std::numeric_limits<double>::infinity();
  if (!(p < 1.0)) return std::numeric_limits<double>::infinity();
  const double low = 0.02425;
  if (p < low) {
    double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - low) return -normal_quantile(1 - p);
  double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

double chi_square_z(double g, double df) {
  const double v = 2.0 / (9.0 * df);
  return (std::cbrt(g / df) - (1.0 - v)) / std::sqrt(v);
}

namespace {

// The strata of the anchored tables: the most labels a perception channel
// has, at most kAnchorLabels (a channel with more is never the anchor).
std::uint32_t strata_for(const coil_channel_def* defs, std::uint32_t count) {
  std::uint32_t most = 0;
  for (std::uint32_t i = 0; i < count; ++i)
    if (defs[i].kind != COIL_KIND_ACTION && defs[i].label_count > most) most = defs[i].label_count;
  return most < Relevance::kAnchorLabels ? most : Relevance::kAnchorLabels;
}

}  // namespace

std::size_t Relevance::cells(const coil_channel_def* defs, std::uint32_t count) {
  std::size_t action_labels = 0, perception_labels = 0;
  for (std::uint32_t i = 0; i < count; ++i)
    (defs[i].kind == COIL_KIND_ACTION ? action_labels : perception_labels) += defs[i].label_count;
  // Time and onsets, marginal and per stratum.
  return 2 * action_labels * perception_labels * (1 + std::size_t(strata_for(defs, count)));
}

bool Relevance::init(Arena& arena, const ChannelSet& channels, const coil_channel_def* defs,
                     std::uint32_t count, double alpha, std::uint32_t max_relevant) {
  channels_ = &channels;
  std::uint32_t a_labels[kMaxChannels], p_labels[kMaxChannels];
  na_ = np_ = la_max_ = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (defs[i].kind == COIL_KIND_ACTION) {
      if (na_ < kMaxChannels) a_labels[na_++] = defs[i].label_count;
      if (defs[i].label_count > la_max_) la_max_ = defs[i].label_count;
    } else if (np_ < kMaxChannels) {
      p_labels[np_++] = defs[i].label_count;
    }
  }
  max_relevant_ = max_relevant;
  admit_all_ = !(alpha < 1.0);
  // Each channel is tested twice (marginally and given the anchor).
  const double tests = 2.0 * double(na_) * double(np_ > 0 ? np_ : 1);
  z_critical_ = admit_all_ ? -std::numeric_limits<double>::infinity()
                           : normal_quantile(1.0 - alpha / (tests > 0 ? tests : 1.0));
  log_alpha_ = alpha > 0.0 ? std::log(alpha / (tests > 0 ? tests : 1.0))
                           : -std::numeric_limits<double>::infinity();
  std::size_t total = 0;
  pair_offset_ = arena.alloc_array<std::uint32_t>(std::size_t(na_) * np_);
  for (std::uint32_t a = 0; a < na_; ++a)
    for (std::uint32_t c = 0; c < np_; ++c) {
      if (pair_offset_) pair_offset_[a * np_ + c] = static_cast<std::uint32_t>(total);
      total += std::size_t(a_labels[a]) * p_labels[c];
    }
  cells_ = total;
  strata_ = strata_for(defs, count);
  const std::size_t per_x = std::size_t(na_) * np_ * la_max_;
  seconds_ = arena.alloc_array<double>(total);
  onsets_ = arena.alloc_array<double>(total);
  open_runs_ = arena.alloc_array<OpenRun>(per_x);
  run_sums_ = arena.alloc_array<RunSums>(total);
  run_label_ = arena.alloc_array<Label>(std::size_t(na_) * np_);
  anchored_seconds_ = arena.alloc_array<double>(total * strata_);
  anchored_onsets_ = arena.alloc_array<double>(total * strata_);
  score_ = arena.alloc_array<double>(np_);
  marginal_ = arena.alloc_array<double>(np_);
  scratch_ = arena.alloc_array<double>(6 * std::size_t(kMaxLabels) + 2);
  withheld_ = arena.alloc_array<std::uint8_t>(total * (1 + std::size_t(strata_)));
  for (std::uint32_t c = 0; score_ && marginal_ && c < np_; ++c)
    score_[c] = marginal_[c] = -std::numeric_limits<double>::infinity();
  relevant_ = collected_ = 0;
  capped_ = 0;
  anchor_ = -1;
  update_credit_ = 0.0;
  return arena.measuring_only() ||
         (pair_offset_ && seconds_ && onsets_ && open_runs_ && run_sums_ && run_label_ &&
          anchored_seconds_ && anchored_onsets_ && score_ && marginal_ && scratch_ && withheld_);
}

void Relevance::observe(const Label* held, double seconds, const Label* next, double tick) {
  if (!(seconds > 0.0)) return;
  if (!(tick > 0.0) || tick > seconds) tick = seconds;
  const SideSpace& ps = channels_->perceptions();
  const bool anchored = anchor_ >= 0;
  const std::uint32_t gs =
      anchored ? channels_->global_index(COIL_KIND_PERCEPTION, std::uint32_t(anchor_)) : 0;
  for (std::uint32_t a = 0; a < na_; ++a) {
    const std::uint32_t ga = channels_->global_index(COIL_KIND_ACTION, a);
    const Label x = held[ga], x_next = next[ga];
    const bool onset = x_next != x;
    for (std::uint32_t c = 0; c < np_; ++c) {
      const std::uint32_t gc = channels_->global_index(COIL_KIND_PERCEPTION, c);
      const std::uint32_t pair = a * np_ + c;
      const std::uint32_t lc = ps.slots[c].label_count;
      const bool other = anchored && c != std::uint32_t(anchor_);
      // The time (x, y) was held, and the onset at the labels in force
      // after the change (the state the expert reacted to).
      const std::size_t held_cell = pair_offset_[pair] + std::size_t(x) * lc + held[gc];
      seconds_[held_cell] += seconds;
      if (other) anchored_seconds_[held_cell * strata_ + held[gs]] += seconds;
      OpenRun* run = open_runs_ + std::size_t(pair) * la_max_;
      const std::uint32_t la = channels_->actions().slots[a].label_count;
      run_label_[pair] = held[gc];
      for (std::uint32_t k = 0; k < la; ++k)
        if (k != x) run[k].l += seconds;
      if (next[gc] != held[gc]) {
        for (std::uint32_t k = 0; k < la; ++k) {
          RunSums& r = run_sums_[pair_offset_[pair] + std::size_t(k) * lc + held[gc]];
          r.k += run[k].k;
          r.l += run[k].l;
          r.kk += run[k].k * run[k].k;
          r.kl += run[k].k * run[k].l;
          r.ll += run[k].l * run[k].l;
          run[k] = OpenRun{};
        }
        run_label_[pair] = next[gc];
      }
      if (!onset) continue;
      const std::size_t onset_cell = pair_offset_[pair] + std::size_t(x_next) * lc + next[gc];
      onsets_[onset_cell] += 1.0;
      if (other) anchored_onsets_[onset_cell * strata_ + next[gs]] += 1.0;
      run[x_next].k += 1.0;
      // The tick the onset happened in was at risk under the old action
      // and the new perception (a reaction within one tick has no other
      // exposure); it is moved there from the record that starts now.
      const std::size_t risk_cell = pair_offset_[pair] + std::size_t(x) * lc + next[gc];
      seconds_[risk_cell] += tick;
      seconds_[onset_cell] -= tick;
      if (other) {
        anchored_seconds_[risk_cell * strata_ + next[gs]] += tick;
        anchored_seconds_[onset_cell * strata_ + next[gs]] -= tick;
      }
    }
  }
}

double Relevance::dispersion(std::uint32_t pair, std::uint32_t x, std::uint32_t lc) const {
  const OpenRun& now = open_runs_[std::size_t(pair) * la_max_ + x];
  double onsets = 0.0, pearson = 0.0;
  for (std::uint32_t y = 0; y < lc; ++y) {
    RunSums r = run_sums_[pair_offset_[pair] + std::size_t(x) * lc + y];
    if (y == run_label_[pair]) {  // the current run, unfinished
      r.k += now.k;
      r.l += now.l;
      r.kk += now.k * now.k;
      r.kl += now.k * now.l;
      r.ll += now.l * now.l;
    }
    onsets += r.k;
    if (!(r.l > 0.0)) continue;
    const double rate = r.k / r.l;
    pearson += r.kk - 2.0 * rate * r.kl + rate * rate * r.ll;
  }
  if (!(onsets > 0.0)) return 1.0;
  const double phi = pearson / onsets;
  return phi > 1.0 ? phi : 1.0;
}

double Relevance::onset_g(std::uint32_t pair, std::uint32_t la, std::uint32_t lc,
                          const double* seconds, const double* onsets, std::size_t row,
                          std::size_t column, double* df) const {
  // Per x: the onsets into x, the time x could have started (a not x), the
  // labels of c with such time, and G.  The time at (x, y) is the column's
  // total without row x, from prefix and suffix sums (no cancellation), so
  // one table costs O(la lc): a linear function of Relevance::cells, the
  // bound checked at create.
  double* onsets_x = scratch_;
  double* time_x = scratch_ + kMaxLabels;
  double* seen_x = scratch_ + 2 * kMaxLabels;
  double* g_x = scratch_ + 3 * kMaxLabels;
  double* prefix = scratch_ + 4 * kMaxLabels;      // la + 1
  double* suffix = scratch_ + 5 * kMaxLabels + 1;  // la + 1
  auto open_times = [&](std::uint32_t y) {
    prefix[0] = 0.0;
    for (std::uint32_t x = 0; x < la; ++x) {
      const double v = seconds[x * row + y * column];
      prefix[x + 1] = prefix[x] + (v > 0.0 ? v : 0.0);  // the open record may owe a tick
    }
    suffix[la] = 0.0;
    for (std::uint32_t x = la; x-- > 0;) {
      const double v = seconds[x * row + y * column];
      suffix[x] = suffix[x + 1] + (v > 0.0 ? v : 0.0);
    }
  };
  for (std::uint32_t x = 0; x < la; ++x) onsets_x[x] = time_x[x] = seen_x[x] = g_x[x] = 0.0;
  for (std::uint32_t y = 0; y < lc; ++y) {
    open_times(y);
    for (std::uint32_t x = 0; x < la; ++x) {
      const double open = prefix[x] + suffix[x + 1];
      time_x[x] += open;
      seen_x[x] += open > 0.0;
      onsets_x[x] += onsets[x * row + y * column];
    }
  }
  for (std::uint32_t y = 0; y < lc; ++y) {
    open_times(y);
    for (std::uint32_t x = 0; x < la; ++x) {
      const double n = onsets[x * row + y * column];
      const double open = prefix[x] + suffix[x + 1];
      if (n > 0.0 && open > 0.0 && time_x[x] > 0.0)
        g_x[x] += 2.0 * n * std::log(n * time_x[x] / (onsets_x[x] * open));
    }
  }
  double g = 0.0;
  for (std::uint32_t x = 0; x < la; ++x) {
    if (!(onsets_x[x] > 0.0) || !(time_x[x] > 0.0) || seen_x[x] < 2.0) continue;
    // Onsets clustered in runs of c count as fewer: G is divided by the
    // dispersion of the counts across c's runs (the marginal one, in the
    // strata too), at least 1.
    g += (g_x[x] > 0.0 ? g_x[x] : 0.0) / dispersion(pair, x, lc);
    *df += seen_x[x] - 1.0;
  }
  return g;
}

void Relevance::update() {
  const double cost = double(cells_) * (1.0 + double(strata_));
  update_credit_ =
      std::min(update_credit_ + kUpdateCellsPerCall, std::max(kUpdateCellsPerCall, cost));
  if (update_credit_ < cost) return;
  update_credit_ -= cost;
  const SideSpace& as = channels_->actions();
  const SideSpace& ps = channels_->perceptions();
  const double none = -std::numeric_limits<double>::infinity();
  for (std::uint32_t c = 0; c < np_; ++c) {
    const std::uint32_t lc = ps.slots[c].label_count;
    double marginal = none, anchored = none;
    for (std::uint32_t a = 0; a < na_; ++a) {
      const std::uint32_t la = as.slots[a].label_count;
      const std::uint32_t pair = a * np_ + c;
      const std::size_t offset = pair_offset_[pair];
      double df = 0.0;
      const double g = onset_g(pair, la, lc, seconds_ + offset, onsets_ + offset, lc, 1, &df);
      if (df >= 1.0) {
        const double z = chi_square_z(g, df);
        if (z > marginal) marginal = z;
      }
      if (anchor_ < 0 || c == std::uint32_t(anchor_)) continue;
      // Given the anchor: the strata's statistics and freedoms add up.
      double gs = 0.0, dfs = 0.0;
      for (std::uint32_t s = 0; s < strata_; ++s)
        gs += onset_g(pair, la, lc, anchored_seconds_ + offset * strata_ + s,
                      anchored_onsets_ + offset * strata_ + s, std::size_t(lc) * strata_, strata_,
                      &dfs);
      if (dfs >= 1.0) {
        const double z = chi_square_z(gs, dfs);
        if (z > anchored) anchored = z;
      }
    }
    marginal_[c] = marginal;
    score_[c] = marginal > anchored ? marginal : anchored;
  }
  choose_anchor();
  // Collected: the channels that clear the bar, strongest first, and the
  // kTrialChannels strongest of those that do not yet, at most max_relevant
  // in all; those that clear the bar are relevant.  Ranked by score, so
  // which channels are kept never depends on their order of declaration
  // (exact ties aside).
  relevant_ = collected_ = 0;
  capped_ = 0;
  std::uint32_t on_trial = 0;
  for (std::uint32_t kept = 0; kept < max_relevant_ && kept < np_; ++kept) {
    std::int32_t pick = -1;
    for (std::uint32_t c = 0; c < np_; ++c) {
      if ((collected_ >> c) & 1) continue;
      if (pick < 0 || score_[c] > score_[pick]) pick = static_cast<std::int32_t>(c);
    }
    const bool passes = admit_all_ || score_[pick] > z_critical_;
    if (!passes && on_trial >= kTrialChannels) break;
    on_trial += !passes;
    collected_ |= Span(1) << pick;
  }
  for (std::uint32_t c = 0; c < np_; ++c) {
    const bool passes = admit_all_ || score_[c] > z_critical_;
    if (!passes) continue;
    if ((collected_ >> c) & 1)
      relevant_ |= Span(1) << c;
    else
      ++capped_;
  }
  update_withheld();
}

WithheldTable Relevance::withheld() const {
  WithheldTable t;
  if (withheld_ == nullptr || admit_all_) return t;
  t.cells = withheld_;
  t.pair_offset = pair_offset_;
  t.marginal_cells = cells_;
  t.np = np_;
  t.strata = strata_;
  t.anchor = anchor_;
  return t;
}

void Relevance::update_withheld() {
  if (withheld_ == nullptr) return;
  std::memset(withheld_, 0, withheld_size());
  if (admit_all_) return;
  const SideSpace& as = channels_->actions();
  const SideSpace& ps = channels_->perceptions();
  // Decisions consult only usable channels, which are collected ones: the
  // others' cells stay 0, and the pass costs at most max_relevant
  // channels' tables whatever the channel count.
  for (std::uint32_t a = 0; a < na_; ++a)
    for (std::uint32_t c = 0; c < np_; ++c) {
      if (((collected_ >> c) & 1) == 0) continue;
      const std::uint32_t la = as.slots[a].label_count, lc = ps.slots[c].label_count;
      const std::uint32_t pair = a * np_ + c;
      const std::size_t offset = pair_offset_[pair];
      mark_withheld(a, pair, la, lc, seconds_ + offset, onsets_ + offset, lc, 1,
                    withheld_ + offset);
      if (anchor_ < 0 || c == std::uint32_t(anchor_)) continue;
      for (std::uint32_t s = 0; s < strata_; ++s) {
        const std::size_t at = offset * strata_ + s;
        mark_withheld(a, pair, la, lc, anchored_seconds_ + at, anchored_onsets_ + at,
                      std::size_t(lc) * strata_, strata_, withheld_ + cells_ + at);
      }
    }
}

void Relevance::mark_withheld(std::uint32_t a, std::uint32_t pair, std::uint32_t la,
                              std::uint32_t lc, const double* seconds, const double* onsets,
                              std::size_t row, std::size_t column, std::uint8_t* out) const {
  // The time each label of c was held, whatever a did (the open record
  // may owe a tick: negative cells count as none).
  double* held = scratch_;
  double all = 0.0;
  for (std::uint32_t v = 0; v < lc; ++v) {
    held[v] = 0.0;
    for (std::uint32_t w = 0; w < la; ++w) {
      const double t = seconds[w * row + v * column];
      held[v] += t > 0.0 ? t : 0.0;
    }
    all += held[v];
  }
  const std::uint32_t rest = channels_->actions().slots[a].rest_index;
  for (std::uint32_t x = 0; x < la; ++x) {
    if (x == rest) continue;  // holding back is never withheld
    double n = 0.0, open = 0.0, doing = 0.0;
    for (std::uint32_t v = 0; v < lc; ++v) {
      const double d = seconds[x * row + v * column];
      n += onsets[x * row + v * column];
      doing += d > 0.0 ? d : 0.0;
      open += held[v] - (d > 0.0 ? d : 0.0);
    }
    if (!(n > 0.0) || !(open > 0.0)) continue;
    const double phi = dispersion(pair, x, lc);
    for (std::uint32_t y = 0; y < lc; ++y) {
      const double d = seconds[x * row + y * column] > 0.0 ? seconds[x * row + y * column] : 0.0;
      // Not started: of the n onsets into x a share q fell at y, against
      // the share p of the time x could have started; the one-sided
      // Chernoff bound on a binomial share that low, exp(-n KL(q || p)),
      // with the onsets' dispersion counting clustered ones as fewer.
      const double p = (held[y] - d) / open;
      const double q = onsets[x * row + y * column] / n;
      if (!(p > 0.0) || !(p < 1.0) || !(q < p)) continue;
      // Nor kept: x takes a far smaller share of y's time than of the rest
      // (an action carried into y, or started just before it, is not
      // withheld there).
      const double elsewhere = all - held[y];
      if (!(elsewhere > 0.0)) continue;
      const double share_y = held[y] > 0.0 ? d / held[y] : 0.0;
      if (!(share_y * kWithheldOccupancy < (doing - d) / elsewhere)) continue;
      const double kl =
          (q > 0.0 ? q * std::log(q / p) : 0.0) + (1.0 - q) * std::log((1.0 - q) / (1.0 - p));
      if (n * kl / phi > -log_alpha_) out[x * row + y * column] = 1;
    }
  }
}

void Relevance::choose_anchor() {
  // The strongest channel by its marginal test alone (the anchored scores
  // depend on the anchor), among those few-labelled enough to stratify by.
  std::int32_t best = -1;
  for (std::uint32_t c = 0; c < np_; ++c) {
    if (channels_->perceptions().slots[c].label_count > kAnchorLabels) continue;
    if (best < 0 || marginal_[c] > marginal_[best]) best = static_cast<std::int32_t>(c);
  }
  if (best < 0 || best == anchor_ || !(marginal_[best] > z_critical_)) return;
  if (anchor_ >= 0 && !(marginal_[best] > marginal_[anchor_] + kAnchorHysteresis)) return;
  anchor_ = best;
  std::memset(anchored_seconds_, 0, sizeof(double) * strata_ * cells_);
  std::memset(anchored_onsets_, 0, sizeof(double) * strata_ * cells_);
}

}  // namespace coil
