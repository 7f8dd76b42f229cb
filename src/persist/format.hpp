// The constants of a model file (docs/FORMAT.md says what each byte is).
//
//   header   32 bytes: magic "COILMODL", format version, header bytes,
//            file bytes, section count, CRC-32C of the header's first 28
//   sections each: tag (4 ASCII bytes), flags, payload bytes, payload
//   trailer  CRC-32C of every byte before it
//
// Later parts append sections: a new tag with kOptional is skipped by a
// reader that does not know it; one without makes that reader refuse the
// file as needing a newer libcoil.  The format version changes only when
// a section that exists changes its layout.
#pragma once

#include <cstddef>
#include <cstdint>

namespace coil::persist {

constexpr unsigned char kMagic[8] = {'C', 'O', 'I', 'L', 'M', 'O', 'D', 'L'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kHeaderBytes = 32;
constexpr std::uint32_t kSectionHeaderBytes = 16;
constexpr std::uint32_t kTrailerBytes = 4;

// Section flags.
constexpr std::uint32_t kOptional = 1;  // a reader that does not know the tag skips it

// A tag's four ASCII bytes, as the little-endian u32 the file holds.
constexpr std::uint32_t tag(const char (&s)[5]) {
  return std::uint32_t(static_cast<unsigned char>(s[0])) |
         std::uint32_t(static_cast<unsigned char>(s[1])) << 8 |
         std::uint32_t(static_cast<unsigned char>(s[2])) << 16 |
         std::uint32_t(static_cast<unsigned char>(s[3])) << 24;
}

// The sections of format version 1, in the order they are written.
constexpr std::uint32_t kSchema = tag("SCHM");     // the channels
constexpr std::uint32_t kConfig = tag("CONF");     // the configuration
constexpr std::uint32_t kLearner = tag("LRNR");    // engine: clock, mode, RNG, held, act, stats
constexpr std::uint32_t kSegments = tag("SEGM");   // timeline and segmenter
constexpr std::uint32_t kStm = tag("STM_");        // short-term memory
constexpr std::uint32_t kMtm = tag("MTM_");        // medium-term memory
constexpr std::uint32_t kLtm = tag("LTM_");        // long-term memory
constexpr std::uint32_t kRelevance = tag("RELV");  // relevance tables
constexpr std::uint32_t kSections[] = {kSchema, kConfig, kLearner, kSegments,
                                       kStm,    kMtm,    kLtm,     kRelevance};
constexpr std::size_t kSectionCount = sizeof kSections / sizeof kSections[0];

// Optional sections (flag kOptional): what was appended to the first
// layout.  A libcoil that knows them reads them when present and takes the
// defaults when not (a file from before them); an older one skips them.
constexpr std::uint32_t kConfigAppended = tag("CNF2");   // coil_config.handback_below
constexpr std::uint32_t kLearnerAppended = tag("LRN2");  // last decision's confidence, counters
constexpr std::uint32_t kEpisode = tag("EPIS");       // episodic memory (COIL_RECURRENCE_EPISODIC)
constexpr std::uint32_t kMtmBatches = tag("MTMB");    // which candidates each A-event brought
constexpr std::uint32_t kTreeDecision = tag("LRN3");  // the last decision's SVII-A tree leaf
constexpr std::uint32_t kWithheld = tag("WHLD");      // the withheld actions of the last update
constexpr std::uint32_t kOptionalSections[] = {kConfigAppended, kLearnerAppended, kEpisode,
                                               kMtmBatches,     kTreeDecision,    kWithheld};
constexpr std::size_t kOptionalSectionCount =
    sizeof kOptionalSections / sizeof kOptionalSections[0];

}  // namespace coil::persist
