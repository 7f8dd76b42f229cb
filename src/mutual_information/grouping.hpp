// Grouping: the candidates into groups, each side's values into classes,
// and the classes into buckets, so that the search runs over the distinct
// prototypes and looks only at what can be at a finite distance.
//
// - A group is the candidates with identical prototypes (flag, both spans,
//   the bits of every coordinate): they have identical distances to
//   everything, so the search runs once per group, weighted by its size.
//   It seeds through its oldest non-absorbed member; later members would
//   give the same result with a later seed index, so they lose every tie
//   and are absorbed with the first.  (+0 and -0 compare equal with other
//   bits: they only split a group in two, which the search treats like any
//   two groups at distance 0.)
// - A class is one side's distinct (flag, span, coordinate bits), weighted
//   by the candidates that hold it: a row of distances (rows.hpp) depends on
//   the seed's class only.
// - A bucket is the classes of one (flag, span): a distance is finite only
//   inside a bucket, so a seed's A-unit holds classes of its A-bucket alone,
//   its P-category classes of its P-bucket, and n11 counts only the groups
//   of its AP-bucket (both buckets its own).  Everything else counts in N
//   and is never looked at.
//
// Bought (switched off / on, instructions in mi_filter_run; bench_mi's
// MTMs, then the arena's): groups 1.72-134x (the most where prototypes
// repeat most, 10000 candidates of mostly pure labels), 1.40x; classes
// 1.05-2.44x, 1.19x; buckets 1.02-1.32x, 1.13x.  docs/MI_FILTER.md has
// every figure.
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/space.hpp"
#include "mutual_information/mtm.hpp"
#include "mutual_information/scratch.hpp"

namespace coil {
namespace mi {

// One side (A or P) of the candidates: its classes and buckets.
template <class I>
struct Classes {
  std::uint32_t dims = 0;
  std::uint32_t classes = 0, buckets = 0;
  const double** coords = nullptr;  // per class: a member's coordinates
  Span* span = nullptr;
  std::uint8_t* flag = nullptr;
  I* weight = nullptr;   // per class: candidates holding it
  I* bucket = nullptr;   // per class: its bucket (flag, span)
  I* members = nullptr;  // classes by bucket
  I* first = nullptr;    // per bucket: its first in members (buckets + 1)
  // While grouping: hash slots (entry + 1, 0 = empty) of classes and buckets.
  std::uint32_t* class_table = nullptr;
  std::uint32_t* bucket_table = nullptr;
};

// The groups, and what the search and the greedy pass keep per group.
template <class I>
struct Groups {
  std::uint32_t count = 0, ap_buckets = 0;
  I* class_a = nullptr;              // per group: its A-class
  I* class_p = nullptr;              // per group: its P-class
  I* weight = nullptr;               // per group: its member count
  I* seed = nullptr;                 // per group: first non-absorbed member, or none
  I* ap = nullptr;                   // per group: its AP-bucket
  I* ap_members = nullptr;           // groups by AP-bucket
  I* ap_first = nullptr;             // per AP-bucket: its first in ap_members (+ 1)
  I* order = nullptr;                // seeding groups, in search order, then ranked
  double* score = nullptr;           // per group: its seed's best score
  I* of_candidate = nullptr;         // per candidate: its group
  std::uint8_t* absorbed = nullptr;  // per candidate: absorbed now
  // While grouping: hash slots (entry + 1, 0 = empty).
  std::size_t table_size = 0, class_table_size = 0;
  std::uint32_t* table = nullptr;     // groups, by prototype
  std::uint32_t* ap_table = nullptr;  // AP-buckets, by their buckets
};

// What lives through the whole run, for an MTM of n candidates.
template <class I>
void carve_grouped(Carver& carve, std::uint32_t n, Classes<I>& a, Classes<I>& p, Groups<I>& g);
// The hash table of the first pass (released after it).
template <class I>
void carve_group_table(Carver& carve, std::uint32_t n, Groups<I>& g);
// The hash tables of the second (released after it), sized by the groups
// the first found.
template <class I>
void carve_class_tables(Carver& carve, std::uint32_t groups, Classes<I>& a, Classes<I>& p,
                        Groups<I>& g);

// First pass: the n candidates of mtm into groups.
template <class I>
void group_candidates(const Mtm& mtm, std::uint32_t n, Classes<I>& a, Classes<I>& p, Groups<I>& g);
// Second pass: the groups into classes, buckets and AP-buckets, and the
// members of each listed.
template <class I>
void classify_groups(Classes<I>& a, Classes<I>& p, Groups<I>& g);

}  // namespace mi
}  // namespace coil
