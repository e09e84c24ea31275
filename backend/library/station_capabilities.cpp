#include "backend/library/station_capabilities.h"

#include <algorithm>

#include "station/robot_model.h"

namespace fc {
namespace {

void AddUnique(std::vector<std::string>* v, const std::string& s) {
  if (std::find(v->begin(), v->end(), s) == v->end()) v->push_back(s);
}

}  // namespace

StationCapabilities DeriveCapabilities(const StationSpec& station) {
  StationCapabilities c;
  for (const RobotPlacementSpec& r : station.robots) {
    const RobotModel model = LoadRobotModel(r.urdf);
    AddUnique(&c.robot_kinds, model.name);
    c.arms = std::max(c.arms, static_cast<int>(model.arms.size()));
    for (const ArmModel& arm : model.arms)
      if (arm.gripper.present) AddUnique(&c.grippers, "parallel");
  }
  for (const SensorSpec& s : station.sensors) AddUnique(&c.force_sensing, s.IsWrist() ? "ft_wrist" : "ft_table");
  if (!station.force_estimators.empty()) AddUnique(&c.force_sensing, "estimated");
  c.fixture = std::any_of(station.fixtures.begin(), station.fixtures.end(),
                          [](const FixtureSpec& f) { return !f.IsConveyor(); });
  std::sort(c.robot_kinds.begin(), c.robot_kinds.end());
  std::sort(c.force_sensing.begin(), c.force_sensing.end());
  return c;
}

StationCapabilities LoadStationCapabilities(const std::string& path) {
  return DeriveCapabilities(LoadStationSpec(path));
}

std::string Describe(const StationCapabilities& c) {
  std::string s = c.robot_kinds.empty() ? "no robot" : JoinWords(c.robot_kinds);
  s += ", " + std::to_string(c.arms) + (c.arms == 1 ? " arm" : " arms");
  s += ", gripper " + (c.grippers.empty() ? std::string("none") : JoinWords(c.grippers));
  s += ", force sensing " + (c.force_sensing.empty() ? std::string("none") : JoinWords(c.force_sensing));
  s += c.fixture ? ", fixture" : ", no fixture";
  return s;
}

}  // namespace fc
