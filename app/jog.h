#pragma once
// Jogging an arm in the station (no widgets, STYLE.md 5): the robot's configuration is the
// station's (RobotPlacementSpec::initial_q, the arm's home when not set), moved joint by joint
// or Cartesian: the TCP (a station tool on the arm, or the flange) moved by a translation and
// a rotation in world or tool axes, solved by the damped least squares IK of
// station/kinematics.h from the current configuration. The Jog dock and its tests call these.

#include <string>

#include "station/kinematics.h"
#include "station/station.h"

namespace fc::studio {

struct JogArm {
  std::string robot, arm;   // "yumi", "left"
  std::string tool;         // a station tool on that arm, or "" : the flange
};

// The arm's configuration in the station [rad], one value per arm joint.
ArmVector ArmConfiguration(const StationModel& station, const JogArm& a);
// X_WT: the TCP in world at configuration q.
Isometry3 TcpPose(const StationModel& station, const JogArm& a, const ArmVector& q);

// The configuration that moves the TCP from where it is at q by p [m] and by the rotation
// vector rot [rad] (axis times angle), both in world axes or, with in_tool, in the TCP's own
// axes (rotating about the TCP). InputError naming the arm when the IK does not reach it
// within 0.01 mm / 0.01 deg (a joint limit or the workspace's edge).
ArmVector JogCartesian(const StationModel& station, const JogArm& a, const ArmVector& q, const Vector3& p,
                       const Vector3& rot, bool in_tool);

// InputError naming the joint when q has a value outside its limits (or the wrong size).
void CheckArmConfiguration(const StationModel& station, const JogArm& a, const ArmVector& q);

}  // namespace fc::studio
