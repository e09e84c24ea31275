#include "backend/codegen/program_xml.h"

#include <tinyxml2.h>

#include <cmath>
#include <map>

#include "backend/codegen/format.h"
#include "backend/codegen/skill_text.h"

namespace fc::codegen {
namespace {

constexpr int kLen = 6;   // metres to the micrometre
constexpr int kQuat = 6;

class Writer {
 public:
  Writer(const Project& p, const std::vector<SkillInstance>& skills) : p_(p), skills_(skills) {}

  std::string Write() {
    x_.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
    x_.PushComment(
        " forcecell low-level program, format version 1 (backend/codegen/program_xml.h): what the\n"
        "     executor runs. Native instructions run on the robot controller; each <skill> runs on\n"
        "     the external iTaSC controller at 250 Hz between a <handover> in and a <handover> out.\n"
        "     Poses: xyz [m] and quat_wxyz (w >= 0) of `of` in `in` (world, or the robot base);\n"
        "     movej speed: fraction of the joint speed limits; movel speed m/s; skill values in\n"
        "     the unit each names. Nominal poses: parts at their nominal places. An instruction\n"
        "     with if=\"<skill id>=<state>\" runs only when that skill ended in that state. ");
    x_.OpenElement("program");
    x_.PushAttribute("version", "1");
    x_.PushAttribute("project", p_.name.c_str());
    x_.PushAttribute("source", RelativePath(p_.file, p_.folder).c_str());
    x_.PushAttribute("station", RelativePath(p_.station.spec.source_file, p_.folder).c_str());
    const StationModel& S = p_.station;
    for (const RobotPlacementSpec& r : S.spec.robots) {
      x_.OpenElement("robot");
      x_.PushAttribute("name", r.name.c_str());
      PoseAttributes(r.X_WB);
      x_.CloseElement();
    }
    for (const ToolSpec& t : S.spec.tools) {
      x_.OpenElement("tool");
      x_.PushAttribute("name", t.name.c_str());
      x_.PushAttribute("arm", (t.robot + "/" + t.arm).c_str());
      PoseAttributes(t.X_ET);
      x_.CloseElement();
    }
    for (const SensorSpec& s : S.spec.sensors) {
      x_.OpenElement("sensor");
      x_.PushAttribute("name", s.name.c_str());
      x_.PushAttribute("mount", s.mount.c_str());
      x_.PushAttribute("in", "world");
      PoseAttributes(S.SensorPose(s));
      x_.CloseElement();
    }
    for (const ForceEstimatorSpec& s : S.spec.force_estimators) {
      x_.OpenElement("sensor");
      x_.PushAttribute("name", s.name.c_str());
      x_.PushAttribute("mount", s.mount.c_str());
      x_.PushAttribute("type", "estimated");
      x_.PushAttribute("in", "flange");
      PoseAttributes(s.X_MS);
      x_.CloseElement();
    }
    for (const CouplerSpec& c : S.spec.couplers) {
      x_.OpenElement("coupler");
      x_.PushAttribute("name", c.name.c_str());
      x_.PushAttribute("link", (c.robot + "/" + c.link).c_str());
      x_.PushAttribute("part", c.part.c_str());
      PoseAttributes(c.X_LP);
      x_.PushAttribute("capture", Num(c.capture, 6).c_str());
      x_.PushAttribute("capture_deg", Num(c.capture_angle * 180.0 / M_PI, 6).c_str());
      x_.PushAttribute("lock_time", Num(c.lock_time, 6).c_str());
      x_.PushAttribute("engaged", c.engaged ? "true" : "false");
      x_.CloseElement();
    }
    for (const Instruction& in : p_.program) Instruction_(in);
    x_.CloseElement();
    return x_.CStr();
  }

 private:
  void PoseAttributes(const Isometry3& X) {
    x_.PushAttribute("xyz", NumList(X.translation(), kLen).c_str());
    x_.PushAttribute("quat_wxyz", QuatWxyz(X.linear(), kQuat).c_str());
  }
  void Pose(const char* of, const char* in, const Isometry3& X) {
    x_.OpenElement("pose");
    x_.PushAttribute("of", of);
    x_.PushAttribute("in", in);
    PoseAttributes(X);
    x_.CloseElement();
  }
  void Head(const char* name, const Instruction& in) {
    x_.OpenElement(name);
    x_.PushAttribute("n", ++n_);
    if (in.line > 0) x_.PushAttribute("line", in.line);
    if (!in.arm.empty()) x_.PushAttribute("arm", in.arm.c_str());
    If(in);
  }
  // An instruction inside <if>s: if="<skill id>=<state> ..." (every one must hold).
  void If(const Instruction& in) {
    if (in.conditions.empty()) return;
    std::string c;
    for (const RunCondition& k : in.conditions) c += (c.empty() ? "" : " ") + k.skill_id + "=" + k.state;
    x_.PushAttribute("if", c.c_str());
  }
  Isometry3 X_WB(const std::string& arm) const {
    return p_.station.RobotPlacement(arm.substr(0, arm.find('/'))).X_WB;
  }

  void Instruction_(const Instruction& in) {
    using K = Instruction::Kind;
    switch (in.kind) {
      case K::kMoveJ:
      case K::kMoveL: {
        Head(in.kind == K::kMoveJ ? "movej" : "movel", in);
        if (in.target.empty()) {
          std::string q;
          for (double v : in.q_target) q += (q.empty() ? "" : " ") + Num(v * 180.0 / M_PI, 4);
          x_.PushAttribute("q_deg", q.c_str());
          x_.PushAttribute("speed", Num(in.speed, 6).c_str());
          x_.CloseElement();
          return;
        }
        x_.PushAttribute("target", in.target.c_str());
        x_.PushAttribute("tool", in.tool.c_str());
        x_.PushAttribute("speed", Num(in.speed, 6).c_str());
        if (in.kind == K::kMoveL) x_.PushAttribute("rot_speed_deg", Num(in.rot_speed * 180.0 / M_PI, 4).c_str());
        if (!in.wobj_arm.empty()) {
          x_.PushAttribute("wobj_arm", in.wobj_arm.c_str());
          x_.PushAttribute("wobj_tool", in.wobj_tool.c_str());
          x_.PushAttribute("wobj_frame", in.wobj_frame.c_str());
        }
        const Isometry3 X_WT = p_.station.NominalFramePose(in.target);
        const Isometry3 X_BT = X_WB(in.arm).inverse() * X_WT;
        const Isometry3 X_BE = X_BT * p_.station.FindTool(in.tool)->X_ET.inverse();
        Pose("tcp", "world", X_WT);
        Pose("tcp", "base", X_BT);
        Pose("flange", "base", X_BE);
        x_.CloseElement();
        return;
      }
      case K::kGrip:
        Head("grip", in);
        if (!in.part.empty()) x_.PushAttribute("part", in.part.c_str());
        if (!in.grasp_offset.isApprox(Isometry3::Identity(), 1e-15)) {
          x_.PushAttribute("offset_xyz", NumList(in.grasp_offset.translation(), kLen).c_str());
          x_.PushAttribute("offset_quat_wxyz", QuatWxyz(in.grasp_offset.linear(), kQuat).c_str());
        }
        x_.CloseElement();
        return;
      case K::kRelease:
        Head("release", in);
        x_.CloseElement();
        return;
      case K::kCouple:
      case K::kUncouple: {
        Head(in.kind == K::kCouple ? "couple" : "uncouple", in);
        std::string names;
        for (const std::string& c : in.couplers) names += (names.empty() ? "" : " ") + c;
        x_.PushAttribute("coupler", names.c_str());
        x_.CloseElement();
        return;
      }
      case K::kWait:
        Head("wait", in);
        x_.PushAttribute("duration", Num(in.duration, 6).c_str());
        x_.CloseElement();
        return;
      case K::kParallel:
        Head("parallel", in);
        for (const std::vector<Instruction>& seq : in.branches) {
          x_.OpenElement("sequence");
          if (!seq.empty()) x_.PushAttribute("arm", seq.front().arm.c_str());
          for (const Instruction& c : seq) Instruction_(c);
          x_.CloseElement();
        }
        x_.CloseElement();
        return;
      case K::kSkill:
        Skill(in);
        return;
    }
  }

  std::string BoundTo(const SkillInstance* si, bool tool, const std::string& id) const {
    if (si == nullptr) return "";
    for (const Binding& b : si->bindings())
      if (b.is_tool == tool && b.id == id) return b.to;
    return "";
  }

  void Handover(const char* from, const char* to, const Instruction& in, bool with_sensors) {
    x_.OpenElement("handover");
    x_.PushAttribute("n", ++n_);
    x_.PushAttribute("from", from);
    x_.PushAttribute("to", to);
    x_.PushAttribute("arms", (in.arm + (in.arm2.empty() ? "" : " " + in.arm2)).c_str());
    If(in);
    if (with_sensors) {
      x_.PushAttribute("sensors", in.sensor.c_str());
      x_.PushComment(" the sensors are biased; the controller starts from the native joint references ");
    } else {
      x_.PushComment(" the native controller holds the last joint reference ");
    }
    x_.CloseElement();
  }

  void Outputs(const std::array<OutputSpec, 6>& outs, const std::string& chain) {
    for (int i = 0; i < 6; ++i) {
      const OutputSpec& o = outs[i];
      if (o.kind == OutputSpec::Kind::kHold) continue;
      const bool rot = i >= 3;
      x_.OpenElement(ToString(o.kind));
      if (!chain.empty()) x_.PushAttribute("chain", chain.c_str());
      x_.PushAttribute("dir", kOutputNames[i]);
      x_.PushAttribute("value", Num(o.value, 9).c_str());
      const char* unit = o.kind == OutputSpec::Kind::kForce     ? (rot ? "Nm" : "N")
                         : o.kind == OutputSpec::Kind::kVelocity ? (rot ? "rad/s" : "m/s")
                                                                 : (rot ? "rad" : "m");
      x_.PushAttribute("unit", unit);
      if (o.kind == OutputSpec::Kind::kForce) {
        x_.PushAttribute("M", Num(o.M, 9).c_str());
        x_.PushAttribute("D", Num(o.D, 9).c_str());
      }
      if (o.v_max != 0.0) x_.PushAttribute("v_max", Num(o.v_max, 9).c_str());
      if (o.a_max != 0.0) x_.PushAttribute("a_max", Num(o.a_max, 9).c_str());
      if (o.learn) x_.PushAttribute("learn", "true");
      x_.CloseElement();
    }
  }

  static std::string Held(const std::array<OutputSpec, 6>& outs) {
    std::string s;
    for (int i = 0; i < 6; ++i)
      if (outs[i].kind == OutputSpec::Kind::kHold) s += (s.empty() ? "" : " ") + std::string(kOutputNames[i]);
    return s;
  }

  void Skill(const Instruction& in) {
    const StateMachine& sm = *in.skill;
    const SkillInstance* si = FindSkill(skills_, &in);
    const std::string name = si ? si->name : sm.name;
    Handover("native", "external", in, true);
    Head("skill", in);
    x_.PushAttribute("name", name.c_str());
    if (!in.id.empty()) x_.PushAttribute("id", in.id.c_str());
    if (!in.arm2.empty()) x_.PushAttribute("arm2", in.arm2.c_str());
    x_.PushAttribute("sensor", in.sensor.c_str());
    x_.PushAttribute("source", RelativePath(in.skill_file, p_.folder).c_str());
    x_.PushAttribute("scxml", ("skills/" + name + ".scxml").c_str());
    x_.PushAttribute("level", sm.level == ControlLevel::kAcceleration ? "acceleration" : "velocity");
    x_.PushAttribute("force_limit", Num(sm.force_limit, 6).c_str());
    x_.PushAttribute("debounce_samples", sm.debounce_samples);
    x_.PushAttribute("arm_delay", Num(sm.arm_delay_s, 6).c_str());
    if (!sm.states.empty()) x_.PushAttribute("initial", sm.states.front().name.c_str());
    const Isometry3 X_WB_ = X_WB(in.arm);
    auto frame = [&](const std::string& id, const Isometry3& X_BF1, const Vector3& v) {
      x_.OpenElement("frame");
      x_.PushAttribute("id", id.c_str());
      const std::string to = BoundTo(si, false, id);
      if (!to.empty()) x_.PushAttribute("bound_to", to.c_str());
      if (!v.isZero()) x_.PushAttribute("velocity_world", NumList(v, 9).c_str());
      Pose("f1", "base", X_BF1);
      Pose("f1", "world", X_WB_ * X_BF1);
      x_.CloseElement();
    };
    auto tool = [&](const std::string& id, const Isometry3& X_ET) {
      x_.OpenElement("tool");
      x_.PushAttribute("id", id.c_str());
      const std::string to = BoundTo(si, true, id);
      if (!to.empty()) x_.PushAttribute("bound_to", to.c_str());
      PoseAttributes(X_ET);
      x_.CloseElement();
    };
    if (sm.two_arm()) {
      for (const ChainDecl& c : sm.chains) {
        x_.OpenElement("chain");
        x_.PushAttribute("id", c.id.c_str());
        x_.PushAttribute("base", c.base_arm < 0 ? "world" : c.base_arm == 0 ? in.arm.c_str() : in.arm2.c_str());
        x_.PushAttribute("tip", c.tip_arm == 0 ? in.arm.c_str() : in.arm2.c_str());
        if (c.base_arm < 0) x_.PushAttribute("frame", c.frame.c_str());
        x_.PushAttribute("tool", c.tool.c_str());
        if (c.base_arm >= 0)
          x_.PushComment(" f1: where the tip's tool is on the base arm's flange when the skill starts ");
        x_.CloseElement();
      }
      std::map<std::string, bool> done;
      for (const ChainDecl& c : sm.chains) {
        if (c.base_arm < 0 && !done[" f" + c.frame]) {
          done[" f" + c.frame] = true;
          frame(c.frame, c.X_RF1, Vector3::Zero());
        }
        if (!done[" t" + c.tool]) {
          done[" t" + c.tool] = true;
          tool(c.tool, c.X_ET);
        }
      }
    } else {
      std::map<std::string, bool> done;
      for (const SkillState& st : sm.states) {
        if (!done[" f" + st.motionframe]) {
          done[" f" + st.motionframe] = true;
          frame(st.motionframe, st.X_RF1, st.v_W_F1);
        }
        if (!done[" t" + st.tool]) {
          done[" t" + st.tool] = true;
          tool(st.tool, st.X_ET);
        }
      }
    }
    for (const SkillState& st : sm.states) {
      x_.OpenElement("state");
      x_.PushAttribute("id", st.name.c_str());
      if (!sm.two_arm()) {
        x_.PushAttribute("frame", st.motionframe.c_str());
        x_.PushAttribute("tool", st.tool.c_str());
      }
      x_.PushAttribute("timeout", Num(st.timeout_s, 6).c_str());
      if (!sm.two_arm()) {
        x_.PushAttribute("held", Held(st.outputs).c_str());
      } else {
        std::string held;
        for (size_t c = 0; c < sm.chains.size() && c < st.chain_outputs.size(); ++c)
          held += (c ? "; " : "") + sm.chains[c].id + ": " + Held(st.chain_outputs[c]);
        x_.PushAttribute("held", held.c_str());
      }
      if (st.tare) x_.PushAttribute("tare", "true");
      if (st.estimate_grasp) x_.PushAttribute("estimate_grasp", "true");
      for (const GripperAction& g : st.grippers) {
        x_.OpenElement("gripper");
        x_.PushAttribute("arm", g.arm == 0 ? in.arm.c_str() : in.arm2.c_str());
        x_.PushAttribute("action", g.close ? "close" : "open");
        if (!g.part.empty()) x_.PushAttribute("part", g.part.c_str());
        x_.CloseElement();
      }
      if (!sm.two_arm()) {
        Outputs(st.outputs, "");
      } else {
        for (size_t c = 0; c < sm.chains.size() && c < st.chain_outputs.size(); ++c)
          Outputs(st.chain_outputs[c], sm.chains[c].id);
      }
      if (st.has_orientation) {
        x_.OpenElement("orientation");
        x_.PushAttribute("quat_wxyz", QuatWxyz(st.q_F1F2.toRotationMatrix(), 9).c_str());
        x_.PushAttribute("w_max", Num(st.orientation_w_max, 9).c_str());
        x_.CloseElement();
      }
      for (const Transition& t : st.transitions) {
        x_.OpenElement("transition");
        x_.PushAttribute("to", t.target.c_str());
        x_.PushAttribute("when", t.when.Describe().c_str());
        std::string inc;
        for (const std::string& c : t.increments) inc += (inc.empty() ? "" : " ") + c;
        if (!inc.empty()) x_.PushAttribute("increment", inc.c_str());
        if (!t.fail_reason.empty()) x_.PushAttribute("reason", t.fail_reason.c_str());
        x_.CloseElement();
      }
      x_.CloseElement();
    }
    x_.CloseElement();
    Handover("external", "native", in, false);
  }

  const Project& p_;
  const std::vector<SkillInstance>& skills_;
  tinyxml2::XMLPrinter x_;
  int n_ = 0;
};

}  // namespace

std::string WriteProgramXml(const Project& project, const std::vector<SkillInstance>& skills) {
  return Writer(project, skills).Write();
}

}  // namespace fc::codegen
