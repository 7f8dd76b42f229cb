// The calibration table (calibration.hpp) on hand-made decisions: which
// classes give a point and whether each is right, the bins, the Brier
// score, and the SVG written.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "calibration.hpp"
#include "check.hpp"

using namespace arena;

namespace {

StateDecision decided(double rot, double second, double confidence) {
  StateDecision d;
  d.best.decided = true;
  d.best.actions = {rot, second};
  d.confidence = confidence;
  return d;
}

void test_task1_points() {
  // O1's policy except "none", where it moves (wrong under O1 and O2),
  // and item ACW undecided (no point).
  std::array<StateDecision, kTask1Classes> p = {StateDecision{}, decided(0, 1, 0.9),
                                                decided(1, 0, 0.8), decided(0, 1, 0.3)};
  std::vector<CalibrationPoint> pts;
  calibration_points1(p, pts);
  CHECK(pts.size() == 3);
  CHECK(pts.size() == 3 && pts[0].right && pts[1].right && !pts[2].right);
  CHECK(pts.size() == 3 && pts[0].confidence == 0.9 && pts[2].confidence == 0.3);
  // Either search direction is right with nothing in view (O1 or O2).
  p[3] = decided(-1, 0, 0.5);
  pts.clear();
  calibration_points1(p, pts);
  CHECK(pts.size() == 3 && pts[2].right);
}

void test_bins_and_brier() {
  Calibration c;
  c.add({{0.05, false}, {0.95, true}, {0.95, false}, {1.0, true}, {0.45, true}});
  CHECK(c.n == 5 && c.right == 3);
  CHECK(c.bins[0].n == 1 && c.bins[0].right == 0);
  CHECK(c.bins[4].n == 1 && c.bins[4].right == 1);
  CHECK(c.bins[9].n == 3 && c.bins[9].right == 2);  // 1.0 goes in the last bin
  CHECK(std::fabs(c.bins[9].confidence_sum - 2.9) < 1e-12);
  const double brier = (0.05 * 0.05 + 0.05 * 0.05 + 0.95 * 0.95 + 0.0 + 0.55 * 0.55) / 5.0;
  CHECK(std::fabs(c.brier - brier) < 1e-12);
}

void test_svg() {
  Calibration c;
  c.add({{0.25, true}, {0.75, false}});
  const std::string file = "arena_test_calibration.svg";
  CHECK(write_calibration_svg(file, c, "title"));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  CHECK(s.find("<svg") == 0 && s.find("</svg>") != std::string::npos);
  CHECK(s.find("2 decisions, 50.0% right") != std::string::npos);
  std::remove(file.c_str());
  CHECK(!write_calibration_svg("/nonexistent-dir/x.svg", c, "title"));
}

}  // namespace

int main() {
  test_task1_points();
  test_bins_and_brier();
  test_svg();
  return checks_exit_status("arena calibration");
}
