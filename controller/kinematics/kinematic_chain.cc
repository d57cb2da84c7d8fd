#include "controller/kinematics/kinematic_chain.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>

#include "controller/common/input_error.h"

namespace handover {
namespace {

// Acceleration and jerk limits live in <motion_limits/> inside each joint (see scenes/panda/panda.urdf).
void readMotionLimits(const tinyxml2::XMLDocument& doc, const std::string& source,
                      const std::array<std::string, kDof>& joints, JointLimits& limits) {
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (int i = 0; i < kDof; ++i) {
    const tinyxml2::XMLElement* ml = nullptr;
    for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const char* name = j->Attribute("name");
      if (name && joints[i] == name) ml = j->FirstChildElement("motion_limits");
    }
    const std::string key = "joint '" + joints[i] + "'";
    if (!ml) throw InputError(source, key, "missing <motion_limits acceleration=... jerk=.../>");
    double acc = 0, jerk = 0;
    if (ml->QueryDoubleAttribute("acceleration", &acc) != tinyxml2::XML_SUCCESS || !(acc > 0))
      throw InputError(source, key, "<motion_limits> needs a positive 'acceleration'");
    if (ml->QueryDoubleAttribute("jerk", &jerk) != tinyxml2::XML_SUCCESS || !(jerk > 0))
      throw InputError(source, key, "<motion_limits> needs a positive 'jerk'");
    limits.ddq_max[i] = acc;
    limits.dddq_max[i] = jerk;
  }
}

Eigen::Matrix3d toMatrix(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

}  // namespace

KinematicChain KinematicChain::fromUrdfFile(const std::string& path, const std::string& base_link,
                                            const std::string& tip_link) {
  return fromUrdf(loadUrdfFile(path), base_link, tip_link);
}

KinematicChain KinematicChain::fromUrdf(const UrdfModel& urdf, const std::string& base_link,
                                        const std::string& tip_link) {
  const std::string& source = urdf.source;
  const std::shared_ptr<urdf::ModelInterface>& model = urdf.model;
  urdf::LinkConstSharedPtr tip = model->getLink(tip_link);
  if (!tip) throw InputError(source, "link '" + tip_link + "'", "no such link");
  if (!model->getLink(base_link)) throw InputError(source, "link '" + base_link + "'", "no such link");

  // Walk from the tip up to the base, then reverse.
  std::vector<urdf::LinkConstSharedPtr> links;
  for (urdf::LinkConstSharedPtr l = tip; l; l = l->getParent()) {
    links.push_back(l);
    if (l->name == base_link) break;
  }
  if (links.back()->name != base_link)
    throw InputError(source, "link '" + tip_link + "'", "is not below base link '" + base_link + "'");
  std::reverse(links.begin(), links.end());

  KinematicChain chain;
  Frame base;
  base.name = base_link;
  base.R_parent.setIdentity();
  base.p_parent.setZero();
  base.identity_parent = true;
  chain.frames_.push_back(base);

  int n_joints = 0;
  for (size_t i = 1; i < links.size(); ++i) {
    const urdf::JointSharedPtr& j = links[i]->parent_joint;
    const std::string key = "joint '" + j->name + "'";
    Frame f;
    f.name = links[i]->name;
    f.R_parent = toMatrix(j->parent_to_joint_origin_transform.rotation);
    const auto& p = j->parent_to_joint_origin_transform.position;
    f.p_parent = Eigen::Vector3d(p.x, p.y, p.z);
    f.identity_parent = f.R_parent == Eigen::Matrix3d::Identity();
    if (j->type == urdf::Joint::REVOLUTE) {
      if (n_joints == kDof) throw InputError(source, key, "more than 7 revolute joints between base and tip");
      Eigen::Vector3d a(j->axis.x, j->axis.y, j->axis.z);
      if (!(a.norm() > 0.5)) throw InputError(source, key, "joint axis must be a unit vector");
      a.normalize();
      if (!j->limits) throw InputError(source, key, "revolute joint without <limit>");
      f.joint = n_joints;
      f.axis = a;
      f.axis_outer = a * a.transpose();
      f.axis_cross << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
      f.axis_z = a == Eigen::Vector3d::UnitZ();
      chain.joint_names_[n_joints] = j->name;
      JointLimits& L = chain.limits_;
      L.q_min[n_joints] = j->limits->lower;
      L.q_max[n_joints] = j->limits->upper;
      L.dq_max[n_joints] = j->limits->velocity;
      L.tau_max[n_joints] = j->limits->effort;
      if (!(L.q_max[n_joints] > L.q_min[n_joints])) throw InputError(source, key, "limit upper must exceed lower");
      if (!(L.dq_max[n_joints] > 0) || !(L.tau_max[n_joints] > 0))
        throw InputError(source, key, "limit velocity and effort must be positive");
      ++n_joints;
    } else if (j->type != urdf::Joint::FIXED) {
      throw InputError(source, key, "only revolute and fixed joints may lie between base and tip");
    }
    chain.frames_.push_back(f);
  }
  if (n_joints != kDof)
    throw InputError(source, "", "chain '" + base_link + "' -> '" + tip_link + "' has " + std::to_string(n_joints) +
                                     " revolute joints, expected 7");
  tinyxml2::XMLDocument doc;
  doc.Parse(urdf.xml.c_str(), urdf.xml.size());  // parseUrdf() already checked it
  readMotionLimits(doc, source, chain.joint_names_, chain.limits_);
  return chain;
}

int KinematicChain::frameIndex(const std::string& link_name) const {
  for (int i = 0; i < numFrames(); ++i)
    if (frames_[i].name == link_name) return i;
  throw InputError("kinematic chain", "link '" + link_name + "'", "not on the chain");
}

namespace {

// From the parent's frame (R, p) to this frame's before its joint turns: the fixed transform.
inline void fixedStep(const KinematicChain::Frame& f, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  p += R * f.p_parent;
  if (!f.identity_parent) R = R * f.R_parent;
}

// The joint's turn by q (about local z: two columns mixed; else Rodrigues' formula).
inline void turn(const KinematicChain::Frame& f, double q, Eigen::Matrix3d& R) {
  const double s = std::sin(q), c = std::cos(q);
  if (f.axis_z) {
    const Eigen::Vector3d x = R.col(0), y = R.col(1);
    R.col(0) = c * x + s * y;
    R.col(1) = c * y - s * x;
  } else {
    R = R * (c * Eigen::Matrix3d::Identity() + s * f.axis_cross + (1 - c) * f.axis_outer);
  }
}

}  // namespace

void KinematicChain::forward(const Vec7& q, std::vector<Pose>& T) const {
  T.resize(frames_.size());
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    fixedStep(f, R, p);
    if (f.joint >= 0) turn(f, q[f.joint], R);
    T[i].linear() = R;
    T[i].translation() = p;
    T[i].makeAffine();
  }
}

Pose KinematicChain::tipPose(const Vec7& q) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const Frame& f : frames_) {
    fixedStep(f, R, p);
    if (f.joint >= 0) turn(f, q[f.joint], R);
  }
  Pose T;
  T.linear() = R;
  T.translation() = p;
  T.makeAffine();
  return T;
}

void KinematicChain::tipPoseJacobian(const Vec7& q, Pose& T_tip, Mat6x7& J) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, kDof> axes, origins;
  for (const Frame& f : frames_) {
    fixedStep(f, R, p);
    if (f.joint < 0) continue;
    axes.col(f.joint) = f.axis_z ? Eigen::Vector3d(R.col(2)) : Eigen::Vector3d(R * f.axis);  // its turn keeps both
    origins.col(f.joint) = p;
    turn(f, q[f.joint], R);
  }
  for (int j = 0; j < kDof; ++j) {
    J.block<3, 1>(0, j) = axes.col(j).cross(p - origins.col(j));
    J.block<3, 1>(3, j) = axes.col(j);
  }
  T_tip.linear() = R;
  T_tip.translation() = p;
  T_tip.makeAffine();
}

}  // namespace handover
