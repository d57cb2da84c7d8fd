#pragma once
// The files `render` and `perceive` write for one frame: color.png, depth.png (uint16 mm),
// segmentation.png, segmentation_ids.png (uint16 geom id + 1) and camera.json.
#include <filesystem>

#include "perception/rgbd_frame.h"
#include "sim/mujoco/world.h"

namespace handover::cli {

// Creates `dir` if needed; throws UsageError if it cannot.
void makeOutputDir(const std::filesystem::path& dir);
void writeFrameFiles(const RgbdFrame& frame, const World& world, const std::filesystem::path& dir);

}  // namespace handover::cli
