#include "station/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "station/errors.h"

namespace fc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string RobotPath(const std::string& robot) {
  return std::string(FC_SOURCE_DIR) + "/resources/robots/" + robot + "/" + robot + ".urdf";
}

// Forward kinematics written here from the header's definition (child frame = joint frame
// X_PJ moved by q about/along axis_J), independent of station/kinematics.
std::vector<Isometry3> LinkPoses(const RobotModel& m, const std::vector<double>& q) {
  std::vector<Isometry3> X_WL(m.links.size(), Isometry3::Identity());
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    const JointModel& j = m.joints[m.links[i].parent_joint];
    Isometry3 X_JL = Isometry3::Identity();
    if (j.type == JointType::kRevolute) {
      X_JL.linear() = Eigen::AngleAxisd(q[j.q_index], j.axis_J).toRotationMatrix();
    } else if (j.type == JointType::kPrismatic) {
      X_JL.translation() = q[j.q_index] * j.axis_J;
    }
    X_WL[i] = X_WL[j.parent_link] * j.X_PJ * X_JL;
  }
  return X_WL;
}

std::vector<double> HomeQ(const RobotModel& m) {
  std::vector<double> q(m.nq, 0.0);
  for (const ArmModel& arm : m.arms) {
    for (std::size_t i = 0; i < arm.joints.size(); ++i) {
      q[m.joints[arm.joints[i]].q_index] = arm.home[i];
    }
  }
  return q;
}

bool IsBelow(const RobotModel& m, int link, int ancestor) {
  while (link >= 0) {
    if (link == ancestor) return true;
    const int j = m.links[link].parent_joint;
    link = j < 0 ? -1 : m.joints[j].parent_link;
  }
  return false;
}

// Diagonal of the joint-space mass matrix: the inertia of the subtree below a joint about
// (revolute) or along (prismatic) its axis.
double LinkInertiaSeenByJoint(const RobotModel& m, int joint, const std::vector<double>& q) {
  const std::vector<Isometry3> X_WL = LinkPoses(m, q);
  const JointModel& j = m.joints[joint];
  const Isometry3 X_WJ = X_WL[j.parent_link] * j.X_PJ;
  const Vector3 a_W = X_WJ.linear() * j.axis_J;
  double J = 0.0;
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    if (!IsBelow(m, static_cast<int>(l), j.child_link)) continue;
    const Inertial& in = m.links[l].inertial;
    if (j.type == JointType::kPrismatic) {
      J += in.mass;
      continue;
    }
    const Vector3 r = X_WL[l] * in.p_LCm - X_WJ.translation();
    const Matrix3 R = X_WL[l].linear();
    const Matrix3 I_W = R * in.I_Cm_L * R.transpose() +
                        in.mass * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose());
    J += a_W.dot(I_W * a_W);
  }
  return J;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---------------------------------------------------------------- the three robots

TEST(Robots, LoadWithExpectedSizes) {
  const RobotModel yumi = LoadRobotModel(RobotPath("yumi"));
  EXPECT_EQ(yumi.name, "yumi");
  EXPECT_EQ(yumi.nq, 18);  // 2 x 7 arm joints + 2 x 2 fingers
  EXPECT_EQ(yumi.links.front().name, "yumi_body");
  EXPECT_EQ(yumi.arms.size(), 2u);
  for (const std::string r : {"irb140", "irb120"}) {
    const RobotModel m = LoadRobotModel(RobotPath(r));
    const bool gripper = r == "irb140";  // the IRB140 carries a parallel gripper
    EXPECT_EQ(m.name, r);
    EXPECT_EQ(m.nq, gripper ? 8 : 6);
    ASSERT_EQ(m.arms.size(), 1u);
    EXPECT_EQ(m.arms[0].name, r);
    EXPECT_EQ(m.arms[0].joints.size(), 6u);
    EXPECT_EQ(m.arms[0].gripper.present, gripper);
    EXPECT_EQ(m.links[m.arms[0].flange_link].name, r + "_link_6");
  }
}

TEST(Robots, ParentsPrecedeChildrenAndQIndicesAreConsecutive) {
  for (const std::string r : {"yumi", "irb140", "irb120"}) {
    SCOPED_TRACE(r);
    const RobotModel m = LoadRobotModel(RobotPath(r));
    ASSERT_EQ(m.joints.size() + 1, m.links.size());
    EXPECT_EQ(m.links[0].parent_joint, -1);
    for (std::size_t i = 1; i < m.links.size(); ++i) {
      const int j = m.links[i].parent_joint;
      ASSERT_GE(j, 0);
      EXPECT_EQ(m.joints[j].child_link, static_cast<int>(i));
      EXPECT_LT(m.joints[j].parent_link, static_cast<int>(i));
    }
    int next_q = 0;
    for (const JointModel& j : m.joints) {
      if (j.type == JointType::kFixed) {
        EXPECT_EQ(j.q_index, -1);
      } else {
        EXPECT_EQ(j.q_index, next_q++);
      }
    }
    EXPECT_EQ(next_q, m.nq);
  }
}

TEST(Robots, YumiArmChainsFollowAbbAxisOrder) {
  const RobotModel m = LoadRobotModel(RobotPath("yumi"));
  for (const auto& [arm_name, s] : {std::pair{"left", "l"}, std::pair{"right", "r"}}) {
    const ArmModel& arm = m.Arm(arm_name);
    std::vector<std::string> names;
    for (int j : arm.joints) names.push_back(m.joints[j].name);
    const std::string x = std::string("_") + s;
    EXPECT_THAT(names, ::testing::ElementsAre("yumi_joint_1" + x, "yumi_joint_2" + x,
                                              "yumi_joint_7" + x, "yumi_joint_3" + x,
                                              "yumi_joint_4" + x, "yumi_joint_5" + x,
                                              "yumi_joint_6" + x));
    EXPECT_EQ(m.links[arm.base_link].name, "yumi_body");
    EXPECT_EQ(m.links[arm.flange_link].name, "yumi_link_7" + x);
    ASSERT_TRUE(arm.gripper.present);
    ASSERT_EQ(arm.gripper.finger_joints.size(), 2u);
    for (int f : arm.gripper.finger_joints) {
      const JointModel& finger = m.joints[f];
      EXPECT_EQ(finger.type, JointType::kPrismatic);
      EXPECT_DOUBLE_EQ(finger.lower, 0.0);
      EXPECT_DOUBLE_EQ(finger.upper, 0.025);
      EXPECT_TRUE(IsBelow(m, finger.child_link, arm.flange_link));
    }
    // the fingers open in opposite directions along one flange axis
    const Vector3 a0 = m.joints[arm.gripper.finger_joints[0]].axis_J;
    const Vector3 a1 = m.joints[arm.gripper.finger_joints[1]].axis_J;
    EXPECT_NEAR(a0.dot(a1), -1.0, 1e-12);
    EXPECT_DOUBLE_EQ(arm.gripper.max_force, 20.0);
    EXPECT_GT(arm.gripper.X_ET.translation().z(), 0.09);
  }
  EXPECT_THROW(m.Arm("middle"), InputError);
}

// ABB product specifications, typed in again here: working range [deg] and max speed [deg/s].
struct SpecAxis {
  const char* joint;
  double lower_deg, upper_deg, speed_deg_s;
};

TEST(Robots, LimitsAndSpeedsMatchTheProductSpecifications) {
  const std::map<std::string, std::vector<SpecAxis>> spec = {
      {"yumi",  // IRB 14000
       {{"yumi_joint_1_l", -168.5, 168.5, 180},
        {"yumi_joint_2_l", -143.5, 43.5, 180},
        {"yumi_joint_7_l", -168.5, 168.5, 180},
        {"yumi_joint_3_l", -123.5, 80, 180},
        {"yumi_joint_4_l", -290, 290, 400},
        {"yumi_joint_5_l", -88, 138, 400},
        {"yumi_joint_6_l", -229, 229, 400},
        {"yumi_joint_7_r", -168.5, 168.5, 180},
        {"yumi_joint_5_r", -88, 138, 400}}},
      {"irb140",
       {{"irb140_joint_1", -180, 180, 200},
        {"irb140_joint_2", -90, 110, 200},
        {"irb140_joint_3", -230, 50, 260},
        {"irb140_joint_4", -200, 200, 360},
        {"irb140_joint_5", -115, 115, 360},
        {"irb140_joint_6", -400, 400, 450}}},
      {"irb120",
       {{"irb120_joint_1", -165, 165, 250},
        {"irb120_joint_2", -110, 110, 250},
        {"irb120_joint_3", -110, 70, 250},
        {"irb120_joint_4", -160, 160, 320},
        {"irb120_joint_5", -120, 120, 320},
        {"irb120_joint_6", -400, 400, 420}}},
  };
  for (const auto& [robot, axes] : spec) {
    const RobotModel m = LoadRobotModel(RobotPath(robot));
    for (const SpecAxis& a : axes) {
      SCOPED_TRACE(a.joint);
      const int j = m.FindJoint(a.joint);
      ASSERT_GE(j, 0);
      EXPECT_NEAR(m.joints[j].lower, a.lower_deg * kDeg, 1e-8);
      EXPECT_NEAR(m.joints[j].upper, a.upper_deg * kDeg, 1e-8);
      EXPECT_NEAR(m.joints[j].velocity_limit, a.speed_deg_s * kDeg, 1e-8);
    }
  }
}

TEST(Robots, IrbFlangeAtZeroMatchesSpecDimensions) {
  // q = 0: upper arm vertical, forearm horizontal. IRB 140: x = 70 + 380 + 65 mm,
  // z = 352 + 360 mm. IRB 120: x = 302 + 72 mm, z = 290 + 270 + 70 mm.
  const std::map<std::string, Vector3> expected = {{"irb140", {0.515, 0.0, 0.712}},
                                                   {"irb120", {0.374, 0.0, 0.630}}};
  for (const auto& [robot, p_BE] : expected) {
    const RobotModel m = LoadRobotModel(RobotPath(robot));
    const std::vector<Isometry3> X_BL = LinkPoses(m, std::vector<double>(m.nq, 0.0));
    const Isometry3& X_BE = X_BL[m.arms[0].flange_link];
    EXPECT_LT((X_BE.translation() - p_BE).norm(), 1e-9) << robot;
    // ABB tool0: flange z along base x, flange x down
    EXPECT_NEAR(X_BE.linear().col(2).x(), 1.0, 1e-9) << robot;
    EXPECT_NEAR(X_BE.linear().col(0).z(), -1.0, 1e-9) << robot;
  }
}

TEST(Robots, YumiShouldersAreAbout041MetresUpAndRotatedOutwards) {
  const RobotModel m = LoadRobotModel(RobotPath("yumi"));
  for (const auto& [joint, side] : {std::pair{"yumi_joint_1_l", 1.0}, std::pair{"yumi_joint_1_r", -1.0}}) {
    const JointModel& j = m.joints[m.FindJoint(joint)];
    EXPECT_NEAR(j.X_PJ.translation().z(), 0.41, 0.01);
    const Vector3 axis_B = j.X_PJ.linear() * j.axis_J;
    EXPECT_GT(side * axis_B.y(), 0.3) << joint;  // outwards
  }
}

TEST(Robots, HomePosesAreInsideLimitsAndPointTheToolDown) {
  for (const std::string r : {"yumi", "irb140", "irb120"}) {
    SCOPED_TRACE(r);
    const RobotModel m = LoadRobotModel(RobotPath(r));
    const std::vector<double> q = HomeQ(m);
    const std::vector<Isometry3> X_BL = LinkPoses(m, q);
    for (const ArmModel& arm : m.arms) {
      ASSERT_EQ(arm.home.size(), arm.joints.size());
      for (std::size_t i = 0; i < arm.joints.size(); ++i) {
        EXPECT_GT(arm.home[i], m.joints[arm.joints[i]].lower);
        EXPECT_LT(arm.home[i], m.joints[arm.joints[i]].upper);
      }
      const Isometry3 X_BT = X_BL[arm.flange_link] * arm.gripper.X_ET;
      EXPECT_LT(X_BT.linear().col(2).z(), -0.999) << arm.name;  // tool z points down
      EXPECT_GT(X_BT.translation().x(), 0.3) << arm.name;       // in front of the robot
    }
  }
  const RobotModel yumi = LoadRobotModel(RobotPath("yumi"));
  const std::vector<Isometry3> X_BL = LinkPoses(yumi, HomeQ(yumi));
  for (const auto& [arm_name, y] : {std::pair{"left", 0.2}, std::pair{"right", -0.2}}) {
    const ArmModel& arm = yumi.Arm(arm_name);
    const Vector3 p_BT = (X_BL[arm.flange_link] * arm.gripper.X_ET).translation();
    EXPECT_LT((p_BT - Vector3(0.35, y, 0.12)).norm(), 1e-3) << arm_name;
    // elbow bent: the arm joint 3 (ABB axis 3) is well away from the stretched arm
    EXPECT_GT(std::abs(arm.home[3]), 0.5);
  }
}

TEST(Robots, TotalMassesMatchTheProductSpecifications) {
  // The IRB140's 98 kg is the bare arm; its parallel gripper (0.5 kg base + 2 x 10 g fingers)
  // is forcecell's own tool. YuMi's 38 kg includes its grippers.
  const std::map<std::string, double> total = {{"yumi", 38.0}, {"irb140", 98.0 + 0.52}, {"irb120", 25.0}};
  for (const auto& [robot, kg] : total) {
    const RobotModel m = LoadRobotModel(RobotPath(robot));
    double sum = 0.0;
    for (const LinkModel& l : m.links) {
      EXPECT_GT(l.inertial.mass, 0.0) << l.name;
      sum += l.inertial.mass;
    }
    EXPECT_NEAR(sum, kg, 0.05) << robot;
  }
}

// The URDF inertias claim to be those of a uniform solid filling each link's collision
// primitives (each primitive its own solid). Recompute that here from the primitives.
TEST(Robots, InertiasAreThoseOfTheCollisionSolids) {
  for (const std::string r : {"yumi", "irb140", "irb120"}) {
    const RobotModel m = LoadRobotModel(RobotPath(r));
    for (const LinkModel& l : m.links) {
      SCOPED_TRACE(l.name);
      ASSERT_FALSE(l.collision.empty());
      std::vector<double> volume;
      std::vector<Matrix3> I_unit;  // per unit mass about the primitive centre, primitive axes
      for (const Geometry& g : l.collision) {
        const Vector3 s = g.size;
        Matrix3 I = Matrix3::Zero();
        double V = 0.0;
        switch (g.kind) {
          case Geometry::Kind::kBox:
            V = s.x() * s.y() * s.z();
            I.diagonal() << s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                s.x() * s.x() + s.y() * s.y();
            I /= 12.0;
            break;
          case Geometry::Kind::kCylinder:
            V = std::numbers::pi * s.x() * s.x() * s.y();
            I.diagonal() << (3 * s.x() * s.x() + s.y() * s.y()) / 12.0,
                (3 * s.x() * s.x() + s.y() * s.y()) / 12.0, s.x() * s.x() / 2.0;
            break;
          case Geometry::Kind::kSphere:
            V = 4.0 / 3.0 * std::numbers::pi * std::pow(s.x(), 3);
            I = 0.4 * s.x() * s.x() * Matrix3::Identity();
            break;
          case Geometry::Kind::kMesh:
            FAIL() << "robots use primitives for collision";
        }
        volume.push_back(V);
        I_unit.push_back(I);
      }
      double V_total = 0.0;
      Vector3 com = Vector3::Zero();
      for (std::size_t i = 0; i < volume.size(); ++i) {
        V_total += volume[i];
        com += volume[i] * l.collision[i].X_LG.translation();
      }
      com /= V_total;
      Matrix3 I_com = Matrix3::Zero();
      for (std::size_t i = 0; i < volume.size(); ++i) {
        const double mi = l.inertial.mass * volume[i] / V_total;
        const Matrix3 R = l.collision[i].X_LG.linear();
        const Vector3 d = l.collision[i].X_LG.translation() - com;
        I_com += mi * R * I_unit[i] * R.transpose() +
                 mi * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
      }
      EXPECT_LT((l.inertial.p_LCm - com).norm(), 2e-6);
      EXPECT_LT((l.inertial.I_Cm_L - I_com).cwiseAbs().maxCoeff(),
                2e-5 * I_com.diagonal().maxCoeff());
    }
  }
}

// Servo tuning rule stated in the URDFs: kv / J_eff in 60..100 rad/s at home, with
// J_eff = (link inertia seen by the joint at home) + motor_inertia * gear_ratio^2,
// kp ~ bandwidth / 4, ki ~ kv * bandwidth / 5.
TEST(Robots, VelocityLoopBandwidthAtHomeIsBetween60And100) {
  for (const std::string r : {"yumi", "irb140", "irb120"}) {
    const RobotModel m = LoadRobotModel(RobotPath(r));
    const std::vector<double> q = HomeQ(m);
    for (std::size_t j = 0; j < m.joints.size(); ++j) {
      const JointModel& joint = m.joints[j];
      if (joint.type == JointType::kFixed) continue;
      SCOPED_TRACE(joint.name);
      const DriveParams& d = joint.drive;
      const double J_eff = LinkInertiaSeenByJoint(m, static_cast<int>(j), q) +
                           d.motor_inertia * d.gear_ratio * d.gear_ratio;
      const double bandwidth = d.kv / J_eff;
      EXPECT_GE(bandwidth, 60.0);
      EXPECT_LE(bandwidth, 100.0);
      EXPECT_NEAR(d.kp, bandwidth / 4.0, 0.1 * bandwidth / 4.0);
      EXPECT_NEAR(d.ki, d.kv * bandwidth / 5.0, 0.1 * d.kv * bandwidth / 5.0);
      EXPECT_GT(d.torque_limit, 0.0);
      EXPECT_DOUBLE_EQ(joint.effort_limit, d.torque_limit);
    }
  }
}

double MeanBand(const RobotModel& m, const std::string& arm, bool noise) {
  double sum = 0.0;
  const ArmModel& a = m.Arm(arm);
  for (int j : a.joints) {
    const DriveParams& d = m.joints[j].drive;
    sum += noise ? d.torque_noise : d.tau_c_max - d.tau_c_min;
  }
  return sum / static_cast<double>(a.joints.size());
}

TEST(Robots, Irb140FrictionAndNoiseRelativeToYumiFollowTheThesis) {
  // Stolt 2015, Sec. 8.5: IRB140 friction about 10x YuMi's, noise 5-10x.
  const RobotModel yumi = LoadRobotModel(RobotPath("yumi"));
  const RobotModel irb140 = LoadRobotModel(RobotPath("irb140"));
  const double friction_ratio = MeanBand(irb140, "irb140", false) / MeanBand(yumi, "left", false);
  const double noise_ratio = MeanBand(irb140, "irb140", true) / MeanBand(yumi, "left", true);
  EXPECT_GT(friction_ratio, 7.0);
  EXPECT_LT(friction_ratio, 14.0);
  EXPECT_GE(noise_ratio, 5.0);
  EXPECT_LE(noise_ratio, 10.0);
}

TEST(Robots, EveryMovableJointHasADriveAndVisualMeshesExist) {
  for (const std::string r : {"yumi", "irb140", "irb120"}) {
    const std::string path = RobotPath(r);
    const RobotModel m = LoadRobotModel(path);
    // every movable joint is named in a forcecell:drive element of the file
    const std::string text = ReadText(path);
    for (const JointModel& j : m.joints) {
      if (j.type == JointType::kFixed) continue;
      EXPECT_THAT(text, HasSubstr("<forcecell:drive joint=\"" + j.name + "\"")) << j.name;
    }
    for (const LinkModel& l : m.links) {
      ASSERT_EQ(l.visual.size(), 1u) << l.name;
      EXPECT_EQ(l.visual[0].kind, Geometry::Kind::kMesh);
      const fs::path expected = fs::path(FC_SOURCE_DIR) / "resources/robots" / r / "meshes" /
                                (l.name + ".stl");
      EXPECT_EQ(fs::path(l.visual[0].mesh_path), expected.lexically_normal());
      EXPECT_TRUE(fs::is_regular_file(l.visual[0].mesh_path)) << l.visual[0].mesh_path;
    }
  }
}

// ---------------------------------------------------------------- parsing, known numbers

constexpr const char* kKnownNumbers = R"(<?xml version="1.0"?>
<robot name="known" xmlns:forcecell="https://forcecell.dev/urdf">
  <link name="base">
    <inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
      <mass value="2.5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/base.stl" scale="1 2 3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
    </collision>
    <collision>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </collision>
    <collision>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <link name="arm"/>
  <link name="slider"/>
  <link name="spinner"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0.01 0.02 0.3" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 2 0"/>
    <limit lower="-1.25" upper="+0.75" effort="42" velocity="3.5"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="arm"/>
    <child link="slider"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.03"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="base"/>
    <child link="spinner"/>
    <limit effort="5" velocity="7"/>
  </joint>
  <forcecell:drive joint="shoulder" gear_ratio="121" tau_c_min="-0.7" tau_c_max="0.9"
      viscous="0.13" motor_inertia="3.5e-6" kp="21" kv="2.5" ki="44" torque_limit="41"
      encoder_bits="19" torque_noise="0.035"/>
  <forcecell:arm name="main" base_link="base" flange_link="slider" home="0.5 0.02"/>
  <forcecell:gripper arm="main" finger_joints="slide" max_force="15"
      tcp_xyz="0 0 0.1" tcp_rpy="0 0 3.141592653589793"/>
</robot>
)";

TEST(ParseRobotModel, ReadsLimitsDrivesFramesAndGeometry) {
  const RobotModel m = ParseRobotModel(kKnownNumbers, "known.urdf", "/data/robots");
  EXPECT_EQ(m.name, "known");
  EXPECT_EQ(m.source_file, "known.urdf");
  EXPECT_EQ(m.nq, 3);

  const JointModel& shoulder = m.joints[m.FindJoint("shoulder")];
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(shoulder.lower, -1.25);
  EXPECT_DOUBLE_EQ(shoulder.upper, 0.75);
  EXPECT_DOUBLE_EQ(shoulder.effort_limit, 42.0);
  EXPECT_DOUBLE_EQ(shoulder.velocity_limit, 3.5);
  EXPECT_TRUE(shoulder.axis_J.isApprox(Vector3::UnitY(), 1e-12));  // normalised
  const Isometry3 X_PJ = XyzRpy(Vector3(0.01, 0.02, 0.3), Vector3(0.1, 0.2, 0.3));
  EXPECT_TRUE(shoulder.X_PJ.isApprox(X_PJ, 1e-12));
  const DriveParams& d = shoulder.drive;
  EXPECT_DOUBLE_EQ(d.gear_ratio, 121.0);
  EXPECT_DOUBLE_EQ(d.tau_c_min, -0.7);
  EXPECT_DOUBLE_EQ(d.tau_c_max, 0.9);
  EXPECT_DOUBLE_EQ(d.viscous, 0.13);
  EXPECT_DOUBLE_EQ(d.motor_inertia, 3.5e-6);
  EXPECT_DOUBLE_EQ(d.kp, 21.0);
  EXPECT_DOUBLE_EQ(d.kv, 2.5);
  EXPECT_DOUBLE_EQ(d.ki, 44.0);
  EXPECT_DOUBLE_EQ(d.torque_limit, 41.0);
  EXPECT_EQ(d.encoder_bits, 19);
  EXPECT_DOUBLE_EQ(d.torque_noise, 0.035);

  // joints without a drive element keep the defaults
  const JointModel& slide = m.joints[m.FindJoint("slide")];
  EXPECT_EQ(slide.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(slide.drive.kv, DriveParams{}.kv);
  EXPECT_DOUBLE_EQ(slide.upper, 0.04);

  const JointModel& spin = m.joints[m.FindJoint("spin")];
  EXPECT_EQ(spin.type, JointType::kRevolute);
  EXPECT_TRUE(std::isinf(spin.lower) && spin.lower < 0);
  EXPECT_TRUE(std::isinf(spin.upper) && spin.upper > 0);
  EXPECT_DOUBLE_EQ(spin.velocity_limit, 7.0);
  EXPECT_TRUE(spin.axis_J.isApprox(Vector3::UnitX()));  // URDF default axis

  const LinkModel& base = m.links[0];
  EXPECT_EQ(base.name, "base");
  EXPECT_DOUBLE_EQ(base.inertial.mass, 2.5);
  EXPECT_TRUE(base.inertial.p_LCm.isApprox(Vector3(0.1, 0.2, 0.3)));
  // inertia given in a frame turned 90 deg about z: x and y moments swap in the link frame
  EXPECT_NEAR(base.inertial.I_Cm_L(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(base.inertial.I_Cm_L(1, 1), 1.0, 1e-12);
  EXPECT_NEAR(base.inertial.I_Cm_L(2, 2), 3.0, 1e-12);
  EXPECT_NEAR(base.inertial.I_Cm_L(0, 1), 0.0, 1e-12);

  ASSERT_EQ(base.visual.size(), 1u);
  EXPECT_EQ(base.visual[0].kind, Geometry::Kind::kMesh);
  EXPECT_EQ(base.visual[0].mesh_path, "/data/robots/meshes/base.stl");
  EXPECT_TRUE(base.visual[0].size.isApprox(Vector3(1, 2, 3)));
  EXPECT_NEAR(base.visual[0].X_LG.translation().z(), 0.5, 1e-15);
  ASSERT_EQ(base.collision.size(), 3u);
  EXPECT_EQ(base.collision[0].kind, Geometry::Kind::kBox);
  EXPECT_TRUE(base.collision[0].size.isApprox(Vector3(0.3, 0.2, 0.1)));
  EXPECT_EQ(base.collision[1].kind, Geometry::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(base.collision[1].size.x(), 0.04);
  EXPECT_DOUBLE_EQ(base.collision[1].size.y(), 0.25);
  EXPECT_EQ(base.collision[2].kind, Geometry::Kind::kSphere);
  EXPECT_DOUBLE_EQ(base.collision[2].size.x(), 0.07);

  const ArmModel& arm = m.Arm("main");
  ASSERT_EQ(arm.joints.size(), 2u);
  EXPECT_EQ(m.joints[arm.joints[0]].name, "shoulder");
  EXPECT_EQ(m.joints[arm.joints[1]].name, "slide");
  EXPECT_THAT(arm.home, ::testing::ElementsAre(0.5, 0.02));
  ASSERT_TRUE(arm.gripper.present);
  EXPECT_THAT(arm.gripper.finger_joints, ::testing::ElementsAre(m.FindJoint("slide")));
  EXPECT_DOUBLE_EQ(arm.gripper.max_force, 15.0);
  EXPECT_TRUE(arm.gripper.X_ET.isApprox(
      XyzRpy(Vector3(0, 0, 0.1), Vector3(0, 0, std::numbers::pi)), 1e-12));
}

TEST(ParseRobotModel, PlainUrdfWithoutExtensionsLoads) {
  constexpr const char* kPlain = R"(<robot name="plain">
  <link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  const RobotModel m = ParseRobotModel(kPlain, "plain.urdf", ".");
  EXPECT_EQ(m.nq, 1);
  EXPECT_TRUE(m.arms.empty());
  EXPECT_DOUBLE_EQ(m.joints[0].drive.gear_ratio, DriveParams{}.gear_ratio);
  EXPECT_TRUE(m.joints[0].axis_J.isApprox(Vector3::UnitX()));
}

TEST(ParseRobotModel, HomeDefaultsToZeroInsideTheLimits) {
  constexpr const char* kNoHome = R"(<robot name="nohome">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="0.2" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <forcecell:arm name="x" base_link="a" flange_link="c"/>
</robot>)";
  const RobotModel m = ParseRobotModel(kNoHome, "nohome.urdf", ".");
  EXPECT_THAT(m.Arm("x").home, ::testing::ElementsAre(0.2, 0.0));
}

// Joint names sort opposite to the chain (z_, y_, x_), links are listed scrambled, and the
// base's children are given in the file as "z_base_a" before "w_base_side": the tree must
// follow parent/child links and file order, not urdfdom's name-sorted maps.
TEST(ParseRobotModel, TreeFollowsLinksAndFileOrderNotNames) {
  constexpr const char* kScrambled = R"(<robot name="order">
  <link name="c"/>
  <link name="side"/>
  <link name="b"/>
  <link name="base"/>
  <link name="a"/>
  <joint name="x_b_c" type="revolute"><parent link="b"/><child link="c"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="z_base_a" type="revolute"><parent link="base"/><child link="a"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="y_a_b" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="w_base_side" type="prismatic"><parent link="base"/><child link="side"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <forcecell:arm name="chain" base_link="base" flange_link="c" home="0.1 0.2"/>
</robot>)";
  const RobotModel m = ParseRobotModel(kScrambled, "order.urdf", ".");
  std::vector<std::string> links;
  for (const LinkModel& l : m.links) links.push_back(l.name);
  EXPECT_THAT(links, ::testing::ElementsAre("base", "a", "b", "c", "side"));
  std::vector<std::string> joints;
  for (const JointModel& j : m.joints) joints.push_back(j.name);
  EXPECT_THAT(joints, ::testing::ElementsAre("z_base_a", "y_a_b", "x_b_c", "w_base_side"));
  EXPECT_EQ(m.joints[m.FindJoint("z_base_a")].q_index, 0);
  EXPECT_EQ(m.joints[m.FindJoint("y_a_b")].q_index, -1);
  EXPECT_EQ(m.joints[m.FindJoint("x_b_c")].q_index, 1);
  EXPECT_EQ(m.joints[m.FindJoint("w_base_side")].q_index, 2);
  const ArmModel& arm = m.Arm("chain");
  ASSERT_EQ(arm.joints.size(), 2u);
  EXPECT_EQ(m.joints[arm.joints[0]].name, "z_base_a");
  EXPECT_EQ(m.joints[arm.joints[1]].name, "x_b_c");
  EXPECT_EQ(m.FindLink("nope"), -1);
  EXPECT_EQ(m.FindJoint("nope"), -1);
}

// ---------------------------------------------------------------- bad inputs

struct Expectation {
  int line = 0;
  std::string text;
};

// The marker "<!-- expect-error: TEXT -->" gives the line the error must point at.
Expectation ReadMarker(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  int n = 0;
  const std::string tag = "<!-- expect-error:";
  while (std::getline(in, line)) {
    ++n;
    const auto at = line.find(tag);
    if (at == std::string::npos) continue;
    const auto end = line.find("-->", at);
    std::string text = line.substr(at + tag.size(), end - at - tag.size());
    text.erase(0, text.find_first_not_of(' '));
    text.erase(text.find_last_not_of(' ') + 1);
    return {n, text};
  }
  return {};
}

TEST(BadUrdf, EveryFileGivesItsLine) {
  const fs::path dir = fs::path(FC_TEST_DATA_DIR) / "bad_urdf";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".urdf") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 18u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    const Expectation want = ReadMarker(f.string());
    ASSERT_GT(want.line, 0) << "no expect-error marker";
    try {
      LoadRobotModel(f.string());
      ADD_FAILURE() << "loaded without an error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), f.string());
      EXPECT_EQ(e.line(), want.line);
      EXPECT_THAT(e.what(), HasSubstr(f.string() + ":" + std::to_string(want.line) + ":"));
      EXPECT_THAT(e.what(), HasSubstr(want.text));
      EXPECT_FALSE(e.field().empty());
    }
  }
}

TEST(BadUrdf, MissingFileIsAnInputError) {
  try {
    LoadRobotModel("/nonexistent/robot.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf"));
  }
}

TEST(BadUrdf, EmptyAndNonRobotDocuments) {
  EXPECT_THROW(ParseRobotModel("", "empty.urdf", "."), InputError);
  EXPECT_THROW(ParseRobotModel("<model name=\"x\"/>", "model.urdf", "."), InputError);
  EXPECT_THROW(ParseRobotModel("<robot name=\"x\"/>", "nolinks.urdf", "."), InputError);
}

TEST(BadUrdf, PackageUrisAreRejected) {
  constexpr const char* kPackage = R"(<robot name="p">
  <link name="a"><visual><geometry><mesh filename="package://x/a.stl"/></geometry></visual></link>
</robot>)";
  try {
    ParseRobotModel(kPackage, "p.urdf", ".");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.what(), HasSubstr("package://x/a.stl"));
  }
}

}  // namespace
}  // namespace fc
