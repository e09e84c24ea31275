#include "backend/skills/program.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

#include "station/errors.h"
#include "station/xml_util.h"

namespace fc {
namespace {

using xmlio::Element;
namespace fs = std::filesystem;

// Pose of a station frame in the robot base frame of `arm`'s robot.
Isometry3 FrameInRobotBase(const StationModel& st, const std::string& arm_name,
                           const std::string& frame) {
  const std::string robot = arm_name.substr(0, arm_name.find('/'));
  return st.RobotPlacement(robot).X_WB.inverse() * st.NominalFramePose(frame);
}

void CheckArm(const StationModel& st, const Element& e, const std::string& arm,
              const std::string& field = "@arm") {
  const size_t slash = arm.find('/');
  const int r = slash == std::string::npos ? -1 : st.FindRobot(arm.substr(0, slash));
  if (r >= 0) {
    for (const ArmModel& a : st.robots[r].arms)
      if (a.name == arm.substr(slash + 1)) return;
  }
  e.Fail(field, "unknown arm '" + arm + "' (expected <robot>/<arm>)");
}

void CheckFrame(const StationModel& st, const Element& e, const char* attr,
                const std::string& frame) {
  if (st.FindFrame(frame) == nullptr)
    e.Fail(std::string("@") + attr, "unknown station frame '" + frame + "'");
}

void CheckTool(const StationModel& st, const Element& e, const std::string& tool,
               const std::string& arm, const std::string& field = "@tool") {
  const ToolSpec* t = st.FindTool(tool);
  if (t == nullptr) e.Fail(field, "unknown station tool '" + tool + "'");
  if (t->robot + "/" + t->arm != arm)
    e.Fail(field, "tool '" + tool + "' is mounted on " + t->robot + "/" + t->arm + ", not " + arm);
}

}  // namespace

Project LoadProject(const std::string& path_in) {
  fs::path path(path_in);
  if (fs::is_directory(path)) path /= "project.xml";
  Project p;
  p.file = path.string();
  p.folder = path.parent_path().string();
  tinyxml2::XMLDocument doc;
  const Element root(xmlio::LoadDocument(&doc, p.file, "project"), p.file, "project");
  root.AllowAttributes({"version", "name"});
  root.AllowChildren({"description", "station", "program", "success"});
  if (root.Number("version") != kProjectFormatVersion)
    root.Fail("@version", "unsupported project format version");
  p.name = root.String("name");
  for (const Element& d : root.Children("description")) {
    d.AllowAttributes({});
    p.description = d.Text();
  }
  const std::vector<Element> st = root.Children("station");
  if (st.size() != 1) root.Fail("station", "exactly one <station file=\"...\"/> is required");
  st[0].AllowAttributes({"file"});
  p.station = CompileStation(LoadStationSpec(ResolvePath(st[0].String("file"), p.folder)));
  const StationModel& S = p.station;

  const std::vector<Element> progs = root.Children("program");
  if (progs.size() != 1) root.Fail("program", "exactly one <program> is required");
  auto parse = [&](const Element& e) {
    const std::string kind = e.Name();
    Instruction in;
    in.line = e.line();
    if (kind == "movej") {
      e.AllowAttributes({"arm", "target", "tool", "q_deg", "speed"});
      in.kind = Instruction::Kind::kMoveJ;
      in.arm = e.String("arm");
      CheckArm(S, e, in.arm);
      if (e.Has("q_deg") == e.Has("target"))
        e.Fail("", "needs exactly one of target=\"<frame>\" or q_deg=\"...\"");
      if (e.Has("target")) {
        in.target = e.String("target");
        CheckFrame(S, e, "target", in.target);
        in.tool = e.String("tool");
        CheckTool(S, e, in.tool, in.arm);
      } else {
        in.q_target = e.Numbers("q_deg");
        for (double& v : in.q_target) v *= M_PI / 180.0;
      }
      in.speed = e.Number("speed", 0.5);
      if (in.speed <= 0 || in.speed > 1) e.Fail("@speed", "MoveJ speed is a fraction in (0, 1]");
      in.label = "movej " + (in.target.empty() ? std::string("joints") : in.target);
    } else if (kind == "movel") {
      e.AllowAttributes({"arm", "target", "tool", "speed", "rot_speed_deg", "wobj_arm",
                         "wobj_tool", "wobj_frame"});
      in.kind = Instruction::Kind::kMoveL;
      in.arm = e.String("arm");
      CheckArm(S, e, in.arm);
      in.target = e.String("target");
      CheckFrame(S, e, "target", in.target);
      in.tool = e.String("tool");
      CheckTool(S, e, in.tool, in.arm);
      if (e.Has("wobj_arm") || e.Has("wobj_tool") || e.Has("wobj_frame")) {
        // A target on a work object another arm carries: all three name it.
        in.wobj_arm = e.String("wobj_arm");
        CheckArm(S, e, in.wobj_arm, "@wobj_arm");
        if (in.wobj_arm == in.arm) e.Fail("@wobj_arm", "must be another arm than " + in.arm);
        in.wobj_tool = e.String("wobj_tool");
        CheckTool(S, e, in.wobj_tool, in.wobj_arm, "@wobj_tool");
        in.wobj_frame = e.String("wobj_frame");
        CheckFrame(S, e, "wobj_frame", in.wobj_frame);
      }
      in.speed = e.Number("speed", 0.1);
      in.rot_speed = e.Number("rot_speed_deg", 60.0) * M_PI / 180.0;
      if (in.speed <= 0 || in.speed > 2.0) e.Fail("@speed", "MoveL speed must be in (0, 2] m/s");
      in.label = "movel " + in.target;
    } else if (kind == "grip") {
      e.AllowAttributes({"arm", "part", "offset_xyz", "offset_rpy_deg"});
      in.kind = Instruction::Kind::kGrip;
      in.grasp_offset = XyzRpy(e.Vec3("offset_xyz", Vector3::Zero()),
                               e.Vec3("offset_rpy_deg", Vector3::Zero()) * (M_PI / 180.0));
      in.arm = e.String("arm");
      CheckArm(S, e, in.arm);
      // Without a part the fingers close on nothing (to push with them, thesis 3.3's nuts).
      in.part = e.String("part", "");
      if (!in.part.empty() && S.FindPart(in.part) == nullptr)
        e.Fail("@part", "unknown part '" + in.part + "'");
      in.label = in.part.empty() ? "close gripper" : "grip " + in.part;
    } else if (kind == "release") {
      e.AllowAttributes({"arm"});
      in.kind = Instruction::Kind::kRelease;
      in.arm = e.String("arm");
      CheckArm(S, e, in.arm);
      in.label = "release";
    } else if (kind == "couple" || kind == "uncouple") {
      // A tool change's lock at the tool stand (thesis 3.3): one or more couplers at once.
      e.AllowAttributes({"arm", "coupler"});
      in.kind = kind == "couple" ? Instruction::Kind::kCouple : Instruction::Kind::kUncouple;
      in.arm = e.String("arm");
      CheckArm(S, e, in.arm);
      std::istringstream names(e.String("coupler"));
      in.label = kind;
      int robot = -1, arm = -1;
      S.FindArm(in.arm, &robot, &arm);
      const RobotModel& rm = S.robots[robot];
      for (std::string name; names >> name;) {
        const CouplerSpec* c = S.FindCoupler(name);
        if (c == nullptr) e.Fail("@coupler", "unknown coupler '" + name + "'");
        // on this arm's flange or what it carries (a gripper, a finger)
        if (S.spec.robots[robot].name != c->robot || rm.ArmCarrying(rm.FindLink(c->link)) != arm)
          e.Fail("@coupler", "'" + name + "' is on " + c->robot + "/" + c->link + ", not on " + in.arm +
                                 "'s flange or what it carries");
        if (std::find(in.couplers.begin(), in.couplers.end(), name) != in.couplers.end())
          e.Fail("@coupler", "'" + name + "' named twice");
        in.couplers.push_back(name);
        in.label += " " + name;
        in.duration = std::max(in.duration, c->lock_time);  // the slowest lock
      }
      if (in.couplers.empty()) e.Fail("@coupler", "names no coupler");
    } else if (kind == "wait") {
      e.AllowAttributes({"duration"});
      in.kind = Instruction::Kind::kWait;
      in.duration = e.Number("duration");
      if (in.duration < 0) e.Fail("@duration", "must be >= 0");
      in.label = "wait";
    } else {
      e.AllowAttributes({"arm", "arm2", "file", "sensor", "grasp_truth", "id"});
      e.AllowChildren({"bind"});
      in.kind = Instruction::Kind::kSkill;
      if (e.Has("id")) {
        // a name in RAPID too (end_<id>, 32 characters, case-blind) and in program.xml's if=
        in.id = e.String("id");
        bool ok = !in.id.empty() && in.id.size() <= 28 && std::isalpha(static_cast<unsigned char>(in.id[0]));
        for (char c : in.id) ok &= std::isalnum(static_cast<unsigned char>(c)) || c == '_';
        if (!ok) e.Fail("@id", "'" + in.id + "' is no id: a letter, then letters, digits or _, at most 28");
      }
      in.arm = e.String("arm");
      CheckArm(S, e, in.arm);
      in.sensor = e.String("sensor");
      // One sensor, or for a two-arm skill several (each chain uses the one on its tip arm).
      std::istringstream names(in.sensor);
      std::string name;
      int count = 0;
      while (names >> name) {
        ++count;
        if (S.FindSensor(name) == nullptr && S.FindForceEstimator(name) == nullptr)
          e.Fail("@sensor", "unknown sensor '" + name + "'");
      }
      if (count == 0) e.Fail("@sensor", "names no sensor");
      if (count > 1 && !e.Has("arm2")) e.Fail("@sensor", "several sensors need a two-arm skill (arm2)");
      in.skill_file = ResolvePath(e.String("file"), p.folder);
      if (e.Has("grasp_truth")) {
        in.grasp_truth = e.String("grasp_truth");
        CheckFrame(S, e, "grasp_truth", in.grasp_truth);
        if (S.FindPart(S.FindFrame(in.grasp_truth)->attached_to) == nullptr)
          e.Fail("@grasp_truth", "must be a frame attached to a part");
      }
      auto sm = std::make_shared<StateMachine>(LoadSkillFile(in.skill_file));
      if (sm->two_arm() != e.Has("arm2"))
        e.Fail("@arm2", sm->two_arm() ? "the skill has chains on two arms: name the second arm"
                                      : "the skill uses one arm");
      if (e.Has("arm2")) {
        in.arm2 = e.String("arm2");
        CheckArm(S, e, in.arm2);
        if (in.arm2 == in.arm) e.Fail("@arm2", "must differ from arm");
        for (ChainDecl& c : sm->chains) {
          // chains whose f1 is in the world are bound like one-arm frames; tools to their arm
          for (const Element& b : e.Children("bind")) {
            // (bad bindings are reported by the checks below)
            if (!b.Has("to")) continue;
            if (b.Has("frame") && b.String("frame") == c.frame && c.base_arm < 0 &&
                S.FindFrame(b.String("to")) != nullptr)
              c.X_RF1 = FrameInRobotBase(S, in.arm, b.String("to"));
            if (b.Has("tool") && b.String("tool") == c.tool && S.FindTool(b.String("to")) != nullptr)
              c.X_ET = S.FindTool(b.String("to"))->X_ET;
          }
        }
      }
      if (sm->name.empty()) sm->name = fs::path(in.skill_file).stem().string();
      // Bindings replace the skill's frames and tools with the station's (thesis 6.4: the
      // engineering tool fills them from the station).
      for (const Element& b : e.Children("bind")) {
        b.AllowAttributes({"frame", "tool", "to"});
        const std::string to = b.String("to");
        if (b.Has("frame") == b.Has("tool")) b.Fail("", "bind needs exactly one of frame= or tool=");
        in.bindings.push_back({b.Has("tool"), b.String(b.Has("tool") ? "tool" : "frame"), to});
        if (b.Has("frame")) {
          CheckFrame(S, b, "to", to);
          bool used = sm->BindFrame(b.String("frame"), FrameInRobotBase(S, in.arm, to),
                                    S.FrameVelocity(to));
          for (const ChainDecl& c : sm->chains) used |= c.frame == b.String("frame");
          if (!used)
            b.Fail("@frame", "no state of the skill uses a frame '" + b.String("frame") + "'");
        } else {
          if (sm->two_arm()) {
            bool used = false;
            for (const ChainDecl& c : sm->chains)
              if (c.tool == b.String("tool")) {
                CheckTool(S, b, to, c.tip_arm == 0 ? in.arm : in.arm2);
                used = true;
              }
            if (!used) b.Fail("@tool", "no chain of the skill uses a tool '" + b.String("tool") + "'");
          } else {
            CheckTool(S, b, to, in.arm);
            if (!sm->BindTool(b.String("tool"), S.FindTool(to)->X_ET))
              b.Fail("@tool", "no state of the skill uses a tool '" + b.String("tool") + "'");
          }
        }
      }
      in.skill = sm;
      in.label = "skill " + sm->name;
    }
    return in;
  };
  // <task name="..."> groups instructions into one row of the report's task table (thesis
  // Table 3.1: "Pick yellow box", "Lift and turn ..."); tasks do not nest (a <task> is no
  // child of a <task>).
  std::map<std::string, int> reference_line;  // where a task's reference_s was first given
  auto task_name = [&p, &reference_line](const Element& t) {
    t.AllowAttributes({"name", "reference_s"});
    const std::string name = t.String("name");
    if (name.empty()) t.Fail("@name", "a task needs a name");
    if (t.Has("reference_s")) {
      const double ref = t.Number("reference_s");
      if (!(ref > 0.0)) t.Fail("@reference_s", "a reference time must be > 0 s");
      const auto [it, added] = p.task_reference_s.emplace(name, ref);
      if (added) reference_line[name] = t.line();
      if (!added && it->second != ref) {
        char given[32];
        std::snprintf(given, sizeof given, "%g", it->second);
        t.Fail("@reference_s", "task '" + name + "' already has reference_s " + given +
                                   " (line " + std::to_string(reference_line[name]) + ")");
      }
    }
    return name;
  };
  // Where instructions stand: <program>, <task>, <sequence> and <if>. Native instructions,
  // skills and <if> everywhere; <parallel> outside sequences; <task> outside tasks.
  auto allowed = [](bool in_sequence, bool in_task) {
    std::vector<const char*> v = {"movej", "movel", "grip", "release", "couple", "uncouple", "wait", "skill", "if"};
    if (!in_sequence) v.push_back("parallel");
    if (!in_task) v.push_back("task");
    return v;
  };
  // Skills with an id: where each was given (ids are unique in the program), and which an
  // <if> may name: those before it, outside parallel blocks or earlier in its own sequence
  // (another arm's sequence may not have run its skill yet).
  std::map<std::string, int> id_line;  // by the id in lower case: unique ignoring case, as RAPID names are
  auto lower = [](std::string id) {
    for (char& c : id) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return id;
  };
  std::map<std::string, const StateMachine*> visible;
  struct Context {
    std::string task;
    std::vector<RunCondition> conditions;
    std::string sequence_arm;  // "" outside parallel blocks
  };
  std::function<void(const Element&, const Context&, std::vector<Instruction>*)> walk;
  walk = [&](const Element& e, const Context& ctx, std::vector<Instruction>* out) {
    const bool in_sequence = !ctx.sequence_arm.empty();
    if (e.Name() == "task") {
      Context c = ctx;
      c.task = task_name(e);
      e.AllowChildren(allowed(in_sequence, true));
      for (const Element& x : e.Children()) walk(x, c, out);
      return;
    }
    if (e.Name() == "if") {
      e.AllowAttributes({"skill", "ended_in"});
      e.AllowChildren(allowed(in_sequence, !ctx.task.empty()));
      RunCondition rc{e.String("skill"), e.String("ended_in")};
      const auto it = visible.find(rc.skill_id);
      if (it == visible.end())
        e.Fail("@skill", id_line.count(lower(rc.skill_id))
                             ? "skill '" + rc.skill_id + "' (line " + std::to_string(id_line[lower(rc.skill_id)]) +
                                   ") runs in another arm's sequence of this parallel block: it may not have ended here"
                             : "no skill with id '" + rc.skill_id + "' runs before this <if>");
      const StateMachine& sm = *it->second;
      const int st = sm.FindState(rc.state);
      if (st < 0) e.Fail("@ended_in", "skill '" + rc.skill_id + "' (" + sm.name + ") has no state '" + rc.state + "'");
      bool ends = false;
      for (const Transition& t : sm.states[st].transitions) ends |= t.target == "done";
      if (!ends) e.Fail("@ended_in", "state '" + rc.state + "' of " + sm.name + " never ends the skill (no transition to done)");
      if (e.Children().empty()) e.Fail("", "an <if> needs instructions");
      Context c = ctx;
      c.conditions.push_back(rc);
      for (const Element& x : e.Children()) walk(x, c, out);
      return;
    }
    if (e.Name() != "parallel") {
      Instruction in = parse(e);
      if (in_sequence) {
        if (in.kind == Instruction::Kind::kWait) in.arm = ctx.sequence_arm;
        if (in.arm != ctx.sequence_arm) e.Fail("@arm", "is " + in.arm + " in the sequence of " + ctx.sequence_arm);
        // a one-arm skill runs in its arm's sequence; a two-arm skill drives both arms
        if (in.kind == Instruction::Kind::kSkill && in.skill->two_arm())
          e.Fail("@arm2", "a two-arm skill cannot run in one arm's sequence");
      }
      if (!in.id.empty()) {
        const std::string key = lower(in.id);
        if (id_line.count(key))
          e.Fail("@id", "skill id '" + in.id + "' is already given at line " + std::to_string(id_line[key]));
        id_line[key] = in.line;
        visible[in.id] = in.skill.get();
      }
      in.task = ctx.task;
      in.conditions = ctx.conditions;
      out->push_back(std::move(in));
      return;
    }
    // Arms working at the same time (thesis 3.3): one sequence of native instructions and
    // one-arm skills per arm.
    e.AllowAttributes({});
    e.AllowChildren({"sequence"});
    Instruction par;
    par.kind = Instruction::Kind::kParallel;
    par.line = e.line();
    par.label = "parallel";
    par.task = ctx.task;
    par.conditions = ctx.conditions;
    std::vector<std::string> arms;
    const std::map<std::string, const StateMachine*> before = visible;
    std::map<std::string, const StateMachine*> after = visible;
    for (const Element& q : e.Children("sequence")) {
      q.AllowAttributes({"arm"});
      q.AllowChildren(allowed(true, !ctx.task.empty()));
      const std::string arm = q.String("arm");
      CheckArm(S, q, arm);
      for (const std::string& other : arms)
        if (other == arm) q.Fail("@arm", "two sequences for " + arm);
      arms.push_back(arm);
      visible = before;
      Context c = ctx;
      c.sequence_arm = arm;
      std::vector<Instruction> seq;
      for (const Element& x : q.Children()) walk(x, c, &seq);
      after.insert(visible.begin(), visible.end());
      par.branches.push_back(std::move(seq));
    }
    visible = after;
    if (par.branches.size() < 2) e.Fail("sequence", "a <parallel> needs sequences for two arms");
    out->push_back(std::move(par));
  };
  progs[0].AllowChildren(allowed(false, false));
  for (const Element& e : progs[0].Children()) walk(e, Context{}, &p.program);
  for (const Element& s : root.Children("success")) {
    s.AllowChildren({"pose"});
    for (const Element& e : s.Children("pose")) {
      e.AllowAttributes({"part_frame", "target_frame", "tolerance"});
      PoseCriterion c;
      c.part_frame = e.String("part_frame");
      c.target_frame = e.String("target_frame");
      CheckFrame(S, e, "part_frame", c.part_frame);
      CheckFrame(S, e, "target_frame", c.target_frame);
      if (S.FindPart(S.FindFrame(c.part_frame)->attached_to) == nullptr)
        e.Fail("@part_frame", "must be a frame attached to a part");
      c.tolerance = e.Number("tolerance", c.tolerance);
      c.line = e.line();
      p.success.push_back(c);
    }
  }
  return p;
}

}  // namespace fc
