// Grouping (grouping.hpp): two passes of hashing by exact bits.
#include "mutual_information/grouping.hpp"

#include "mutual_information/counting_sort.hpp"
#include "mutual_information/prototype_hash.hpp"

namespace coil {
namespace mi {

namespace {

// The group of candidate x, made when new.  While grouping, a group's
// prototype is kept in the class arrays, at the group's index.
template <class I>
std::uint32_t group_of(Classes<I>& a, Classes<I>& p, Groups<I>& groups, const CandidateRef& x) {
  const std::uint32_t ad = a.dims, pd = p.dims;
  std::uint64_t h = hash_key(x.perception_first, x.a_span) ^ (x.p_span * 0xD6E8FEB86659FD93ull);
  h = hash_bits(hash_bits(h, x.a, ad), x.p, pd);
  auto same = [&](std::uint32_t g) {
    return a.span[g] == x.a_span && p.span[g] == x.p_span &&
           (a.flag[g] != 0) == x.perception_first && same_bits(a.coords[g], x.a, ad) &&
           same_bits(p.coords[g], x.p, pd);
  };
  auto make = [&] {
    const std::uint32_t g = groups.count++;
    a.flag[g] = p.flag[g] = x.perception_first ? 1 : 0;
    a.coords[g] = x.a;
    a.span[g] = x.a_span;
    p.coords[g] = x.p;
    p.span[g] = x.p_span;
    groups.weight[g] = 0;
    groups.seed[g] = narrow<I>(kNoneOf<I>);
    return g;
  };
  return find_or_add(groups.table, groups.table_size - 1, h, same, make);
}

// The bucket of class c's (flag, span) on side s, made when new (bucket
// representatives live in s.first while grouping).
template <class I>
std::uint32_t bucket_of(Classes<I>& s, std::size_t mask, std::uint32_t c) {
  const bool flag = s.flag[c] != 0;
  const Span span = s.span[c];
  auto same = [&](std::uint32_t b) {
    const std::uint32_t other = s.first[b];
    return s.span[other] == span && (s.flag[other] != 0) == flag;
  };
  auto make = [&] {
    s.first[s.buckets] = narrow<I>(c);
    return s.buckets++;
  };
  return find_or_add(s.bucket_table, mask, hash_key(flag, span), same, make);
}

// The class of group g's value on side s, made when new.  Groups are
// visited in order and a class is never numbered above the group that
// makes it, so the class arrays are compacted in place: entry g still
// holds group g's value when it is read here.
template <class I>
std::uint32_t class_of(Classes<I>& s, std::size_t mask, std::uint32_t g) {
  const bool flag = s.flag[g] != 0;
  const Span span = s.span[g];
  const double* x = s.coords[g];
  auto same = [&](std::uint32_t c) {
    return s.span[c] == span && (s.flag[c] != 0) == flag && same_bits(s.coords[c], x, s.dims);
  };
  auto make = [&] {
    const std::uint32_t c = s.classes++;
    s.coords[c] = x;
    s.span[c] = span;
    s.flag[c] = flag ? 1 : 0;
    s.weight[c] = 0;
    s.bucket[c] = narrow<I>(bucket_of(s, mask, c));
    return c;
  };
  return find_or_add(s.class_table, mask, hash_bits(hash_key(flag, span), x, s.dims), same, make);
}

// The AP-bucket of group g (by the buckets of its classes), made when new;
// representatives live in groups.ap_first while grouping.
template <class I>
std::uint32_t ap_bucket_of(const Classes<I>& a, const Classes<I>& p, Groups<I>& groups,
                           std::size_t mask, std::uint32_t g) {
  const std::uint32_t ba = a.bucket[groups.class_a[g]], bp = p.bucket[groups.class_p[g]];
  auto same = [&](std::uint32_t e) {
    const std::uint32_t other = groups.ap_first[e];
    return a.bucket[groups.class_a[other]] == ba && p.bucket[groups.class_p[other]] == bp;
  };
  auto make = [&] {
    groups.ap_first[groups.ap_buckets] = narrow<I>(g);
    return groups.ap_buckets++;
  };
  return find_or_add(groups.ap_table, mask, (std::uint64_t(ba) << 32) | bp, same, make);
}

}  // namespace

template <class I>
void carve_grouped(Carver& carve, std::uint32_t n, Classes<I>& a, Classes<I>& p,
                   Groups<I>& groups) {
  for (Classes<I>* s : {&a, &p}) {
    s->coords = carve.take<const double*>(n);
    s->span = carve.take<Span>(n);
    s->flag = carve.take<std::uint8_t>(n);
    s->weight = carve.take<I>(n);
    s->bucket = carve.take<I>(n);
    s->members = carve.take<I>(n);
    s->first = carve.take<I>(std::size_t(n) + 1);
  }
  groups.class_a = carve.take<I>(n);
  groups.class_p = carve.take<I>(n);
  groups.weight = carve.take<I>(n);
  groups.seed = carve.take<I>(n);
  groups.ap = carve.take<I>(n);
  groups.ap_members = carve.take<I>(n);
  groups.ap_first = carve.take<I>(std::size_t(n) + 1);
  groups.order = carve.take<I>(n);
  groups.score = carve.take<double>(n);
  groups.of_candidate = carve.take<I>(n);
  groups.absorbed = carve.take<std::uint8_t>(n);
}

template <class I>
void carve_group_table(Carver& carve, std::uint32_t n, Groups<I>& groups) {
  groups.table_size = table_size_for(n);
  groups.table = carve.take<std::uint32_t>(groups.table_size, true);
}

template <class I>
void carve_class_tables(Carver& carve, std::uint32_t count, Classes<I>& a, Classes<I>& p,
                        Groups<I>& groups) {
  const std::size_t size = table_size_for(count);
  groups.class_table_size = size;
  a.class_table = carve.take<std::uint32_t>(size, true);
  a.bucket_table = carve.take<std::uint32_t>(size, true);
  p.class_table = carve.take<std::uint32_t>(size, true);
  p.bucket_table = carve.take<std::uint32_t>(size, true);
  groups.ap_table = carve.take<std::uint32_t>(size, true);
}

template <class I>
void group_candidates(const Mtm& mtm, std::uint32_t n, Classes<I>& a, Classes<I>& p,
                      Groups<I>& groups) {
  for (std::uint32_t j = 0; j < n; ++j) {
    const CandidateRef x = mtm.at(j);
    const std::uint32_t g = group_of(a, p, groups, x);
    groups.weight[g] = narrow<I>(groups.weight[g] + 1u);
    if (groups.seed[g] == kNoneOf<I> && !x.absorbed) groups.seed[g] = narrow<I>(j);
    groups.of_candidate[j] = narrow<I>(g);
    groups.absorbed[j] = x.absorbed ? 1 : 0;
  }
}

template <class I>
void classify_groups(Classes<I>& a, Classes<I>& p, Groups<I>& groups) {
  const std::size_t mask = groups.class_table_size - 1;
  for (std::uint32_t g = 0; g < groups.count; ++g) {
    const std::uint32_t ca = class_of(a, mask, g), cp = class_of(p, mask, g);
    groups.class_a[g] = narrow<I>(ca);
    groups.class_p[g] = narrow<I>(cp);
    a.weight[ca] = narrow<I>(a.weight[ca] + groups.weight[g]);
    p.weight[cp] = narrow<I>(p.weight[cp] + groups.weight[g]);
    groups.ap[g] = narrow<I>(ap_bucket_of(a, p, groups, mask, g));
  }
  // The representatives are no longer needed.
  counting_sort(a.bucket, a.classes, a.buckets, a.first, a.members);
  counting_sort(p.bucket, p.classes, p.buckets, p.first, p.members);
  counting_sort(groups.ap, groups.count, groups.ap_buckets, groups.ap_first, groups.ap_members);
}

#define COIL_MI_GROUPING(I)                                                                        \
  template void carve_grouped(Carver&, std::uint32_t, Classes<I>&, Classes<I>&, Groups<I>&);       \
  template void carve_group_table(Carver&, std::uint32_t, Groups<I>&);                             \
  template void carve_class_tables(Carver&, std::uint32_t, Classes<I>&, Classes<I>&, Groups<I>&);  \
  template void group_candidates(const Mtm&, std::uint32_t, Classes<I>&, Classes<I>&, Groups<I>&); \
  template void classify_groups(Classes<I>&, Classes<I>&, Groups<I>&);
COIL_MI_GROUPING(std::uint16_t)
COIL_MI_GROUPING(std::uint32_t)
#undef COIL_MI_GROUPING

}  // namespace mi
}  // namespace coil
