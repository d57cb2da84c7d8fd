#pragma once
// A headless OpenGL context (software rendering through OSMesa): no display, no GPU.
#include <memory>
#include <vector>

namespace handover {

class OsmesaContext {
 public:
  // Sized for off-screen rendering up to width x height. Throws std::runtime_error if OSMesa fails.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  // Makes this context current on the calling thread.
  void makeCurrent();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handover
