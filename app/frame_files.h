#pragma once
// The files `render` and `perceive` write for one frame: color.png, depth.png (uint16 mm),
// segmentation.png, segmentation_ids.png (uint16 geom id + 1) and camera.json.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "perception/rgbd_frame.h"
#include "sim/mujoco/world.h"

namespace handover::cli {

// Creates `dir` if needed; throws UsageError if it cannot.
void makeOutputDir(const std::filesystem::path& dir);
using FileSet = std::vector<std::pair<std::filesystem::path, std::string>>;  // for writeWholeSet
// The frame's files in `dir`; `geom_names` name the segmentation's ids in camera.json.
FileSet frameFiles(const RgbdFrame& frame, const std::vector<std::string>& geom_names, const std::filesystem::path& dir);
std::vector<std::string> geomNames(const World& world);

}  // namespace handover::cli
