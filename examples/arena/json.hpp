// A machine-readable summary of a run (--json).  Task 1: mean_correct,
// fully_correct, histogram, per-tactic rows, the peer's, acting figures and
// per-trial rows; Task 2: good, safe, trigger_happy, bad, mean_correct and
// the same; Task 3: mean_correct, per class, the same.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "experiment.hpp"
#include "report.hpp"

namespace arena {

// A minimal streaming JSON writer: deterministic number formatting, proper
// string escaping, commas handled.
class JsonWriter {
 public:
  explicit JsonWriter(std::FILE* out) : out_(out) {}
  void begin_object(const char* key = nullptr);
  void end_object();
  void begin_array(const char* key = nullptr);
  void end_array();
  void field(const char* key, double v);
  void field(const char* key, int v);
  void field(const char* key, const std::string& v);
  void value(const std::string& v);
  void value(double v);

 private:
  void sep(const char* key);
  void str(const std::string& s);
  // A number as JSON has it: %.10g, or null where it is not finite.
  void number(double v);
  // An object's or an array's brackets; only the outermost object ends
  // the line after it.
  void open(const char* key, char bracket);
  void close(char bracket);
  std::FILE* out_;
  std::vector<bool> first_{true};
  int depth_ = 0;
};

void write_json(std::FILE* out, const RunInfo& info, const coil_config& config,
                const std::vector<Trial1>* t1, const std::vector<Trial2>* t2,
                const std::vector<Trial3>* t3 = nullptr);

}  // namespace arena
