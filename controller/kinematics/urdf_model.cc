#include "controller/kinematics/urdf_model.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>

#include "controller/common/input_error.h"

namespace handover {

UrdfModel loadUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseUrdf(ss.str(), path);
}

UrdfModel parseUrdf(const std::string& xml, const std::string& source) {
  // tinyxml2 first: it reports where the XML is broken, which urdfdom does not.
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(source, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorStr());
  if (!doc.FirstChildElement("robot")) throw InputError(source, "", "no <robot> root element");
  UrdfModel out{source, xml, urdf::parseURDF(xml)};
  if (!out.model) throw InputError(source, "", "urdfdom rejected the model (its reason is printed above)");
  return out;
}

}  // namespace handover
