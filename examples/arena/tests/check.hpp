// What every arena test shares: CHECK records a failed condition and goes
// on, so that one run reports every broken check; checks_exit_status() ends
// main with their count.  Each test is one translation unit, hence the
// static counter.
#pragma once

#include <cstdio>
#include <cstdlib>

static int failures = 0;
#define CHECK(cond)                                                                 \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                                   \
    }                                                                               \
  } while (0)

// main's exit status: the number of failed checks on stderr, or "`name`:
// all checks passed" on stdout.
inline int checks_exit_status(const char* name) {
  if (failures) {
    std::fprintf(stderr, "%d check(s) failed\n", failures);
    return EXIT_FAILURE;
  }
  std::printf("%s: all checks passed\n", name);
  return EXIT_SUCCESS;
}
