#include "recording/attach.hpp"

#include <new>

#include "persist/model.hpp"
#include "recording/writer.hpp"

namespace coil::recording {

coil_status attach(Engine& e, coil_write_fn write, void* user, const char* fn) {
  ErrorText& err = e.error();
  if (e.recorder() != nullptr)
    return err.set(COIL_ERR_INVALID_ARGUMENT,
                   "{}: a recording is already running (coil_recording_stop ends it)", fn);
  void* block = persist::load_alloc(e.config().allocator, sizeof(Recorder));
  if (block == nullptr)
    return err.set(COIL_ERR_OUT_OF_MEMORY,
                   "{}: the allocator returned NULL for the recorder's {} bytes", fn,
                   sizeof(Recorder));
  Recorder* r = new (block) Recorder(write, user);
  if (coil_status s = r->header(e.channels(), err, fn)) {
    r->~Recorder();
    persist::load_free(e.config().allocator, block, sizeof(Recorder));
    return s;
  }
  e.attach_recorder(r);
  return COIL_OK;
}

coil_status stop(Engine& e, const char* fn) {
  Recorder* r = e.recorder();
  if (r == nullptr)
    return e.error().set(COIL_ERR_INVALID_ARGUMENT,
                         "{}: no recording is running (coil_recording_start begins one)", fn);
  const coil_status s = r->end(e.error(), fn);
  release(e);
  return s;
}

void release(Engine& e) {
  Recorder* r = e.recorder();
  if (r == nullptr) return;
  e.attach_recorder(nullptr);
  r->~Recorder();
  persist::load_free(e.config().allocator, r, sizeof(Recorder));
}

}  // namespace coil::recording
