#include "sim/mujoco/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>

namespace handover {

struct OsmesaContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
};

OsmesaContext::OsmesaContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  // llvmpipe renders in the calling thread unless told otherwise: its helper threads cost more in
  // hand-offs than they save at these sizes, and episodes already run one per core (640x360: 3.3 ms
  // single-threaded; 2 threads: 2.4 ms of the caller's time but more CPU in all). Read at Mesa's start.
  setenv("LP_NUM_THREADS", "0", 0);
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: could not create an off-screen GL context");
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.resize(static_cast<size_t>(width) * height * 4);
  makeCurrent();
}

OsmesaContext::~OsmesaContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OsmesaContext::makeCurrent() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height))
    throw std::runtime_error("OSMesa: could not make the context current");
}

}  // namespace handover
