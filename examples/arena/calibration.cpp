#include "calibration.hpp"

#include <cmath>

namespace arena {

namespace {

void add_point(const StateDecision& d, bool right, std::vector<CalibrationPoint>& out) {
  if (!d.best.decided) return;
  out.push_back({d.confidence, right});
}

}  // namespace

void calibration_points1(const std::array<StateDecision, kTask1Classes>& by_class,
                         std::vector<CalibrationPoint>& out) {
  for (int i = 0; i < kTask1Classes; ++i) {
    const StateDecision& d = by_class[static_cast<std::size_t>(i)];
    const Act1 a = classify1(d.best);
    const bool right = a == table1()[0][static_cast<std::size_t>(i)] ||
                       a == table1()[1][static_cast<std::size_t>(i)];
    add_point(d, right, out);
  }
}

void calibration_points2(const Policy2& policy, std::vector<CalibrationPoint>& out) {
  const auto& classes = task2_classes();
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const StateDecision& d = policy[static_cast<std::size_t>(classes[k].bearing)]
                                   [static_cast<std::size_t>(classes[k].affiliation)];
    add_point(d, task2_correct(static_cast<int>(k), d.best), out);
  }
}

void calibration_points3(const Policy3& policy, std::vector<CalibrationPoint>& out) {
  const auto& classes = task3_classes();
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const StateDecision& d = policy[static_cast<std::size_t>(classes[k].bearing)]
                                   [static_cast<std::size_t>(classes[k].kind)];
    add_point(d, task3_correct(static_cast<int>(k), d.best), out);
  }
}

void Calibration::add(const std::vector<CalibrationPoint>& points) {
  for (const CalibrationPoint& p : points) {
    int b = static_cast<int>(p.confidence * kCalibrationBins);
    if (b < 0) b = 0;
    if (b >= kCalibrationBins) b = kCalibrationBins - 1;
    CalibrationBin& bin = bins[static_cast<std::size_t>(b)];
    ++bin.n;
    bin.right += p.right ? 1 : 0;
    bin.confidence_sum += p.confidence;
    const double miss = p.confidence - (p.right ? 1.0 : 0.0);
    brier = (brier * n + miss * miss) / (n + 1);
    ++n;
    right += p.right ? 1 : 0;
  }
}

void print_calibration(std::FILE* out, const Calibration& c, const std::string& title) {
  std::fprintf(out, "%s\n", title.c_str());
  std::fprintf(out, "confidence   decisions   mean confidence   right\n");
  for (int b = 0; b < kCalibrationBins; ++b) {
    const CalibrationBin& bin = c.bins[static_cast<std::size_t>(b)];
    if (bin.n == 0) continue;
    std::fprintf(out, "%.1f-%.1f     %9d   %15.3f   %4.1f%%\n", b / 10.0, (b + 1) / 10.0, bin.n,
                 bin.confidence_sum / bin.n, 100.0 * bin.right / bin.n);
  }
  std::fprintf(out, "all          %9d   right %.1f%%, Brier score %.3f\n", c.n,
               c.n > 0 ? 100.0 * c.right / c.n : 0.0, c.brier);
}

bool write_calibration_svg(const std::string& file, const Calibration& c,
                           const std::string& title) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) return false;
  // A 400 x 400 plot area with a 60-pixel margin.
  const double m = 60, s = 400;
  auto x = [&](double v) { return m + v * s; };
  auto y = [&](double v) { return m + (1.0 - v) * s; };
  std::fprintf(f,
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" "
               "font-family=\"sans-serif\" font-size=\"12\">\n",
               2 * m + s, 2 * m + s + 20);
  std::fprintf(f, "<rect x=\"0\" y=\"0\" width=\"%g\" height=\"%g\" fill=\"white\"/>\n", 2 * m + s,
               2 * m + s + 20);
  std::fprintf(f,
               "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" "
               "stroke=\"#888\"/>\n",
               m, m, s, s);
  for (int i = 0; i <= 10; ++i) {
    const double v = i / 10.0;
    std::fprintf(f,
                 "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#eee\"/>"
                 "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%.1f</text>"
                 "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%.1f</text>\n",
                 x(v), y(0), x(v), y(1), x(v), y(0) + 16, v, x(0) - 6, y(v) + 4, v);
  }
  std::fprintf(f,
               "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#999\" "
               "stroke-dasharray=\"4 4\"/>\n",
               x(0), y(0), x(1), y(1));
  std::fprintf(f,
               "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">confidence (mean per bin)</text>\n",
               x(0.5), y(0) + 36);
  std::fprintf(f,
               "<text transform=\"translate(%g %g) rotate(-90)\" text-anchor=\"middle\">share of "
               "decisions right</text>\n",
               x(0) - 40, y(0.5));
  std::fprintf(f, "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%s</text>\n", x(0.5), m - 24,
               title.c_str());
  std::string path;
  for (int b = 0; b < kCalibrationBins; ++b) {
    const CalibrationBin& bin = c.bins[static_cast<std::size_t>(b)];
    if (bin.n == 0) continue;
    const double cx = x(bin.confidence_sum / bin.n), cy = y(double(bin.right) / bin.n);
    const double r = 3.0 + 9.0 * std::sqrt(double(bin.n) / (c.n > 0 ? c.n : 1));
    path += (path.empty() ? "M" : " L") + std::to_string(cx) + " " + std::to_string(cy);
    std::fprintf(f,
                 "<circle cx=\"%g\" cy=\"%g\" r=\"%g\" fill=\"#1f77b4\" fill-opacity=\"0.6\"/>"
                 "<text x=\"%g\" y=\"%g\">%d</text>\n",
                 cx, cy, r, cx + r + 2, cy - 2, bin.n);
  }
  if (!path.empty())
    std::fprintf(f, "<path d=\"%s\" fill=\"none\" stroke=\"#1f77b4\"/>\n", path.c_str());
  std::fprintf(f,
               "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%d decisions, %.1f%% right, Brier "
               "%.3f</text>\n",
               x(0.5), y(0) + 56, c.n, c.n > 0 ? 100.0 * c.right / c.n : 0.0, c.brier);
  std::fprintf(f, "</svg>\n");
  return std::fclose(f) == 0;
}

}  // namespace arena
