// Minimal libcoil through the C++ facade: watch the Task 1 demonstration
// (../demo/task1_demo.txt, or the file named by the first argument) with the
// defaults, print the learned policy: expected.txt, exactly.  Builds with or
// without exceptions.
#include <coil/coil.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

static int fail(const coil::Error& e) {
  std::fprintf(stderr, "%s: %s\n", e.name(), e.message.c_str());
  return 1;
}

int main(int argc, char** argv) {
  const char* kOutcome[] = {"none",   "matched", "repeated",    "no match",
                            "random", "held",    "handed back", "tree"};
  auto engine = coil::Engine::create({
      coil::ActionChannel("rotation", {-1, 0, 1}).rest(0),
      coil::ActionChannel("motion", {-1, 0, 1}).rest(0),
      coil::PerceptionChannel("bearing", {-1, 0, 1, 100}).role(coil::Role::kEvent).initial(100),
  });
  if (!engine) return fail(engine.error());

  std::ifstream demo(argc > 1 ? argv[1] : TASK1_DEMO);
  if (!demo) return std::perror("demonstration"), 1;
  for (std::string line; std::getline(demo, line);) {
    std::istringstream in(line);
    double t, v[3];
    if (!(in >> t >> v[0] >> v[1] >> v[2])) continue;  // a comment
    for (uint32_t c = 0; c < 3; ++c) {
      if (auto s = engine->push(c, v[c]); !s) return fail(s.error());
    }
    if (auto s = engine->step(t, nullptr); !s) return fail(s.error());
  }
  if (auto s = engine->set_mode(coil::Mode::kAct); !s) return fail(s.error());

  auto policy = engine->policy();
  if (!policy) return fail(policy.error());
  for (const coil::PolicyRow& row : policy->rows) {
    std::printf("bearing=%g -> rotation=%g motion=%g (%s, item %u, I=%.2f)\n", row.perception[0],
                row.actions[0], row.actions[1], kOutcome[static_cast<int>(row.outcome)],
                static_cast<unsigned>(row.item_id), row.mutual_information);
  }
  return 0;
}
