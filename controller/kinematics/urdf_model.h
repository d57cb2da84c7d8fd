#pragma once
// A URDF parsed by urdfdom, with its text kept for the project's own extensions (<motion_limits>).
#include <urdf_model/model.h>

#include <memory>

#include <string>

namespace handover {

struct UrdfModel {
  std::string source;  // file path or a name for errors
  std::string xml;
  std::shared_ptr<urdf::ModelInterface> model;
};

// Throws InputError naming the file and the problem: missing file, malformed XML, rejected by urdfdom.
UrdfModel loadUrdfFile(const std::string& path);
UrdfModel parseUrdf(const std::string& xml, const std::string& source);

}  // namespace handover
