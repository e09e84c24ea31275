#include "app/jog.h"

#include <cmath>
#include <numbers>

#include "station/errors.h"
#include "station/xml_util.h"

namespace fc::studio {
namespace {

const RobotModel& Robot(const StationModel& st, const JogArm& a, int* index) {
  *index = st.FindRobot(a.robot);
  if (*index < 0) throw InputError(st.spec.source_file, 0, "robot", "no robot named '" + a.robot + "'");
  return st.robots[*index];
}

Isometry3 ToolOffset(const StationModel& st, const JogArm& a) {
  if (a.tool.empty()) return Isometry3::Identity();
  const ToolSpec* t = st.FindTool(a.tool);
  if (t == nullptr || t->robot != a.robot || t->arm != a.arm)
    throw InputError(st.spec.source_file, 0, "tool", "no tool '" + a.tool + "' on " + a.robot + "/" + a.arm);
  return t->X_ET;
}

}  // namespace

ArmVector ArmConfiguration(const StationModel& st, const JogArm& a) {
  int r = -1;
  const RobotModel& model = Robot(st, a, &r);
  const ArmModel& arm = model.Arm(a.arm);
  const auto it = st.spec.robots[r].initial_q.find(a.arm);
  const std::vector<double>& q = it != st.spec.robots[r].initial_q.end() ? it->second : arm.home;
  ArmVector v(static_cast<int>(q.size()));
  for (size_t i = 0; i < q.size(); ++i) v[static_cast<int>(i)] = q[i];
  return v;
}

Isometry3 TcpPose(const StationModel& st, const JogArm& a, const ArmVector& q) {
  int r = -1;
  const RobotModel& model = Robot(st, a, &r);
  const ArmChain chain = MakeArmChain(model, model.Arm(a.arm));
  return st.spec.robots[r].X_WB * ArmForward(model, chain, q) * ToolOffset(st, a);
}

ArmVector JogCartesian(const StationModel& st, const JogArm& a, const ArmVector& q, const Vector3& p,
                       const Vector3& rot, bool in_tool) {
  int r = -1;
  const RobotModel& model = Robot(st, a, &r);
  const ArmModel& arm = model.Arm(a.arm);
  const ArmChain chain = MakeArmChain(model, arm);
  const Isometry3 X_ET = ToolOffset(st, a);
  const Isometry3& X_WB = st.spec.robots[r].X_WB;
  const Isometry3 X_WT = X_WB * ArmForward(model, chain, q) * X_ET;
  Isometry3 D = Isometry3::Identity();
  if (rot.norm() > 0) D.linear() = Eigen::AngleAxisd(rot.norm(), rot.normalized()).toRotationMatrix();
  Isometry3 target = X_WT;
  if (in_tool) {
    target = X_WT * Isometry3(Eigen::Translation3d(p)) * D;
  } else {
    // rotated about the TCP's origin with world axes, then translated in world
    target.linear() = D.linear() * X_WT.linear();
    target.translation() = X_WT.translation() + p;
  }
  const IkResult ik = SolveIk(model, arm, chain, X_WB.inverse() * target, X_ET, q);
  const double kPos = 1e-5, kRot = 0.01 * std::numbers::pi / 180.0;
  if (!(ik.position_error <= kPos && ik.rotation_error <= kRot))
    throw InputError(st.spec.source_file, 0, "robot[" + a.robot + "]/arm[" + a.arm + "]",
                     "cannot jog there: the IK stops " + xmlio::FormatNumber(ik.position_error * 1000.0) + " mm, " +
                         xmlio::FormatNumber(ik.rotation_error * 180.0 / std::numbers::pi) +
                         " deg away (a joint limit or the edge of the workspace)");
  return ik.q;
}

void CheckArmConfiguration(const StationModel& st, const JogArm& a, const ArmVector& q) {
  int r = -1;
  const RobotModel& model = Robot(st, a, &r);
  const ArmModel& arm = model.Arm(a.arm);
  const std::string f = "robot[" + a.robot + "]/initial_q[" + a.arm + "]";
  if (q.size() != static_cast<int>(arm.joints.size()))
    throw InputError(st.spec.source_file, 0, f,
                     std::to_string(q.size()) + " values for " + std::to_string(arm.joints.size()) + " joints");
  for (int i = 0; i < q.size(); ++i) {
    const JointModel& j = model.joints[arm.joints[i]];
    if (q[i] < j.lower - 1e-12 || q[i] > j.upper + 1e-12)
      throw InputError(st.spec.source_file, 0, f + "/" + j.name,
                       xmlio::FormatNumber(q[i] * 180.0 / std::numbers::pi) + " deg is outside the joint's limits [" +
                           xmlio::FormatNumber(j.lower * 180.0 / std::numbers::pi) + ", " +
                           xmlio::FormatNumber(j.upper * 180.0 / std::numbers::pi) + "] deg");
  }
}

}  // namespace fc::studio
