#include "backend/codegen/rapid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "backend/codegen/format.h"
#include "station/errors.h"
#include "station/kinematics.h"

namespace fc::codegen {
namespace {

constexpr int kMm = 3;    // robtarget positions to the micrometre
constexpr int kQ = 6;
constexpr double kDefaultToolMass = 0.1;  // [kg] when the URDF has nothing beyond the flange

struct ArmRef {
  int robot = -1, arm = -1;
  const ArmModel& model(const StationModel& S) const { return S.robots[robot].arms[arm]; }
};

ArmRef Arm(const StationModel& S, const std::string& name) {
  ArmRef r;
  FC_DEMAND(S.FindArm(name, &r.robot, &r.arm));  // LoadProject checked every arm
  return r;
}

std::string Pos(const Vector3& p_m) {
  return "[" + Num(p_m.x() * 1000.0, kMm) + "," + Num(p_m.y() * 1000.0, kMm) + "," +
         Num(p_m.z() * 1000.0, kMm) + "]";
}

std::string Quat(const Matrix3& R) {
  const Quaternion q = CanonicalQuaternion(R);
  return "[" + Num(q.w(), kQ) + "," + Num(q.x(), kQ) + "," + Num(q.y(), kQ) + "," + Num(q.z(), kQ) + "]";
}

std::string PoseText(const Isometry3& X) { return "[" + Pos(X.translation()) + "," + Quat(X.linear()) + "]"; }

// The arm's joint values at the station's initial configuration [rad].
std::vector<double> InitialArmQ(const StationModel& S, const ArmRef& a) {
  const Eigen::VectorXd q = S.InitialQ(a.robot);
  std::vector<double> out;
  const RobotModel& m = S.robots[a.robot];
  for (int j : a.model(S).joints) out.push_back(q[m.joints[j].q_index]);
  return out;
}

std::string Extax(const StationModel& S, const ArmRef& a) {
  std::string e = "[";
  const std::vector<double> q = InitialArmQ(S, a);
  // 7-axis arms (YuMi): eax_a is the arm angle, the third joint along the chain
  e += q.size() == 7 ? Num(q[2] * 180.0 / M_PI, 3) : "9E+09";
  return e + ",9E+09,9E+09,9E+09,9E+09,9E+09]";
}

std::string Robconf(const StationModel& S, const ArmRef& a) {
  return a.model(S).joints.size() == 7 ? "[0,0,0,4]" : "[0,0,0,0]";
}

// The fixture a frame hangs on (through other frames), or nullptr (world, part, sensor,
// robot link, a conveyor: those targets are in wobj0).
const FixtureSpec* FixtureOf(const StationModel& S, const std::string& frame) {
  std::string a = frame;
  for (int guard = 0; guard < 1000; ++guard) {
    const FrameSpec* f = S.FindFrame(a);
    if (f == nullptr) break;
    a = f->attached_to;
    if (const FixtureSpec* x = S.FindFixture(a)) return x->IsConveyor() ? nullptr : x;
  }
  return nullptr;
}

Isometry3 X_WB(const StationModel& S, const std::string& arm) {
  return S.RobotPlacement(arm.substr(0, arm.find('/'))).X_WB;
}

// tload of a tool on `arm`: the links beyond the flange at the initial configuration.
std::string ToolLoad(const StationModel& S, const std::string& arm, const ToolSpec& t) {
  const ArmRef a = Arm(S, arm);
  const RobotModel& m = S.robots[a.robot];
  const int flange = a.model(S).flange_link;
  std::vector<Isometry3> X_BL;
  ComputeLinkPoses(m, S.InitialQ(a.robot), &X_BL);
  double mass = 0.0;
  Vector3 sum = Vector3::Zero();
  for (size_t l = 0; l < m.links.size(); ++l) {
    bool beyond = false;
    for (int k = static_cast<int>(l); k >= 0;) {
      const int j = m.links[k].parent_joint;
      if (j < 0) break;
      k = m.joints[j].parent_link;
      if (k == flange) {
        beyond = true;
        break;
      }
    }
    if (!beyond) continue;
    const double ml = m.links[l].inertial.mass;
    const Vector3 p_ECm = X_BL[flange].inverse() * (X_BL[l] * m.links[l].inertial.p_LCm);
    mass += ml;
    sum += ml * p_ECm;
  }
  Vector3 cog = mass > 0 ? Vector3(sum / mass) : Vector3(t.X_ET.translation());
  if (mass <= 0) mass = kDefaultToolMass;
  return "[" + Num(mass, 4) + "," + Pos(cog) + ",[1,0,0,0],0,0,0]";
}

const char* const kStandardSpeeds[] = {"5",   "10",  "20",   "30",   "40",   "50",   "60",
                                       "80",  "100", "150",  "200",  "300",  "400",  "500",
                                       "600", "800", "1000", "1500", "2000", "2500", "3000",
                                       "4000", "5000", "6000", "7000"};

// A MoveL's speeddata name, and its declaration when it is not predefined.
std::string SpeedName(const Instruction& in, std::string* decl) {
  const std::string v = Num(in.speed * 1000.0, 1);
  const std::string r = Num(in.rot_speed * 180.0 / M_PI, 1);
  if (r == "500")
    for (const char* s : kStandardSpeeds)
      if (v == s) return "v" + v;
  std::string name = "v" + v + "_r" + r;
  for (char& c : name)
    if (c == '.') c = '_';
  *decl = "  CONST speeddata " + name + " := [" + v + "," + r + ",5000,1000];";
  return name;
}

struct Segment {
  const Instruction* in;
  std::set<std::string> arms;  // empty: every arm (a wait outside parallel blocks)
  bool multi() const { return arms.size() != 1; }
};

class ModuleWriter {
 public:
  ModuleWriter(const Project& p, const std::vector<SkillInstance>& skills, std::string arm,
               std::vector<std::string> tasks)
      : p_(p), S_(p.station), skills_(skills), arm_(std::move(arm)), tasks_(std::move(tasks)),
        ref_(Arm(S_, arm_)) {}

  std::string Write(const std::vector<Segment>& segments) {
    const bool sync = tasks_.size() > 1;
    int syncs = 0;
    for (size_t i = 0; i < segments.size(); ++i) {
      const Segment& s = segments[i];
      if (sync && (i == 0 ? s.multi() : s.multi() || segments[i - 1].multi() ||
                                            s.arms != segments[i - 1].arms))
        SyncPoint(++syncs);
      if (s.arms.empty() || s.arms.count(arm_)) Top(*s.in);
    }
    if (sync && !segments.empty()) SyncPoint(++syncs);
    Guard({});

    std::ostringstream o;
    const std::string task = RapidTaskName(S_, arm_);
    o << "MODULE " << RapidName("", p_.name) << "\n";
    o << "  ! generated by `forcecell generate` from " << RelativePath(p_.file, p_.folder)
      << " (project " << p_.name << "): task " << task << " = " << arm_ << ".\n"
      << "  ! The position-controlled part of the program (thesis 6.4); each sensor skill is a call\n"
      << "  ! of a Skill_<name> stub that hands over to the external controller.\n"
      << "  ! robtarget: the target frame in the work object [mm], q1..q4 = w x y z; robconf\n"
      << "  ! [0,0,0,4] (7-axis) or [0,0,0,0] with ConfJ\\Off, ConfL\\Off (the closest configuration);\n"
      << "  ! extax: eax_a = the arm angle of the initial configuration (7-axis), else 9E+09.\n"
      << "  ! wobj0 = the robot base; targets on a fixture use its wobjdata. Tool loads: the URDF\n"
      << "  ! links beyond the flange (inertia 0), else 0.1 kg at the TCP. MoveJ: vmax scaled by\n"
      << "  ! VelSet to the joint speed fraction; MoveL: v<mm/s>_r<deg/s> unless predefined. fine\n"
      << "  ! zones: the executor's moves end at rest. A tool changer's lock: the digital output\n"
      << "  ! do_<coupler>, then its lock time. The project's <if>s: IF on end_<skill id>, the state\n"
      << "  ! that skill ended in. See README.md, Code generation.\n\n";
    for (const ToolSpec& t : S_.spec.tools)
      if (t.robot + "/" + t.arm == arm_)
        o << "  PERS tooldata " << RapidName("t_", t.name) << " := [TRUE," << PoseText(t.X_ET) << ","
          << ToolLoad(S_, arm_, t) << "];\n";
    for (const FixtureSpec* f : wobjs_)
      o << "  PERS wobjdata " << RapidName("wobj_", f->name) << " := [FALSE,TRUE,\"\","
        << PoseText(X_WB(S_, arm_).inverse() * S_.FixturePose(*f)) << ",[[0,0,0],[1,0,0,0]]];\n";
    // a skill's end state for the IFs of the project's <if>s: shared by the tasks (PERS)
    for (const std::string& e : ends_) o << "  PERS string " << e << " := \"\";\n";
    for (const auto* list : {&speed_decls_, &joint_decls_, &target_decls_})
      for (const std::string& d : *list) o << d << "\n";
    if (sync) {
      o << "  PERS tasks task_list{" << tasks_.size() << "} := [";
      for (size_t k = 0; k < tasks_.size(); ++k) o << (k ? "," : "") << "[\"" << tasks_[k] << "\"]";
      o << "];\n";
      for (int k = 1; k <= syncs; ++k) o << "  VAR syncident sync" << k << ";\n";
    }
    o << "\n  PROC main()\n    ConfJ\\Off;\n    ConfL\\Off;\n";
    // a PERS keeps its value between cycles: the skill's own task clears it first
    for (const std::string& e : resets_) o << "    " << e << " := \"\";\n";
    for (const std::string& l : body_) o << "    " << l << "\n";
    o << "  ENDPROC\n";
    for (const std::string& s : procs_) o << "\n" << s;
    o << "ENDMODULE\n";
    return o.str();
  }

 private:
  void SyncPoint(int k) {
    Guard({});
    body_.push_back("WaitSyncTask sync" + std::to_string(k) + ", task_list;");
  }

  static std::string EndVar(const std::string& skill_id) { return RapidName("end_", skill_id); }

  // The project's <if>s: the lines of instructions with conditions `c` go into an IF on the
  // skills' end states; a change of conditions closes the open one first.
  void Guard(const std::vector<RunCondition>& c) {
    if (c == open_) return;
    if (!open_.empty()) {
      for (size_t k = open_at_; k < body_.size(); ++k) body_[k] = "  " + body_[k];
      body_.push_back("ENDIF");
      override_ = -1;  // a VelSet inside it may or may not have run
    }
    open_ = c;
    if (c.empty()) return;
    std::string test;
    for (const RunCondition& k : c) {
      test += (test.empty() ? "" : " AND ") + EndVar(k.skill_id) + " = \"" + k.state + "\"";
      ends_.insert(EndVar(k.skill_id));
    }
    body_.push_back("IF " + test + " THEN");
    open_at_ = body_.size();
  }

  void Top(const Instruction& in) {
    Guard(in.conditions);
    if (in.kind == Instruction::Kind::kParallel) {
      for (const std::vector<Instruction>& seq : in.branches)
        if (!seq.empty() && seq.front().arm == arm_) {
          body_.push_back("! parallel block (" + RelativePath(p_.file, p_.folder) + ":" +
                          std::to_string(in.line) + "): this arm's sequence");
          for (const Instruction& c : seq) Native(c);
        }
      return;
    }
    Native(in);
  }

  std::string Where(const Instruction& in) const {
    return "! " + RelativePath(p_.file, p_.folder) + ":" + std::to_string(in.line) + " " + in.label;
  }

  std::string Robtarget(const std::string& frame, std::string* wobj) {
    const FixtureSpec* f = FixtureOf(S_, frame);
    *wobj = f ? RapidName("wobj_", f->name) : "wobj0";
    if (f && std::find(wobjs_.begin(), wobjs_.end(), f) == wobjs_.end()) wobjs_.push_back(f);
    const std::string name = RapidName("p_", frame);
    if (targets_.insert(name).second)
      target_decls_.push_back("  CONST robtarget " + name + " := " + RapidRobtarget(S_, arm_, frame) + ";");
    return name;
  }

  void Override(int percent) {
    if (percent == override_) return;
    override_ = percent;
    body_.push_back("VelSet " + std::to_string(percent) + ", 5000;");
  }

  void Native(const Instruction& in) {
    Guard(in.conditions);
    using K = Instruction::Kind;
    const bool smart_gripper = ref_.model(S_).joints.size() == 7;  // YuMi's arms
    const std::string grip_do = RapidName("do_grip_", ref_.model(S_).name);
    switch (in.kind) {
      case K::kMoveJ: {
        body_.push_back(Where(in));
        Override(std::max(1, static_cast<int>(std::lround(in.speed * 100.0))));
        if (in.target.empty()) {
          const std::string name = "jt_" + std::to_string(++joint_targets_);
          std::string robax, eax = "9E+09";
          std::vector<double> q = in.q_target;
          if (q.size() == 7) {  // ABB axis 7 (eax_a) is the third joint along YuMi's chain
            eax = Num(q[2] * 180.0 / M_PI, 3);
            q.erase(q.begin() + 2);
          }
          for (size_t k = 0; k < 6; ++k)
            robax += (k ? "," : "") + (k < q.size() ? Num(q[k] * 180.0 / M_PI, 3) : std::string("0"));
          joint_decls_.push_back("  CONST jointtarget " + name + " := [[" + robax + "],[" + eax +
                           ",9E+09,9E+09,9E+09,9E+09,9E+09]];");
          body_.push_back("MoveAbsJ " + name + "\\NoEOffs, vmax, fine, tool0;");
          return;
        }
        std::string wobj;
        const std::string p = Robtarget(in.target, &wobj);
        body_.push_back("MoveJ " + p + ", vmax, fine, " + RapidName("t_", in.tool) + "\\WObj:=" + wobj + ";");
        return;
      }
      case K::kMoveL: {
        body_.push_back(Where(in));
        if (!in.wobj_arm.empty())
          // MultiMove's coordinated motion needs the other task's mechanical unit in the
          // work object (ufmec) and SyncMoveOn; the module keeps the nominal target.
          body_.push_back("! coordinated: the target rides on " + in.wobj_arm + "'s " +
                          in.wobj_tool + " as taught at " + in.wobj_frame +
                          " (nominal target below)");
        Override(100);
        std::string decl, wobj;
        const std::string v = SpeedName(in, &decl);
        if (!decl.empty() && speeds_.insert(v).second) speed_decls_.push_back(decl);
        const std::string p = Robtarget(in.target, &wobj);
        body_.push_back("MoveL " + p + ", " + v + ", fine, " + RapidName("t_", in.tool) + "\\WObj:=" + wobj + ";");
        return;
      }
      case K::kGrip:
        body_.push_back(Where(in) + (in.part.empty() ? " (fingers close on nothing)" : ""));
        if (smart_gripper) {
          body_.push_back("g_GripIn;");
        } else {
          body_.push_back("SetDO " + grip_do + ", 1;");
          body_.push_back("WaitTime 0.5;");
        }
        return;
      case K::kRelease:
        body_.push_back(Where(in));
        if (smart_gripper) {
          body_.push_back("g_GripOut;");
        } else {
          body_.push_back("SetDO " + grip_do + ", 0;");
          body_.push_back("WaitTime 0.5;");
        }
        return;
      case K::kCouple:
      case K::kUncouple: {
        // The tool changer's lock, one digital output per coupler, then its lock time.
        body_.push_back(Where(in));
        for (const std::string& c : in.couplers)
          body_.push_back("SetDO " + RapidName("do_", c) + ", " + (in.kind == K::kCouple ? "1;" : "0;"));
        body_.push_back("WaitTime " + Num(in.duration, 3) + ";");
        return;
      }
      case K::kWait:
        body_.push_back(Where(in));
        body_.push_back("WaitTime " + Num(in.duration, 3) + ";");
        return;
      case K::kSkill: {
        const SkillInstance* si = FindSkill(skills_, &in);
        const std::string name = si ? si->name : in.skill->name;
        const std::string proc = RapidName("Skill_", name);
        body_.push_back(Where(in));
        body_.push_back("! --- sensor skill: " + name + " (external controller, see skills/" + name + ".scxml) ---");
        body_.push_back(proc + ";");
        if (!in.id.empty()) {
          body_.push_back("! the external controller leaves the state the skill ended in in " + EndVar(in.id));
          ends_.insert(EndVar(in.id));
          if (in.arm == arm_) resets_.insert(EndVar(in.id));
        }
        const bool second = in.arm2 == arm_;
        std::ostringstream s;
        s << "  ! sensor skill " << name << " (" << RelativePath(in.skill_file, p_.folder) << "): runs on the external\n"
          << "  ! controller through the research interface (thesis 2.2, 6.4), not in RAPID. Hand-over:\n"
          << "  ! the arm stands still at the fine point before this call; the external controller\n"
          << "  ! biases " << in.sensor << ", takes " << (in.arm2.empty() ? "the arm" : "both arms")
          << " from the joint references and runs the state machine\n"
          << "  ! skills/" << name << ".scxml at 250 Hz (frames and constraints: program.xml). On done it\n"
          << "  ! hands back and the program goes on from where the skill left the arm; on fail it stops.\n";
        if (!in.arm2.empty())
          s << "  ! two-arm skill: this task's arm is its " << (second ? "arm2" : "arm") << " (" << arm_ << ").\n";
        s << "  PROC " << proc << "()\n"
          << "    ! stub: the cell integration starts the external skill here and waits for its end.\n"
          << "  ENDPROC\n";
        if (procs_set_.insert(proc).second) procs_.push_back(s.str());
        return;
      }
      case K::kParallel:
        return;  // only at the top level (Top)
    }
  }

  const Project& p_;
  const StationModel& S_;
  const std::vector<SkillInstance>& skills_;
  std::string arm_;
  std::vector<std::string> tasks_;
  ArmRef ref_;
  std::vector<std::string> body_, speed_decls_, joint_decls_, target_decls_, procs_;
  std::set<std::string> targets_, speeds_, procs_set_;
  std::vector<const FixtureSpec*> wobjs_;
  int override_ = 100;
  std::vector<RunCondition> open_;  // of the IF being written (empty: none)
  size_t open_at_ = 0;              // its first line in body_
  std::set<std::string> ends_;      // end-state variables the module uses
  std::set<std::string> resets_;    // those of the skills this task runs (its arm is `arm`)
  int joint_targets_ = 0;
};

}  // namespace

std::string RapidTaskName(const StationModel& S, const std::string& arm) {
  const ArmRef a = Arm(S, arm);
  const RobotModel& m = S.robots[a.robot];
  const std::string& n = m.arms[a.arm].name;
  if (n == "left" || n == "right") {
    bool yumi_like = true;
    for (const ArmModel& x : m.arms) yumi_like &= x.name == "left" || x.name == "right";
    if (yumi_like) return n == "left" ? "T_ROB_L" : "T_ROB_R";
  }
  int k = 0, total = 0;
  for (size_t r = 0; r < S.robots.size(); ++r)
    for (size_t i = 0; i < S.robots[r].arms.size(); ++i) {
      ++total;
      if (static_cast<int>(r) == a.robot && static_cast<int>(i) == a.arm) k = total;
    }
  return "T_ROB" + std::to_string(k);
}

std::string RapidRobtarget(const StationModel& S, const std::string& arm, const std::string& frame) {
  const FixtureSpec* f = FixtureOf(S, frame);
  const Isometry3 X_BW = X_WB(S, arm).inverse();
  // pose of the target in its work object: the robot base, or the fixture's frame
  const Isometry3 X_OT = f ? S.FixturePose(*f).inverse() * S.NominalFramePose(frame)
                           : X_BW * S.NominalFramePose(frame);
  const ArmRef a = Arm(S, arm);
  return "[" + Pos(X_OT.translation()) + "," + Quat(X_OT.linear()) + "," + Robconf(S, a) + "," +
         Extax(S, a) + "]";
}

std::vector<RapidModule> WriteRapidModules(const Project& p, const std::vector<SkillInstance>& skills) {
  std::set<std::string> used;
  std::vector<Segment> segments;
  for (const Instruction& in : p.program) {
    Segment s{&in, {}};
    if (in.kind == Instruction::Kind::kParallel) {
      for (const std::vector<Instruction>& seq : in.branches)
        if (!seq.empty()) s.arms.insert(seq.front().arm);
    } else if (!in.arm.empty()) {
      s.arms.insert(in.arm);
      if (!in.arm2.empty()) s.arms.insert(in.arm2);
    }
    used.insert(s.arms.begin(), s.arms.end());
    segments.push_back(s);
  }
  std::vector<std::string> arms, tasks;
  for (const RobotPlacementSpec& r : p.station.spec.robots) {
    const RobotModel& m = p.station.robots[p.station.FindRobot(r.name)];
    for (const ArmModel& a : m.arms)
      if (used.count(r.name + "/" + a.name)) {
        arms.push_back(r.name + "/" + a.name);
        tasks.push_back(RapidTaskName(p.station, arms.back()));
      }
  }
  std::vector<RapidModule> out;
  for (size_t k = 0; k < arms.size(); ++k) {
    RapidModule m;
    m.arm = arms[k];
    m.task = tasks[k];
    m.file = "rapid/" + m.task + "/" + p.name + ".mod";
    m.text = ModuleWriter(p, skills, arms[k], tasks).Write(segments);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace fc::codegen
