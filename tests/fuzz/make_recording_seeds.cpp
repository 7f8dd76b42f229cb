// Writes the seed corpus of fuzz_recording (corpus/fuzz_recording/):
// recordings as text (docs/FORMAT.md "Recorded demonstrations"), written
// by hand here rather than by the library, so that CI can compare the
// committed seeds with this program's output whatever the learner does.
// Usage: coil_fuzz_recording_seeds <corpus dir>.
#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace {

bool write(const std::string& dir, const char* name, const std::string& text) {
  const std::string path = dir + "/fuzz_recording/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    return false;
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = std::fclose(f) == 0 && ok;
  return ok;
}

std::uint32_t next(std::uint64_t* s, std::uint32_t lo, std::uint32_t hi) {
  *s = *s * 6364136223846793005ull + 1442695040888963407ull;
  return lo + static_cast<std::uint32_t>((*s >> 33) % (hi - lo + 1));
}

const char kTask1Header[] =
    "coil-recording 1\n"
    "channels 3\n"
    "channel \"rotation\" kind action role event scale ordinal snap 0 weight 1 rest 0 labels 3\n"
    "label -1 \"anticlockwise\"\nlabel 0 \"none\"\nlabel 1 \"clockwise\"\n"
    "channel \"motion\" kind action role event scale ordinal snap 0 weight 1 rest 0 labels 3\n"
    "label -1\nlabel 0\nlabel 1\n"
    "channel \"bearing\" kind perception role event scale nominal snap 0 weight 1 rest 100 "
    "labels 4\n"
    "label -1\nlabel 0\nlabel 1\nlabel 100\n"
    "ticks\n";

// A Task-1-like expert at 10 Hz: search clockwise, turn toward the vial,
// move forward to it; a clock restart half way.
std::string task1(unsigned episodes) {
  std::string t = kTask1Header;
  std::uint64_t s = 17;
  unsigned tick = 0;
  const auto hold = [&](int rot, int mot, int bearing, unsigned n) {
    for (unsigned k = 0; k < n; ++k, ++tick) {
      char line[64];
      std::snprintf(line, sizeof line, "%u.%u %d %d %d\n", tick / 10, tick % 10, rot, mot, bearing);
      t += line;
    }
  };
  for (unsigned e = 0; e < episodes; ++e) {
    if (e == episodes / 2) {
      t += "reset\n";
      tick = 0;
    }
    const int side = e % 3 == 1 ? -1 : 1;
    hold(1, 0, 100, next(&s, 8, 15));
    hold(side == 1 ? 1 : -1, 0, side, next(&s, 3, 6));
    hold(0, 1, 0, next(&s, 8, 12));
  }
  return t + "end\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus dir>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  ::mkdir((dir + "/fuzz_recording").c_str(), 0777);  // may exist already
  bool ok = true;
  ok &= write(dir, "task1_demo.rec", task1(12));
  ok &= write(dir, "task1_short.rec", std::string(kTask1Header) + "0 1 0 100\n0.1 1 0 1\nend\n");
  ok &= write(dir, "unusual_labels.rec",
              "coil-recording 1\r\n"
              "# comments, blank lines, tabs and CRLF line ends\r\n"
              "\r\n"
              "channels 3\r\n"
              "channel \"act, \\\"one\\\"\" kind action role event scale ordinal snap 0 weight "
              "0.30000000000000004 rest -0 labels 4\r\n"
              "label -0 \"minus zero\"\r\n"
              "label 1e-300 \"caf\xc3\xa9, cr\xc3\xa8me\"\r\n"
              "label 1.7976931348623157e+308 \"back\\\\slash\\x09tab\"\r\n"
              "label 5e-324 \"\xe6\x97\xa5\xe6\x9c\xac \xf0\x9f\x98\x80\"\r\n"
              "channel \"two\" kind action role segment scale nominal snap 1 weight 2 rest 0 "
              "labels 2\r\n"
              "label 0\r\nlabel 1\r\n"
              "channel \"p \xce\xbb\" kind perception role segment scale nominal snap 1 weight "
              "1e-300 rest -1.7976931348623157e+308 labels 3\r\n"
              "label -1.7976931348623157e+308\r\nlabel 0.1\r\nlabel 2.5\r\n"
              "ticks\r\n"
              "-1e+300 -0 0 0.1\r\n"
              "\t0.1   1e-300 1 2.5  \r\n"
              "0.30000000000000004 1.7976931348623157e308 0 -1.7976931348623157e+308\r\n"
              "reset\r\n"
              "-5 5e-324 1 0.1\r\n"
              "end\r\n");
  ok &= write(dir, "task2_names.rec",
              "coil-recording 1\n"
              "channels 4\n"
              "channel \"rotation\" kind action role event scale ordinal snap 0 weight 1 rest 0 "
              "labels 3\n"
              "label -1\nlabel 0\nlabel 1\n"
              "channel \"firing\" kind action role event scale ordinal snap 0 weight 1 rest 0 "
              "labels 2\n"
              "label 0 \"holding\"\nlabel 1 \"firing\"\n"
              "channel \"affiliation\" kind perception role event scale nominal snap 0 weight 1 "
              "rest 0 labels 3\n"
              "label 0 \"none\"\nlabel 1 \"friend\"\nlabel 2 \"enemy\"\n"
              "channel \"bearing\" kind perception role segment scale ordinal snap 1 weight 1 "
              "rest 100 labels 4\n"
              "label -1\nlabel 0\nlabel 1\nlabel 100\n"
              "ticks\n"
              "0 0 0 0 100\n0.1 0 0 2 1\n0.2 1 0 2 1\n0.3 0 0 2 0\n0.4 0 1 2 0\n"
              "0.5 0 0 0 100\nreset\n0 0 0 1 -1\n0.1 -1 0 1 -1\n0.2 1 0 1 0\nend\n");
  ok &= write(dir, "cut_short.rec", std::string(kTask1Header) + "0 1 0 100\n0.1 1 0");
  return ok ? 0 : 1;
}
