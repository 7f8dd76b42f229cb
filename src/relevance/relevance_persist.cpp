// Relevance::persist: the evidence tables and the last verdict
// (docs/FORMAT.md "RELV").  The table sizes, z_critical_ and admit_all_
// follow from the channels and the configuration, which the file holds
// before this section, so they are not written.  (Kept apart from
// relevance.cpp: a change to the tables there is a change here, and of
// the format version.)
#include "persist/codec.hpp"
#include "relevance/relevance.hpp"

namespace coil {

template <class Archive>
void Relevance::persist(Archive& ar) {
  constexpr double kHuge = 1.7976931348623157e308;  // finite
  std::uint64_t cells = cells_;
  std::uint32_t na = na_, np = np_, la_max = la_max_, strata = strata_;
  ar.u64(cells);
  ar.u32(na);
  ar.u32(np);
  ar.u32(la_max);
  ar.u32(strata);
  if (!ar.check(cells == cells_ && na == na_ && np == np_ && la_max == la_max_ && strata == strata_,
                "the relevance tables are {} cells over {} x {} channels, {} labels and {} strata "
                "(these channels make {}, {} x {}, {} and {})",
                cells, na, np, la_max, strata, cells_, na_, np_, la_max_, strata_))
    return;
  const std::size_t per_x = std::size_t(na_) * np_ * la_max_;
  ar.reals(seconds_, cells_, -kHuge, kHuge, "a relevance table cell");
  ar.reals(onsets_, cells_, -kHuge, kHuge, "a relevance table cell");
  for (std::size_t i = 0; i < per_x && ar.ok(); ++i) {
    ar.real(open_runs_[i].k, -kHuge, kHuge, "a relevance run");
    ar.real(open_runs_[i].l, -kHuge, kHuge, "a relevance run");
  }
  for (std::size_t i = 0; i < cells_ && ar.ok(); ++i) {
    RunSums& r = run_sums_[i];
    double* sums[] = {&r.k, &r.l, &r.kk, &r.kl, &r.ll};
    for (double* v : sums) ar.real(*v, -kHuge, kHuge, "a relevance run sum");
  }
  ar.u8s(run_label_, std::size_t(na_) * np_);
  for (std::uint32_t a = 0; a < na_ && ar.ok(); ++a)
    for (std::uint32_t c = 0; c < np_; ++c)
      if (!ar.check(run_label_[a * np_ + c] < channels_->perceptions().slots[c].label_count,
                    "a relevance run is at label {} of perception channel {}, which has {}",
                    run_label_[a * np_ + c], c, channels_->perceptions().slots[c].label_count))
        return;
  ar.reals(anchored_seconds_, cells_ * strata_, -kHuge, kHuge, "an anchored cell");
  ar.reals(anchored_onsets_, cells_ * strata_, -kHuge, kHuge, "an anchored cell");
  ar.i32(anchor_);
  if (!ar.check(anchor_ >= -1 && anchor_ < static_cast<std::int32_t>(np_) &&
                    (anchor_ < 0 || channels_->perceptions().slots[anchor_].label_count <= strata_),
                "the relevance anchor is perception channel {} (there are {}, and an anchor has "
                "at most {} labels)",
                anchor_, np_, strata_))
    return;
  ar.f64s(score_, np_);
  ar.f64s(marginal_, np_);
  ar.f64(update_credit_);
  ar.u64(relevant_);
  ar.u64(collected_);
  ar.u32(capped_);
  const Span all = channels_->perceptions().full_span();
  if (!ar.check((relevant_ & ~all) == 0 && (collected_ & ~all) == 0,
                "the relevant channels {:#x} or the collected {:#x} name a channel not declared",
                relevant_, collected_))
    return;
  // A file from before "WHLD": the withheld actions from the tables (the
  // section, when present, then gives those of the last update).
  if constexpr (Archive::kLoading) update_withheld();
}

template <class Archive>
void Relevance::persist_withheld(Archive& ar) {
  std::uint64_t size = withheld_size();
  ar.u64(size);
  if (!ar.check(size == withheld_size(), "{} withheld-action cells (these channels make {})", size,
                withheld_size()))
    return;
  ar.u8s(withheld_, withheld_size());
  for (std::size_t i = 0; i < withheld_size() && ar.ok(); ++i)
    if (!ar.check(withheld_[i] <= (admit_all_ ? 0 : 1), "withheld-action cell {} is {} (0{})", i,
                  withheld_[i], admit_all_ ? ", relevance_alpha being 1" : " or 1"))
      return;
}

template void Relevance::persist(persist::Writer&);
template void Relevance::persist(persist::Reader&);
template void Relevance::persist_withheld(persist::Writer&);
template void Relevance::persist_withheld(persist::Reader&);

}  // namespace coil
