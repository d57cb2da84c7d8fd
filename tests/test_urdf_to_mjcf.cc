// urdf_to_mjcf: a URDF's links, joints, shapes and mimic joints as MJCF, compiled by MuJoCo, and what
// MJCF cannot take here refused naming the file and the element.
#include <gtest/gtest.h>

#include <tinyxml2.h>

#include "controller/common/input_error.h"
#include "sim/mjcf/urdf_to_mjcf.h"
#include "sim/mujoco/world.h"

namespace handover {
namespace {

// A base, an arm link on a revolute joint, a massless fixed link without collision, and two fingers
// (one mimicking the other) on prismatic joints.
const char* kUrdf = R"(<robot name="toy">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="arm">
    <inertial><origin xyz="0 0 0.2"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial>
    <visual><geometry><cylinder radius="0.03" length="0.4"/></geometry><material name="grey"><color rgba="0.5 0.5 0.5 1"/></material></visual>
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.04" length="0.4"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="finger_a">
    <inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <link name="finger_b">
    <inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="2.0" effort="10" velocity="1"/><dynamics damping="0.3" friction="0.1"/></joint>
  <joint name="mount" type="fixed"><parent link="arm"/><child link="flange"/><origin xyz="0 0 0.4"/></joint>
  <joint name="slide_a" type="prismatic"><parent link="flange"/><child link="finger_a"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.2"/></joint>
  <joint name="slide_b" type="prismatic"><parent link="flange"/><child link="finger_b"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.2"/><mimic joint="slide_a" multiplier="1" offset="0"/></joint>
</robot>)";

std::string mjcfOf(const std::string& urdf) {
  tinyxml2::XMLDocument doc;
  appendUrdfRobot(parseUrdf(urdf, "toy.urdf"), doc);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

TEST(UrdfToMjcf, LinksJointsShapesAndMimicCompileInMujoco) {
  const std::string xml = mjcfOf(kUrdf);
  const auto world = World::fromXml(xml, "toy");
  const mjModel* m = world->model();
  // Bodies keep their names; the fixed link is a welded body.
  for (const char* body : {"base", "arm", "flange", "finger_a", "finger_b"}) EXPECT_GE(mj_name2id(m, mjOBJ_BODY, body), 0) << body;
  const int shoulder = world->id(mjOBJ_JOINT, "shoulder");
  EXPECT_EQ(m->jnt_type[shoulder], mjJNT_HINGE);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * shoulder], -1.5);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * shoulder + 1], 2.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[shoulder]], 0.3);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[m->jnt_dofadr[shoulder]], 0.1);
  EXPECT_EQ(m->jnt_type[world->id(mjOBJ_JOINT, "slide_a")], mjJNT_SLIDE);
  EXPECT_EQ(m->nbody, 6);  // world + 5 links
  EXPECT_DOUBLE_EQ(m->body_mass[world->id(mjOBJ_BODY, "arm")], 1.5);
  // The collision cylinder is a capsule of its radius and half length, in the collision group.
  const int g = world->id(mjOBJ_GEOM, "arm_collision0");
  EXPECT_EQ(m->geom_type[g], mjGEOM_CAPSULE);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * g], 0.04);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * g + 1], 0.2);
  EXPECT_EQ(m->geom_group[g], kCollisionGroup);
  // Visuals do not collide.
  int visuals = 0;
  for (int i = 0; i < m->ngeom; ++i)
    if (m->geom_group[i] == kVisualGroup) {
      ++visuals;
      EXPECT_EQ(m->geom_contype[i], 0);
      EXPECT_EQ(m->geom_conaffinity[i], 0);
    }
  EXPECT_EQ(visuals, 1);
  // The mimic joint is a joint equality.
  ASSERT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);
}

TEST(UrdfToMjcf, EachLinkSkipsContactWithItsNearestCollidingAncestor) {
  const std::string xml = mjcfOf(kUrdf);
  // The fingers hang off the collision-free flange: their nearest colliding ancestor is the arm.
  for (const char* pair : {R"(body1="base" body2="arm")", R"(body1="arm" body2="finger_a")", R"(body1="arm" body2="finger_b")"})
    EXPECT_NE(xml.find(pair), std::string::npos) << pair << "\n" << xml;
  EXPECT_EQ(xml.find(R"(body2="flange")"), std::string::npos);  // nothing to exclude: it does not collide
  // The fingers may touch each other.
  EXPECT_EQ(xml.find(R"(body1="finger_a" body2="finger_b")"), std::string::npos);
}

TEST(UrdfToMjcf, WhatMjcfCannotTakeHereIsRefusedNamingFileAndElement) {
  auto error = [](const std::string& urdf) {
    try {
      mjcfOf(urdf);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string mesh = kUrdf;
  mesh.replace(mesh.find(R"(<sphere radius="0.01"/>)"), 23, R"(<mesh filename="finger.stl"/>)");
  EXPECT_NE(error(mesh).find("toy.urdf: link 'finger_a': mesh geometry is not supported"), std::string::npos) << error(mesh);
  tinyxml2::XMLDocument degrees;
  degrees.Parse("<mujoco><compiler angle='degree'/></mujoco>");
  try {
    appendUrdfRobot(parseUrdf(kUrdf, "toy.urdf"), degrees);
    ADD_FAILURE() << "a document in degrees was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("toy.urdf: MJCF <compiler angle>: is 'degree'"), std::string::npos) << e.what();
  }
  std::string floating = kUrdf;
  floating.replace(floating.find(R"(type="fixed")"), 12, R"(type="floating")");
  EXPECT_NE(error(floating).find("toy.urdf: joint 'mount': only revolute, continuous, prismatic and fixed"), std::string::npos)
      << error(floating);
}

}  // namespace
}  // namespace handover
