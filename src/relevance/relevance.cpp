#include "relevance/relevance.hpp"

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

std::size_t Relevance::cells(const coil_channel_def* defs, std::uint32_t count) {
  std::size_t action_labels = 0, perception_labels = 0;
  for (std::uint32_t i = 0; i < count; ++i)
    (defs[i].kind == COIL_KIND_ACTION ? action_labels : perception_labels) += defs[i].label_count;
  return action_labels * perception_labels;
}

bool Relevance::init(Arena& arena, const ChannelSet& channels, const coil_channel_def* defs,
                     std::uint32_t count, double alpha, std::uint32_t max_relevant) {
  channels_ = &channels;
  std::uint32_t a_labels[kMaxChannels], p_labels[kMaxChannels];
  na_ = np_ = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (defs[i].kind == COIL_KIND_ACTION) {
      if (na_ < kMaxChannels) a_labels[na_++] = defs[i].label_count;
    } else if (np_ < kMaxChannels) {
      p_labels[np_++] = defs[i].label_count;
    }
  }
  max_relevant_ = max_relevant;
  admit_all_ = !(alpha < 1.0);
  const double tests = double(na_) * double(np_ > 0 ? np_ : 1);
  z_critical_ = admit_all_ ? -std::numeric_limits<double>::infinity()
                           : normal_quantile(1.0 - alpha / (tests > 0 ? tests : 1.0));
  std::size_t total = 0;
  pair_offset_ = arena.alloc_array<std::uint32_t>(std::size_t(na_) * np_);
  for (std::uint32_t a = 0; a < na_; ++a)
    for (std::uint32_t c = 0; c < np_; ++c) {
      if (pair_offset_) pair_offset_[a * np_ + c] = static_cast<std::uint32_t>(total);
      total += std::size_t(a_labels[a]) * p_labels[c];
    }
  seconds_ = arena.alloc_array<double>(total);
  runs_ = arena.alloc_array<std::uint64_t>(std::size_t(na_) * np_);
  score_ = arena.alloc_array<double>(np_);
  scratch_margin_ = arena.alloc_array<double>(2 * kMaxLabels);
  relevant_ = 0;
  capped_ = 0;
  return arena.measuring_only() || (pair_offset_ && seconds_ && runs_ && score_ && scratch_margin_);
}

void Relevance::observe(const Label* held, double seconds, const Label* next) {
  if (!(seconds > 0.0)) return;
  const SideSpace& ps = channels_->perceptions();
  for (std::uint32_t a = 0; a < na_; ++a) {
    const std::uint32_t ga = channels_->global_index(COIL_KIND_ACTION, a);
    const Label x = held[ga];
    const bool a_changed = next[ga] != x;
    for (std::uint32_t c = 0; c < np_; ++c) {
      const std::uint32_t gc = channels_->global_index(COIL_KIND_PERCEPTION, c);
      const std::uint32_t pair = a * np_ + c;
      seconds_[pair_offset_[pair] + std::size_t(x) * ps.slots[c].label_count + held[gc]] += seconds;
      if (a_changed || next[gc] != held[gc]) ++runs_[pair];
    }
  }
}

void Relevance::update() {
  const SideSpace& as = channels_->actions();
  const SideSpace& ps = channels_->perceptions();
  for (std::uint32_t c = 0; c < np_; ++c) {
    double best = -std::numeric_limits<double>::infinity();
    const std::uint32_t lc = ps.slots[c].label_count;
    for (std::uint32_t a = 0; a < na_; ++a) {
      const std::uint32_t la = as.slots[a].label_count;
      const double* t = seconds_ + pair_offset_[a * np_ + c];
      double* ma = scratch_margin_;
      double* mc = scratch_margin_ + kMaxLabels;
      std::memset(ma, 0, sizeof(double) * la);
      std::memset(mc, 0, sizeof(double) * lc);
      double total = 0.0;
      for (std::uint32_t x = 0; x < la; ++x)
        for (std::uint32_t y = 0; y < lc; ++y) {
          const double v = t[std::size_t(x) * lc + y];
          ma[x] += v;
          mc[y] += v;
          total += v;
        }
      if (!(total > 0.0)) continue;
      std::uint32_t seen_a = 0, seen_c = 0;
      for (std::uint32_t x = 0; x < la; ++x) seen_a += ma[x] > 0.0;
      for (std::uint32_t y = 0; y < lc; ++y) seen_c += mc[y] > 0.0;
      if (seen_a < 2 || seen_c < 2) continue;  // a constant channel tells nothing
      // Plug-in mutual information (nats) of the time-weighted joint.
      double info = 0.0;
      for (std::uint32_t x = 0; x < la; ++x) {
        if (!(ma[x] > 0.0)) continue;
        for (std::uint32_t y = 0; y < lc; ++y) {
          const double v = t[std::size_t(x) * lc + y];
          if (v > 0.0) info += v / total * std::log(v * total / (ma[x] * mc[y]));
        }
      }
      const double runs = double(runs_[a * np_ + c] + 1);
      const double df = double(seen_a - 1) * double(seen_c - 1);
      const double z = chi_square_z(2.0 * runs * (info > 0.0 ? info : 0.0), df);
      if (z > best) best = z;
    }
    score_[c] = best;
  }
  // The max_relevant strongest channels are collected; those of them that
  // clear the bar are relevant.  Ranked by score, so which channels are
  // kept never depends on their order of declaration (exact ties aside).
  relevant_ = collected_ = 0;
  capped_ = 0;
  for (std::uint32_t kept = 0; kept < max_relevant_ && kept < np_; ++kept) {
    std::int32_t pick = -1;
    for (std::uint32_t c = 0; c < np_; ++c) {
      if ((collected_ >> c) & 1) continue;
      if (pick < 0 || score_[c] > score_[pick]) pick = static_cast<std::int32_t>(c);
    }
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
}

}  // namespace coil
