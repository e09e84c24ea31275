#include "backend/codegen/scxml.h"

#include <tinyxml2.h>

#include <cmath>
#include <map>
#include <set>

#include "backend/codegen/format.h"
#include "backend/codegen/skill_text.h"

namespace fc::codegen {
namespace {

// ECMAScript identifiers from chain ids, counter and estimator names.
std::string Ident(const std::string& s) {
  std::string r;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    r += ok ? c : '_';
  }
  return r;
}

// A single-quoted ECMAScript string literal.
std::string Str(const std::string& s) {
  std::string r = "'";
  for (char c : s) {
    if (c == '\'' || c == '\\') r += '\\';
    r += c;
  }
  return r + "'";
}

// SCXML ids are XML IDs (NCName): skill state names like "shift-x+" are mapped, uniquely,
// and never onto the finals done and fail.
std::map<std::string, std::string> StateIds(const StateMachine& sm) {
  std::map<std::string, std::string> ids;
  std::set<std::string> taken = {"done", "fail"};
  for (const SkillState& st : sm.states) {
    std::string id;
    for (char c : st.name) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
      id += ok ? c : '_';
    }
    if (id.empty() || !((id[0] >= 'a' && id[0] <= 'z') || (id[0] >= 'A' && id[0] <= 'Z') || id[0] == '_'))
      id = "s_" + id;
    const std::string base = id;
    for (int n = 2; taken.count(id); ++n) id = base + "_" + std::to_string(n);
    taken.insert(id);
    ids[st.name] = id;
  }
  ids["done"] = "done";
  ids["fail"] = "fail";
  return ids;
}

// Describe() text inside an ECMAScript comment.
std::string Comment(const std::string& s) {
  std::string r = s;
  for (size_t p; (p = r.find("*/")) != std::string::npos;) r.replace(p, 2, "* /");
  return "/* " + r + " */ ";
}

std::string Channel(const char* what, const Condition& c) {
  return std::string("_event.data.") + what + "_" +
         (c.chain_name.empty() ? "" : Ident(c.chain_name) + "_") + kOutputNames[c.output];
}

std::string Compare(const std::string& lhs, bool greater, double threshold) {
  return lhs + (greater ? " >= " : " <= ") + Num(threshold, 9);
}

std::string Expression(const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::kForce:
      return "(_event.data.t_state >= arm_delay && " + Compare(Channel("F", c), c.greater, c.threshold) + ")";
    case Condition::Kind::kPosition:
      return Compare(Channel("y", c), c.greater, c.threshold);
    case Condition::Kind::kTravel:
      return Compare(Channel("travel", c), c.greater, c.threshold);
    case Condition::Kind::kTime:
      return Compare("_event.data.t_state", c.greater, c.threshold);
    case Condition::Kind::kCounter:
      return Compare("count_" + Ident(c.name), c.greater, c.threshold);
    case Condition::Kind::kConverged:
      return "_event.data.converged_" + Ident(c.name) + " === true";
    case Condition::Kind::kGripped:
      return "_event.data.gripper_" + Ident(c.name) + (c.greater ? " === 1" : " === 0");
    case Condition::Kind::kAll:
    case Condition::Kind::kAny: {
      if (c.children.empty()) return c.kind == Condition::Kind::kAll ? "true" : "false";
      std::string s = "(";
      for (size_t i = 0; i < c.children.size(); ++i)
        s += (i ? (c.kind == Condition::Kind::kAll ? " && " : " || ") : "") + Expression(c.children[i]);
      return s + ")";
    }
  }
  return "false";
}

void Counters(const Condition& c, std::set<std::string>* out) {
  if (c.kind == Condition::Kind::kCounter) out->insert(c.name);
  for (const Condition& k : c.children) Counters(k, out);
}

// {velocity: -0.02} etc. for one output.
std::string OutputObject(const OutputSpec& o) {
  switch (o.kind) {
    case OutputSpec::Kind::kHold: return "";
    case OutputSpec::Kind::kPosition: return "{position: " + Num(o.value, 9) + "}";
    case OutputSpec::Kind::kVelocity:
      return "{velocity: " + Num(o.value, 9) + (o.learn ? ", learn: true" : "") + "}";
    case OutputSpec::Kind::kForce:
      return "{force: " + Num(o.value, 9) + ", M: " + Num(o.M, 9) + ", D: " + Num(o.D, 9) + "}";
  }
  return "";
}

std::string OutputsObject(const std::array<OutputSpec, 6>& outputs) {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    const std::string o = OutputObject(outputs[i]);
    if (!o.empty()) s += std::string(", ") + kOutputNames[i] + ": " + o;
  }
  return s;
}

std::string ConstraintsObject(const StateMachine& sm, const SkillState& st) {
  std::string s = "({state: " + Str(st.name) + ", timeout: " + Num(st.timeout_s, 6);
  if (!sm.two_arm()) {
    s += ", frame: " + Str(st.motionframe) + ", tool: " + Str(st.tool) + OutputsObject(st.outputs);
  } else {
    for (size_t c = 0; c < sm.chains.size() && c < st.chain_outputs.size(); ++c)
    {
      const std::string o = OutputsObject(st.chain_outputs[c]);  // ", x: {...}, ..." or ""
      s += ", " + Ident(sm.chains[c].id) + ": {" + (o.empty() ? o : o.substr(2)) + "}";
    }
  }
  if (st.has_orientation) {
    const Quaternion q = CanonicalQuaternion(st.q_F1F2.toRotationMatrix());
    s += ", orientation: {quat_wxyz: [" + Num(q.w(), 9) + ", " + Num(q.x(), 9) + ", " +
         Num(q.y(), 9) + ", " + Num(q.z(), 9) + "], w_max: " + Num(st.orientation_w_max, 9) + "}";
  }
  if (st.tare) s += ", tare: true";
  if (st.estimate_grasp) s += ", estimate_grasp: true";
  if (!st.grippers.empty()) {
    s += ", grippers: [";
    for (size_t k = 0; k < st.grippers.size(); ++k) {
      const GripperAction& g = st.grippers[k];
      s += std::string(k ? ", " : "") + "{arm: " + Str(g.arm == 0 ? "arm" : "arm2") +
           ", action: " + Str(g.close ? "close" : "open") +
           (g.part.empty() ? "" : ", part: " + Str(g.part)) + "}";
    }
    s += "]";
  }
  return s + "})";
}

std::string ConstraintsText(const StateMachine& sm, const SkillState& st) {
  std::string s;
  if (!sm.two_arm()) {
    s = st.motionframe + " -> " + st.tool + ": " + DescribeOutputs(st.outputs);
  } else {
    for (size_t c = 0; c < sm.chains.size() && c < st.chain_outputs.size(); ++c)
      s += (c ? " | chain " : "chain ") + sm.chains[c].id + ": " + DescribeOutputs(st.chain_outputs[c]);
  }
  if (st.has_orientation) s += "; orientation of f2 in f1 (shortest rotation)";
  for (const GripperAction& g : st.grippers)
    s += std::string("; gripper ") + (g.arm == 0 ? "arm" : "arm2") + (g.close ? " close" : " open") +
         (g.part.empty() ? "" : " on " + g.part);
  if (st.tare) s += "; tare the sensors";
  if (st.estimate_grasp) s += "; estimate the grasp offset";
  return s;
}

void Element(tinyxml2::XMLPrinter& p, const char* name,
             std::initializer_list<std::pair<const char*, std::string>> attrs) {
  p.OpenElement(name);
  for (const auto& [k, v] : attrs) p.PushAttribute(k, v.c_str());
  p.CloseElement();
}

void Assign(tinyxml2::XMLPrinter& p, const std::string& location, const std::string& expr) {
  Element(p, "assign", {{"location", location}, {"expr", expr}});
}

void Log(tinyxml2::XMLPrinter& p, const std::string& label, const std::string& text) {
  Element(p, "log", {{"label", label}, {"expr", Str(text)}});
}

}  // namespace

std::string ScxmlCondition(const Condition& c) { return Comment(c.Describe()) + Expression(c); }

std::string WriteScxml(const StateMachine& sm, const std::string& name_in) {
  const std::string name = name_in.empty() ? sm.name : name_in;
  tinyxml2::XMLPrinter p;
  p.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
  p.PushComment((" skill " + name + ": generated by `forcecell generate` (backend/codegen/scxml.h).\n"
                 "     Event `sample` every 4 ms from the external controller's monitor, _event.data:\n"
                 "     t_state [s], f_norm [N], F_<dir> [N|Nm], y_<dir> [m|rad], travel_<dir> [m|rad],\n"
                 "     converged_<estimator>, gripper_arm / gripper_arm2 (-1 moving, 0 empty, 1 holding);\n"
                 "     <dir> in x y z rx ry rz of f2 in f1, two-arm skills F_<chain>_<dir>. SI units.\n"
                 "     Transitions are tried in document order: force limit, the skill's, timeout.\n"
                 "     Force conditions are armed arm_delay after entry; debounce_samples consecutive\n"
                 "     samples are the sender's part. done / fail hand back to the native controller. ")
                    .c_str());
  p.OpenElement("scxml");
  p.PushAttribute("xmlns", "http://www.w3.org/2005/07/scxml");
  p.PushAttribute("version", "1.0");
  p.PushAttribute("datamodel", "ecmascript");
  p.PushAttribute("name", name.c_str());
  std::map<std::string, std::string> ids = StateIds(sm);
  p.PushAttribute("initial", sm.states.empty() ? "done" : ids[sm.states.front().name].c_str());

  std::set<std::string> counters;
  for (const SkillState& st : sm.states)
    for (const Transition& t : st.transitions) {
      Counters(t.when, &counters);
      for (const std::string& c : t.increments) counters.insert(c);
    }
  p.OpenElement("datamodel");
  Element(p, "data", {{"id", "skill"}, {"expr", Str(name)}});
  Element(p, "data", {{"id", "level"}, {"expr", Str(sm.level == ControlLevel::kAcceleration ? "acceleration" : "velocity")}});
  Element(p, "data", {{"id", "force_limit"}, {"expr", Num(sm.force_limit, 6)}});
  Element(p, "data", {{"id", "arm_delay"}, {"expr", Num(sm.arm_delay_s, 6)}});
  Element(p, "data", {{"id", "debounce_samples"}, {"expr", std::to_string(sm.debounce_samples)}});
  for (const std::string& c : counters) Element(p, "data", {{"id", "count_" + Ident(c)}, {"expr", "0"}});
  Element(p, "data", {{"id", "constraints"}, {"expr", "null"}});
  Element(p, "data", {{"id", "reason"}, {"expr", "''"}});
  p.CloseElement();

  for (const SkillState& st : sm.states) {
    p.OpenElement("state");
    p.PushAttribute("id", ids[st.name].c_str());
    p.OpenElement("onentry");
    Assign(p, "constraints", ConstraintsObject(sm, st));
    Log(p, st.name, ConstraintsText(sm, st));
    p.CloseElement();

    // the always-on force limit first, as StateMonitor::Check
    p.OpenElement("transition");
    p.PushAttribute("event", "sample");
    p.PushAttribute("cond", (Comment("|F| > " + Num(sm.force_limit, 3) + " N (force limit)") +
                             "_event.data.f_norm > force_limit").c_str());
    p.PushAttribute("target", "fail");
    Assign(p, "reason", Str("safety force limit " + Num(sm.force_limit, 3) + " N in state " + st.name));
    p.CloseElement();

    for (const Transition& t : st.transitions) {
      p.OpenElement("transition");
      p.PushAttribute("event", "sample");
      p.PushAttribute("cond", ScxmlCondition(t.when).c_str());
      p.PushAttribute("target", ids.count(t.target) ? ids[t.target].c_str() : "fail");
      for (const std::string& c : t.increments) Assign(p, "count_" + Ident(c), "count_" + Ident(c) + " + 1");
      if (t.target == "fail")
        Assign(p, "reason", Str((t.fail_reason.empty() ? "failure transition" : t.fail_reason) + ": " +
                                t.when.Describe()));
      p.CloseElement();
    }

    p.OpenElement("transition");
    p.PushAttribute("event", "sample");
    p.PushAttribute("cond", (Comment("t_state > " + Num(st.timeout_s, 3) + " s (timeout)") +
                             "_event.data.t_state > " + Num(st.timeout_s, 9)).c_str());
    p.PushAttribute("target", "fail");
    Assign(p, "reason", Str("timeout: state " + st.name + " ran " + Num(st.timeout_s, 3) + " s"));
    p.CloseElement();
    p.CloseElement();  // state
  }

  p.OpenElement("final");
  p.PushAttribute("id", "done");
  p.OpenElement("onentry");
  Log(p, "done", "skill " + name + " succeeded: hand back to the native controller");
  p.CloseElement();
  p.CloseElement();
  p.OpenElement("final");
  p.PushAttribute("id", "fail");
  p.OpenElement("onentry");
  Element(p, "log", {{"label", "fail"}, {"expr", "reason"}});
  p.CloseElement();
  p.CloseElement();
  p.CloseElement();  // scxml
  return p.CStr();
}

}  // namespace fc::codegen
