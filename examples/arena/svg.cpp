#include "svg.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace arena {

namespace {

constexpr double kScale = 30.0;   // pixels per metre
constexpr double kMargin = 20.0;  // pixels

struct Panel {
  double ox, oy;  // pixel origin of the cavern's top-left corner
  double h;       // cavern height, m
  double px(double x) const { return ox + x * kScale; }
  double py(double y) const { return oy + (h - y) * kScale; }
};

void polyline(std::FILE* f, const Panel& p, const std::vector<Vec2>& pts, const char* colour,
              const char* dash, double width) {
  if (pts.size() < 2) return;
  std::fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\"%s points=\"", colour,
               width, dash);
  for (const Vec2& v : pts) std::fprintf(f, "%.1f,%.1f ", p.px(v.x), p.py(v.y));
  std::fprintf(f, "\"/>\n");
  std::fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>\n", p.px(pts.front().x),
               p.py(pts.front().y), colour);
}

void targets(std::FILE* f, const Panel& p, const std::vector<Vec2>& pos,
             const std::vector<int>& team) {
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const char* fill = team[i] == 0 ? "#2a9d4b" : (team[i] == 1 ? "#3070d0" : "#d03030");
    std::fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" opacity=\"0.8\"/>\n",
                 p.px(pos[i].x), p.py(pos[i].y), team[i] == 0 ? 7.0 : 6.0, fill);
  }
}

void cavern(std::FILE* f, const Panel& p, const WorldParams& w, const char* label) {
  std::fprintf(f,
               "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#f7f4ee\" "
               "stroke=\"#333\" stroke-width=\"2\"/>\n",
               p.ox, p.oy, w.width * kScale, w.height * kScale);
  std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"14\">%s</text>\n", p.ox, p.oy - 6.0,
               label);
}

}  // namespace

bool write_svg(const std::string& file, const WorldParams& w, const Paths& paths, int task,
               const std::string& title) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return false;
  const double pw = w.width * kScale, ph = w.height * kScale;
  const double width = 3 * kMargin + 2 * pw, height = 2 * kMargin + ph + 90;
  std::fprintf(f,
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "font-family=\"sans-serif\">\n",
               width, height);
  std::fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
  Panel left{kMargin, kMargin + 10, w.height};
  Panel right{2 * kMargin + pw, kMargin + 10, w.height};
  cavern(f, left, w,
         task == 1   ? "Task 1: demonstration (libcoil observing)"
         : task == 2 ? "Task 2: demonstration (libcoil observing)"
                     : "Task 3: demonstration (libcoil observing)");
  cavern(f, right, w, "acting alone, fresh world");
  targets(f, left, paths.targets_start, paths.target_team);
  targets(f, right, paths.act_targets_start.empty() ? paths.targets_start : paths.act_targets_start,
          paths.act_targets_start.empty() ? paths.target_team : paths.act_target_team);
  for (const Vec2& h : paths.shots_hit) {
    std::fprintf(f,
                 "<path d=\"M%.1f %.1f l6 6 m-6 0 l6 -6\" stroke=\"#000\" stroke-width=\"1\" "
                 "transform=\"translate(-3 -3)\"/>\n",
                 left.px(h.x), left.py(h.y));
  }
  polyline(f, left, paths.imitator, "#3070d0", " stroke-dasharray=\"5 3\"", 1.5);
  polyline(f, left, paths.expert, "#111", "", 2.0);
  polyline(f, right, paths.expert_acting, "#888", " stroke-dasharray=\"4 3\"", 1.5);
  polyline(f, right, paths.acting, "#e07000", "", 2.0);
  const double ly = kMargin + 10 + ph + 24;
  std::fprintf(f,
               "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">black: expert; blue dashed: imitator "
               "following; orange: imitator acting alone; grey dashed: expert alone in the same "
               "world; dots mark starts</text>\n",
               kMargin, ly);
  std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">%s</text>\n", kMargin, ly + 20,
               task == 1 ? "green: health vials"
               : task == 2
                   ? "blue: friends, red: enemies (at the start); x: hits"
                   : "green: health vials; blue: friends, red: enemies (at the start); x: hits");
  std::string t;
  for (char c : title) {
    if (c == '<')
      t += "&lt;";
    else if (c == '>')
      t += "&gt;";
    else if (c == '&')
      t += "&amp;";
    else
      t += c;
  }
  std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">%s</text>\n", kMargin, ly + 40,
               t.c_str());
  std::fprintf(f, "</svg>\n");
  return std::fclose(f) == 0;
}

bool write_dump(const std::string& file, const Paths& p, const std::string& title) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "# %s\n# t", title.c_str());
  for (const std::string& c : p.channels) std::fprintf(f, " %s", c.c_str());
  std::fprintf(f, "\n");
  for (const auto& row : p.ticks) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      std::fprintf(f, i == 0 ? "%.1f" : " %g", row[i]);
    }
    std::fprintf(f, "\n");
  }
  return std::fclose(f) == 0;
}

}  // namespace arena
