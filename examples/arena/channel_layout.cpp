#include "channel_layout.hpp"

#include <string>
#include <vector>

namespace arena {

namespace {

ChannelSpec distance_channel() {
  ChannelSpec c;
  c.name = "distance";
  c.kind = COIL_KIND_PERCEPTION;
  c.labels = {kDistWithin2, kDistWithin5, kDistWithin10, kDistFar, kDistNone};
  c.label_names = {"within 2 m", "2 to 5 m", "5 to 10 m", "beyond 10 m", "no item visible"};
  // The distance changes as the expert runs, not as something it reacts
  // to: a band change only splits P-segments.
  c.role = COIL_ROLE_SEGMENT;
  c.rest = kDistNone;
  c.scale = COIL_SCALE_ORDINAL;
  return c;
}

ChannelSpec line_of_fire_channel() {
  ChannelSpec c;
  c.name = "friend_in_line";
  c.kind = COIL_KIND_PERCEPTION;
  c.labels = {0.0, 1.0};
  c.label_names = {"line of fire clear", "friend in the line of fire"};
  c.role = COIL_ROLE_EVENT;  // the expert holds fire when it turns 1
  c.rest = 0.0;
  c.scale = COIL_SCALE_NOMINAL;
  return c;
}

void add_distractors(std::vector<ChannelSpec>& out, const DistractorParams& d) {
  for (int i = 0; i < d.count; ++i) {
    ChannelSpec c;
    c.name = distractor_name(i);
    c.kind = COIL_KIND_PERCEPTION;
    for (int l = 0; l < d.labels; ++l) c.labels.push_back(l);
    c.role = d.role;
    c.rest = 0.0;
    c.scale = COIL_SCALE_NOMINAL;
    out.push_back(std::move(c));
  }
}

}  // namespace

std::string distractor_name(int i) { return "distractor" + std::to_string(i); }

std::vector<ChannelSpec> task1_layout(const ChannelOptions& o) {
  std::vector<ChannelSpec> out = task1_channels();
  if (o.perception.distance) out.push_back(distance_channel());
  add_distractors(out, o.distractors);
  return out;
}

std::vector<ChannelSpec> task2_layout(const ChannelOptions& o) {
  std::vector<ChannelSpec> out = task2_channels();
  if (o.perception.line_of_fire) out.push_back(line_of_fire_channel());
  add_distractors(out, o.distractors);
  return out;
}

std::vector<ChannelSpec> task3_layout(const ChannelOptions& o) {
  std::vector<ChannelSpec> out = task3_channels();
  add_distractors(out, o.distractors);
  return out;
}

int max_distractors(int task, const PerceptionOptions& p) {
  ChannelOptions o;
  o.perception = p;
  const std::size_t n = task == 1   ? task1_layout(o).size()
                        : task == 2 ? task2_layout(o).size()
                                    : task3_layout(o).size();
  return kMaxCoilChannels - static_cast<int>(n);
}

std::vector<double> perception1(const Task1Labels& l, const PerceptionOptions& p,
                                const std::vector<double>& distractors) {
  std::vector<double> out = {l.bearing};
  if (p.distance) out.push_back(l.distance);
  out.insert(out.end(), distractors.begin(), distractors.end());
  return out;
}

std::vector<double> perception2(const Task2Labels& l, const PerceptionOptions& p,
                                const std::vector<double>& distractors) {
  std::vector<double> out = {l.bearing, l.affiliation};
  if (p.line_of_fire) out.push_back(l.friend_in_line);
  out.insert(out.end(), distractors.begin(), distractors.end());
  return out;
}

std::vector<double> perception3(const Task3Labels& l, const std::vector<double>& distractors) {
  std::vector<double> out = {l.bearing, l.kind};
  out.insert(out.end(), distractors.begin(), distractors.end());
  return out;
}

std::vector<double> channels1(const Task1Labels& l, const PerceptionOptions& p,
                              const std::vector<double>& distractors) {
  std::vector<double> out = {l.rotation, l.motion};
  const std::vector<double> per = perception1(l, p, distractors);
  out.insert(out.end(), per.begin(), per.end());
  return out;
}

std::vector<double> channels2(const Task2Labels& l, const PerceptionOptions& p,
                              const std::vector<double>& distractors) {
  std::vector<double> out = {l.rotation, l.firing};
  const std::vector<double> per = perception2(l, p, distractors);
  out.insert(out.end(), per.begin(), per.end());
  return out;
}

std::vector<double> channels3(const Task3Labels& l, const std::vector<double>& distractors) {
  std::vector<double> out = {l.rotation, l.motion, l.firing};
  const std::vector<double> per = perception3(l, distractors);
  out.insert(out.end(), per.begin(), per.end());
  return out;
}

}  // namespace arena
