#include "demo_reader.hpp"

#include <sys/stat.h>

#include <memory>

#include "errors.hpp"
#include "progress.hpp"

namespace coil_tool {

std::vector<coil_channel_def> DemoTicks::defs() {
  std::vector<coil_channel_def> out;
  for (DemoChannel& c : channels) {
    coil_channel_def d = c.def;
    d.name = c.name.c_str();
    d.labels = c.labels.data();
    c.label_name_ptrs.clear();
    for (const std::string& n : c.label_names) c.label_name_ptrs.push_back(n.c_str());
    d.label_names = c.label_names.empty() ? nullptr : c.label_name_ptrs.data();
    out.push_back(d);
  }
  return out;
}

namespace {

struct ReaderCloser {
  void operator()(coil_recording_reader* r) const { coil_recording_reader_close(r); }
};

int exit_code_of_reading(coil_status st) {
  if (st == COIL_ERR_IO) return kExitIo;
  if (st == COIL_ERR_BAD_RECORDING || st == COIL_ERR_RECORDING_SCHEMA) return kExitBadFile;
  return -1;
}

}  // namespace

DemoTicks read_demo(const std::string& path, bool progress) {
  DemoTicks demo;
  demo.path = path;
  coil_recording_reader* raw = nullptr;
  coil_status st = coil_recording_reader_open_file(path.c_str(), nullptr, &raw);
  if (st != COIL_OK) fail_with(st, nullptr, path, exit_code_of_reading(st));
  std::unique_ptr<coil_recording_reader, ReaderCloser> reader(raw);

  std::uint32_t count = 0;
  if ((st = coil_recording_reader_channel_count(reader.get(), &count)) != COIL_OK)
    fail_with(st, nullptr, path, exit_code_of_reading(st));
  for (std::uint32_t i = 0; i < count; ++i) {
    coil_channel_def d;
    coil_channel_def_init(&d, sizeof d);
    if ((st = coil_recording_reader_get_channel(reader.get(), i, &d)) != COIL_OK)
      fail_with(st, nullptr, path, exit_code_of_reading(st));
    DemoChannel c;
    c.def = d;
    c.name = d.name;
    c.labels.assign(d.labels, d.labels + d.label_count);
    if (d.label_names) {
      for (std::uint32_t l = 0; l < d.label_count; ++l)
        c.label_names.emplace_back(d.label_names[l]);
    }
    demo.channels.push_back(std::move(c));
  }

  struct stat info {};
  const std::uint64_t file_bytes =
      stat(path.c_str(), &info) == 0 ? static_cast<std::uint64_t>(info.st_size) : 0;
  Progress bar("reading " + path, file_bytes, progress && file_bytes > (1u << 20), "bytes");
  std::vector<double> values(count);
  for (;;) {
    std::int32_t kind = 0;
    double t = 0;
    std::uint32_t got = 0;
    st = coil_recording_reader_next(reader.get(), &kind, &t, values.data(), count, &got);
    if (st != COIL_OK) fail_with(st, nullptr, path, exit_code_of_reading(st));
    if (kind == COIL_RECORDING_END) break;
    if (kind == COIL_RECORDING_CLOCK_RESET) {
      demo.clock_resets.push_back(demo.times.size());
      continue;
    }
    demo.times.push_back(t);
    demo.values.push_back(values);
    if ((demo.times.size() & 1023) == 0) {
      std::uint64_t bytes = 0;
      coil_recording_reader_get_position(reader.get(), nullptr, &bytes);
      bar.update(bytes);
    }
  }
  return demo;
}

}  // namespace coil_tool
