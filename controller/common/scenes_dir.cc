#include "controller/common/scenes_dir.h"

#include <cstdlib>

#ifndef HANDOVER_DEFAULT_SCENES_DIR
#error "HANDOVER_DEFAULT_SCENES_DIR must be defined by the build"
#endif

namespace handover {

std::string scenesDir() {
  const char* env = std::getenv("HANDOVER_SCENES_DIR");
  return env && *env ? env : HANDOVER_DEFAULT_SCENES_DIR;
}

std::string pandaUrdfPath(const std::string& scenes_dir) { return scenes_dir + "/panda/panda.urdf"; }

std::string collisionSpheresPath(const std::string& scenes_dir) { return scenes_dir + "/panda/collision_spheres.yaml"; }

}  // namespace handover
