// Confidence calibration (issue 9, docs/ARENA.md "Confidence and handing
// back"): for every scored class of every trial where COIL decided, the
// decision's confidence (coil_decision.confidence) and whether it was the
// optimal action, in the first context.  Pooled over trials and tasks, the
// points make a reliability table: per confidence bin, how many decisions
// and the share that were right.  A well calibrated confidence has the share
// near the bin's mean confidence.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "scoring.hpp"

namespace arena {

struct CalibrationPoint {
  double confidence = 0;
  bool right = false;
};

// Task 1: right = the class's action under O1 or O2 (Table I's optimal
// policies).  Task 2 and Task 3: right = task2_correct / task3_correct.  A
// class without a decision gives no point (it has no confidence); a tie
// gives its decision's point.
void calibration_points1(const std::array<StateDecision, kTask1Classes>& by_class,
                         std::vector<CalibrationPoint>& out);
void calibration_points2(const Policy2& policy, std::vector<CalibrationPoint>& out);
void calibration_points3(const Policy3& policy, std::vector<CalibrationPoint>& out);

constexpr int kCalibrationBins = 10;  // [0, 0.1), ..., [0.9, 1]

struct CalibrationBin {
  int n = 0, right = 0;
  double confidence_sum = 0;
};

struct Calibration {
  std::array<CalibrationBin, kCalibrationBins> bins{};
  int n = 0, right = 0;
  double brier = 0;  // mean (confidence - right)^2
  void add(const std::vector<CalibrationPoint>& points);
};

// The table, one line a non-empty bin.
void print_calibration(std::FILE* out, const Calibration& c, const std::string& title);

// --calibration-svg FILE: the reliability diagram (share right against mean
// confidence per bin, the diagonal, the count beside each point).  false if
// the file cannot be written.
bool write_calibration_svg(const std::string& file, const Calibration& c, const std::string& title);

}  // namespace arena
