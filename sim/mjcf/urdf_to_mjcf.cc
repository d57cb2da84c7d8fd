#include "sim/mjcf/urdf_to_mjcf.h"

#include "controller/common/input_error.h"
#include "sim/mjcf/mjcf_xml.h"

namespace handover {
namespace {

Eigen::Vector3d toVec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond toQuat(const urdf::Rotation& r) { return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized(); }

void setPose(tinyxml2::XMLElement* e, const urdf::Pose& pose) {
  e->SetAttribute("pos", mjcf::vec(toVec(pose.position)).c_str());
  e->SetAttribute("quat", mjcf::quat(toQuat(pose.rotation)).c_str());
}

void setShape(tinyxml2::XMLElement* g, const urdf::Geometry& geometry, const std::string& source,
              const std::string& link) {
  using G = urdf::Geometry;
  switch (geometry.type) {
    case G::BOX: {
      const auto& b = static_cast<const urdf::Box&>(geometry);
      g->SetAttribute("type", "box");
      g->SetAttribute("size", mjcf::vec(toVec(b.dim) / 2).c_str());
      return;
    }
    case G::SPHERE:
      g->SetAttribute("type", "sphere");
      g->SetAttribute("size", mjcf::num(static_cast<const urdf::Sphere&>(geometry).radius).c_str());
      return;
    case G::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      g->SetAttribute("type", "capsule");
      g->SetAttribute("size", (mjcf::num(c.radius) + " " + mjcf::num(c.length / 2)).c_str());
      return;
    }
    default:
      throw InputError(source, "link '" + link + "'", "mesh geometry is not supported; use box, sphere or cylinder");
  }
}

void appendLink(const UrdfModel& urdf, const urdf::LinkConstSharedPtr& link, tinyxml2::XMLElement* parent,
                tinyxml2::XMLElement* equality, bool root = false) {
  tinyxml2::XMLElement* body = parent->InsertNewChildElement("body");
  body->SetAttribute("name", link->name.c_str());
  if (const urdf::JointSharedPtr& j = root ? nullptr : link->parent_joint) {
    setPose(body, j->parent_to_joint_origin_transform);
    const std::string key = "joint '" + j->name + "'";
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC ||
        j->type == urdf::Joint::CONTINUOUS) {
      tinyxml2::XMLElement* joint = body->InsertNewChildElement("joint");
      joint->SetAttribute("name", j->name.c_str());
      joint->SetAttribute("type", j->type == urdf::Joint::PRISMATIC ? "slide" : "hinge");
      joint->SetAttribute("axis", mjcf::vec(toVec(j->axis)).c_str());
      if (j->type != urdf::Joint::CONTINUOUS) {
        if (!j->limits) throw InputError(urdf.source, key, "needs <limit>");
        joint->SetAttribute("range", (mjcf::num(j->limits->lower) + " " + mjcf::num(j->limits->upper)).c_str());
      }
      if (j->dynamics) {
        joint->SetAttribute("damping", mjcf::num(j->dynamics->damping).c_str());
        joint->SetAttribute("frictionloss", mjcf::num(j->dynamics->friction).c_str());
      }
      if (j->mimic) {
        tinyxml2::XMLElement* eq = equality->InsertNewChildElement("joint");
        eq->SetAttribute("name", ("mimic_" + j->name).c_str());
        eq->SetAttribute("joint1", j->name.c_str());
        eq->SetAttribute("joint2", j->mimic->joint_name.c_str());
        eq->SetAttribute("polycoef", (mjcf::num(j->mimic->offset) + " " + mjcf::num(j->mimic->multiplier) + " 0 0 0").c_str());
      }
    } else if (j->type != urdf::Joint::FIXED) {
      throw InputError(urdf.source, key, "only revolute, continuous, prismatic and fixed joints are supported");
    }
  }
  if (const urdf::InertialSharedPtr& in = link->inertial; in && in->mass > 0) {
    tinyxml2::XMLElement* e = body->InsertNewChildElement("inertial");
    // MJCF takes a full inertia in the body frame (no quat with it): rotate URDF's inertial frame into it.
    Eigen::Matrix3d I;
    I << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
    const Eigen::Matrix3d R = toQuat(in->origin.rotation).toRotationMatrix();
    const Eigen::Matrix3d Ib = R * I * R.transpose();
    e->SetAttribute("pos", mjcf::vec(toVec(in->origin.position)).c_str());
    e->SetAttribute("mass", mjcf::num(in->mass).c_str());
    e->SetAttribute("fullinertia", (mjcf::num(Ib(0, 0)) + " " + mjcf::num(Ib(1, 1)) + " " + mjcf::num(Ib(2, 2)) + " " +
                                    mjcf::num(Ib(0, 1)) + " " + mjcf::num(Ib(0, 2)) + " " + mjcf::num(Ib(1, 2))).c_str());
  }
  for (const urdf::VisualSharedPtr& v : link->visual_array) {
    tinyxml2::XMLElement* g = body->InsertNewChildElement("geom");
    setPose(g, v->origin);
    setShape(g, *v->geometry, urdf.source, link->name);
    g->SetAttribute("group", kVisualGroup);
    g->SetAttribute("contype", 0);
    g->SetAttribute("conaffinity", 0);
    g->SetAttribute("mass", 0);
    if (v->material) {
      const urdf::Color& c = v->material->color;
      g->SetAttribute("rgba", (mjcf::num(c.r) + " " + mjcf::num(c.g) + " " + mjcf::num(c.b) + " " + mjcf::num(c.a)).c_str());
    }
  }
  int n = 0;
  for (const urdf::CollisionSharedPtr& c : link->collision_array) {
    tinyxml2::XMLElement* g = body->InsertNewChildElement("geom");
    g->SetAttribute("name", (link->name + "_collision" + std::to_string(n++)).c_str());
    setPose(g, c->origin);
    setShape(g, *c->geometry, urdf.source, link->name);
    g->SetAttribute("group", kCollisionGroup);
    g->SetAttribute("mass", 0);
    g->SetAttribute("rgba", "0.8 0.3 0.3 0.4");
  }
  for (const urdf::LinkSharedPtr& child : link->child_links) appendLink(urdf, child, body, equality);
}

// URDF neighbours never collide with each other (as MoveIt treats adjacent links). MuJoCo filters only
// direct parents, and not at all where the parent is welded to the world or is a massless fixed link.
// Ancestors above `top` are not in the document.
void excludeNeighbours(const urdf::LinkConstSharedPtr& link, tinyxml2::XMLElement* contact, const urdf::LinkConstSharedPtr& top) {
  if (!link->collision_array.empty() && link != top) {
    urdf::LinkConstSharedPtr ancestor = link->getParent();
    while (ancestor && ancestor->collision_array.empty() && ancestor != top) ancestor = ancestor->getParent();
    if (ancestor && ancestor->collision_array.empty()) ancestor = nullptr;
    if (ancestor) {
      tinyxml2::XMLElement* e = contact->InsertNewChildElement("exclude");
      e->SetAttribute("body1", ancestor->name.c_str());
      e->SetAttribute("body2", link->name.c_str());
    }
  }
  for (const urdf::LinkSharedPtr& child : link->child_links) excludeNeighbours(child, contact, top);
}

}  // namespace

void appendUrdfRobot(const UrdfModel& urdf, tinyxml2::XMLDocument& doc, const std::string& root_link) {
  tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  if (!root) root = doc.InsertEndChild(doc.NewElement("mujoco"))->ToElement();
  // URDF angles are radians and its joints have ranges: the document must read them so (MJCF's default
  // unit is degrees, and ranges without autolimits are an error).
  tinyxml2::XMLElement* compiler = root->FirstChildElement("compiler");
  if (!compiler) compiler = root->InsertFirstChild(doc.NewElement("compiler"))->ToElement();
  const char* angle = compiler->Attribute("angle");
  if (!angle) compiler->SetAttribute("angle", "radian");
  else if (std::string(angle) != "radian")
    throw InputError(urdf.source, "MJCF <compiler angle>", std::string("is '") + angle + "'; URDF angles need 'radian'");
  if (!compiler->Attribute("autolimits")) compiler->SetAttribute("autolimits", "true");
  tinyxml2::XMLElement* worldbody = mjcf::section(root, "worldbody");
  tinyxml2::XMLElement* equality = mjcf::section(root, "equality");
  const urdf::LinkConstSharedPtr top = root_link.empty() ? urdf.model->getRoot() : urdf.model->getLink(root_link);
  if (!top) throw InputError(urdf.source, "link '" + root_link + "'", "no such link");
  appendLink(urdf, top, worldbody, equality, true);
  excludeNeighbours(top, mjcf::section(root, "contact"), top);
  if (!equality->FirstChildElement()) root->DeleteChild(equality);
}

}  // namespace handover
