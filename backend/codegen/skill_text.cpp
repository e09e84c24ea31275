#include "backend/codegen/skill_text.h"

#include <cmath>

#include "backend/codegen/format.h"

namespace fc::codegen {

const char* const kOutputNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

const char* ToString(OutputSpec::Kind k) {
  switch (k) {
    case OutputSpec::Kind::kHold: return "hold";
    case OutputSpec::Kind::kPosition: return "position";
    case OutputSpec::Kind::kVelocity: return "velocity";
    case OutputSpec::Kind::kForce: return "force";
  }
  return "";
}

std::string DescribeOutput(const OutputSpec& o, int output) {
  const bool rot = output >= 3;
  switch (o.kind) {
    case OutputSpec::Kind::kHold:
      return "hold";
    case OutputSpec::Kind::kPosition:
      return rot ? "position " + Num(o.value * 180.0 / M_PI, 3) + " deg"
                 : "position " + Num(o.value * 1000.0, 3) + " mm";
    case OutputSpec::Kind::kVelocity:
      return std::string(o.learn ? "learned " : "") + "velocity " +
             (rot ? Num(o.value * 180.0 / M_PI, 3) + " deg/s" : Num(o.value * 1000.0, 3) + " mm/s");
    case OutputSpec::Kind::kForce:
      return "force " + Num(o.value, 3) + (rot ? " Nm (M " : " N (M ") + Num(o.M, 4) +
             (rot ? " kg m^2, D " : " kg, D ") + Num(o.D, 4) + (rot ? " N m s)" : " N s/m)");
  }
  return "";
}

std::string DescribeOutputs(const std::array<OutputSpec, 6>& outputs) {
  std::string s, held;
  for (int i = 0; i < 6; ++i) {
    if (outputs[i].kind == OutputSpec::Kind::kHold) {
      held += (held.empty() ? "" : " ") + std::string(kOutputNames[i]);
      continue;
    }
    s += (s.empty() ? "" : "; ") + std::string(kOutputNames[i]) + ": " + DescribeOutput(outputs[i], i);
  }
  if (!held.empty()) s += (s.empty() ? "" : "; ") + held + ": hold";
  return s;
}

}  // namespace fc::codegen
