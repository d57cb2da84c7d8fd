#include "sim/mjcf/mjcf_xml.h"

#include <cstdio>
#include <cstring>

#include "controller/common/input_error.h"

namespace handover::mjcf {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

tinyxml2::XMLElement* section(tinyxml2::XMLElement* parent, const char* name) {
  tinyxml2::XMLElement* e = parent->FirstChildElement(name);
  if (!e) e = parent->InsertNewChildElement(name);
  return e;
}

tinyxml2::XMLElement* findNamed(tinyxml2::XMLElement* root, const char* tag, const std::string& name) {
  for (tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* n = e->Attribute("name");
    if (std::strcmp(e->Name(), tag) == 0 && n && name == n) return e;
    if (tinyxml2::XMLElement* found = findNamed(e, tag, name)) return found;
  }
  return nullptr;
}

void merge(tinyxml2::XMLDocument& target, const tinyxml2::XMLDocument& fragment, const std::string& source) {
  static const char* kMergeable[] = {"worldbody", "asset",    "default", "contact", "equality",
                                     "tendon",    "actuator", "sensor",  "keyframe"};
  tinyxml2::XMLElement* dst_root = target.FirstChildElement("mujoco");
  const tinyxml2::XMLElement* src_root = fragment.FirstChildElement("mujoco");
  if (!dst_root) throw InputError("scene", "", "target document has no <mujoco> root");
  if (!src_root) throw InputError(source, "", "MJCF fragment has no <mujoco> root");
  for (const tinyxml2::XMLElement* sec = src_root->FirstChildElement(); sec; sec = sec->NextSiblingElement()) {
    bool ok = false;
    for (const char* name : kMergeable) ok = ok || std::strcmp(sec->Name(), name) == 0;
    if (!ok) throw InputError(source, std::string("<") + sec->Name() + ">", "cannot be merged into a scene");
    tinyxml2::XMLElement* dst = section(dst_root, sec->Name());
    for (const tinyxml2::XMLNode* child = sec->FirstChild(); child; child = child->NextSibling())
      dst->InsertEndChild(child->DeepClone(&target));
  }
}

std::string print(const tinyxml2::XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace handover::mjcf
