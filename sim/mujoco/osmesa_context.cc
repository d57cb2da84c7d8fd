#include "sim/mujoco/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

namespace handover {

struct OsmesaContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
};

OsmesaContext::OsmesaContext(int width, int height) : impl_(std::make_unique<Impl>()) {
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
