#pragma once
// Small helpers for building and merging MJCF documents with tinyxml2.
#include <tinyxml2.h>

#include <string>

#include "controller/common/types.h"

namespace handover::mjcf {

// Exact decimal text for doubles (round-trips), space separated.
std::string num(double v);
std::string vec(const Eigen::Vector3d& v);
std::string quat(const Eigen::Quaterniond& q);  // "w x y z"

// The first child element named `name`, created (appended) if there is none.
tinyxml2::XMLElement* section(tinyxml2::XMLElement* parent, const char* name);
// The element with tag `tag` and attribute name="name" anywhere below `root`, or nullptr.
tinyxml2::XMLElement* findNamed(tinyxml2::XMLElement* root, const char* tag, const std::string& name);

// Appends the contents of `fragment` (an MJCF document with a <mujoco> root) into `target`'s <mujoco>:
// children of worldbody, asset, default, contact, equality, tendon, actuator, sensor and keyframe are
// appended to the same section. Throws InputError for any other top-level element.
void merge(tinyxml2::XMLDocument& target, const tinyxml2::XMLDocument& fragment, const std::string& source);

std::string print(const tinyxml2::XMLDocument& doc);

}  // namespace handover::mjcf
