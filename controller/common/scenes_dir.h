#pragma once
// Where the project's data lives (robot description, objects, scenarios, configuration).
#include <string>

namespace handover {

// The scenes/ folder: $HANDOVER_SCENES_DIR if set, else the source tree's scenes/ (set at build time).
std::string scenesDir();
std::string pandaUrdfPath(const std::string& scenes_dir);
std::string collisionSpheresPath(const std::string& scenes_dir);

}  // namespace handover
