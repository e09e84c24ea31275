// End-to-end: the stock projects of thesis chapters 3-4 run headless and do what the thesis
// says: the snapfit on YuMi and the IRB140 (3.2, 3.5) with learned searches (4.4), grasp-offset
// estimation (4.4), the acceleration level, the dual-arm lift with parallel arms, the shield
// can (3.4), the tilted peg-in-hole (3.3) and a conveyor (chi_k, 3.2). Times are checked in
// bands, never exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "backend/skills/executor.h"
#include "station/errors.h"

namespace fc {
namespace {

const std::string kProjects = std::string(FC_SOURCE_DIR) + "/projects/";

struct Loaded {
  Project project;
  std::shared_ptr<const SimCell> cell;
};

const Loaded& Load(const std::string& name) {
  static std::map<std::string, Loaded> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Project p = LoadProject(kProjects + name);
    auto cell = SimCell::Create(p.station);
    it = cache.emplace(name, Loaded{std::move(p), cell}).first;
  }
  return it->second;
}

RunResult RunSnapfit(const std::string& name, uint64_t seed, SearchLearning* learning = nullptr) {
  const Loaded& l = Load(name);
  RunOptions o;
  o.seed = seed;
  o.learning = learning;
  return RunProject(l.project, l.cell, o);
}

// Changes every skill of a loaded project (a variant of a stock project without files).
void ChangeSkills(Project* p, const std::function<void(StateMachine&)>& change) {
  for (Instruction& in : p->program)
    if (in.kind == Instruction::Kind::kSkill) {
      auto sm = std::make_shared<StateMachine>(*in.skill);
      change(*sm);
      in.skill = sm;
    }
}

// Duration of the skill's states, from the first to the last skill step.
double SkillTime(const RunResult& r) {
  double t0 = -1.0, t1 = 0.0;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") {
      if (t0 < 0) t0 = s.t_start;
      t1 = s.t_end;
    }
  return t1 - t0;
}

class SnapfitTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SnapfitTest, SnapsTheSwitchHomeThroughEveryState) {
  const RunResult r = RunSnapfit(GetParam(), 2);
  ASSERT_TRUE(r.success) << r.outcome;
  std::vector<std::string> states;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") states.push_back(s.name);
  const std::vector<std::string> expected = {"approach", "contact", "x-search", "x-release",
                                             "y-search", "rotate",  "seat",     "snap",
                                             "relax"};
  EXPECT_EQ(states, expected);
  // The switch sits in the slot by simulator truth (within the criterion's 1 mm).
  ASSERT_EQ(r.criteria.size(), 1u);
  EXPECT_LT(r.criteria[0].position_error, 1e-3);
  EXPECT_LT(r.criteria[0].rotation_error, 2.0 * M_PI / 180.0);
  EXPECT_LT(r.peak_contact_force, 25.0);
  // Every transition says why it fired.
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") {
      EXPECT_FALSE(s.fired_by.empty()) << s.name;
    }
}

TEST_P(SnapfitTest, TheSnapIsAForceTransientInTheSnapState) {
  // Pushing through the lips builds up force and drops it when they give: the measured F_z
  // along the output rises above 3 N and falls below half its peak before the switch nears
  // the floor.
  const RunResult r = RunSnapfit(GetParam(), 3);
  ASSERT_TRUE(r.success) << r.outcome;
  double peak = 0.0, after_peak_min = 1e9;
  for (const RunSample& s : r.samples) {
    if (s.step < 0) continue;
    const std::string& name = r.steps[s.step].name;
    if (name != "seat" && name != "snap") continue;
    if (s.y[2] < -0.0145) break;  // 1.5 mm above the floor: past the lips
    if (s.F_y[2] > peak) {
      peak = s.F_y[2];
      after_peak_min = 1e9;
    }
    after_peak_min = std::min(after_peak_min, s.F_y[2]);
  }
  EXPECT_GT(peak, 3.0);
  EXPECT_LT(after_peak_min, 0.5 * peak);
}

INSTANTIATE_TEST_SUITE_P(Robots, SnapfitTest, ::testing::Values("snapfit-yumi", "snapfit-irb140"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(SnapfitTimingTest, TheIrb140NeedsSlowerSearchesThanYumi) {
  // Same skill structure, IRB140 searches 2.5x slower (thesis 3.5: the IRB140's snapfit took
  // more than twice YuMi's time).
  const double yumi = SkillTime(RunSnapfit("snapfit-yumi", 1));
  const double irb = SkillTime(RunSnapfit("snapfit-irb140", 1));
  EXPECT_GT(yumi, 2.5);
  EXPECT_LT(yumi, 7.0);
  EXPECT_GT(irb, 1.4 * yumi);
}

TEST(SnapfitLearningTest, LearnedBoxLocationCutsTheIrb140SearchTime) {
  SearchLearning learning;
  const RunResult first = RunSnapfit("snapfit-irb140", 1, &learning);
  ASSERT_TRUE(first.success) << first.outcome;
  for (uint64_t seed = 2; seed <= 6; ++seed) {
    const RunResult r = RunSnapfit("snapfit-irb140", seed, &learning);
    ASSERT_TRUE(r.success) << "seed " << seed << ": " << r.outcome;
  }
  ASSERT_NE(learning.Find("snapfit/y-search"), nullptr);
  EXPECT_EQ(learning.Find("snapfit/y-search")->count, 6);
  const RunResult learned = RunSnapfit("snapfit-irb140", 1, &learning);
  ASSERT_TRUE(learned.success) << learned.outcome;
  bool fast = false;
  for (const auto& l : learned.learned_searches) fast |= l.fast;
  EXPECT_TRUE(fast);
  // Same seed, same part poses: the searches alone got faster (thesis: 8.6 s -> 3.6 s).
  EXPECT_LT(SkillTime(learned), 0.8 * SkillTime(first));
  // ... and the contacts are still made at the nominal, slow speed: no larger forces.
  EXPECT_LT(learned.peak_contact_force, first.peak_contact_force + 5.0);
}


TEST(GraspEstimationTest, ThirtyMillimetreGuessesConvergeWhileTurningAboutTheContact) {
  // Thesis 4.4, Fig. 4.4: three wrong guesses of the tool (errors up to 30 mm) converge in
  // under 2 s; the estimate takes over from the guess once the covariance has settled.
  const Project p = LoadProject(kProjects + "grasp-estimation-irb140");
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  ASSERT_TRUE(r.success) << r.outcome;
  ASSERT_FALSE(r.grasp_estimates.empty());
  // Split into the three rotations by the gaps between them.
  std::vector<std::vector<GraspEstimateSample>> runs(1);
  for (size_t i = 0; i < r.grasp_estimates.size(); ++i) {
    if (i > 0 && r.grasp_estimates[i].t - r.grasp_estimates[i - 1].t > 0.02) runs.emplace_back();
    runs.back().push_back(r.grasp_estimates[i]);
  }
  ASSERT_EQ(runs.size(), 3u);
  for (const auto& g : runs) {
    const GraspEstimateSample& first = g.front();
    ASSERT_TRUE(first.s_true.allFinite());
    EXPECT_GT((first.s_control - first.s_true).cwiseAbs().maxCoeff(), 0.019);  // a bad guess
    // converged (and switched) within 2 s, the control estimate equal to the guess before
    double t_conv = -1.0;
    for (const GraspEstimateSample& s : g) {
      if (!s.converged) {
        EXPECT_EQ(s.s_control, first.s_control);
      } else if (t_conv < 0) {
        t_conv = s.t - first.t;
      }
    }
    EXPECT_GT(t_conv, 0.0);
    EXPECT_LT(t_conv, 2.0);
    // within 3 mm of the truth 2 s after the start, in both coordinates
    for (const GraspEstimateSample& s : g)
      if (s.t - first.t > 2.0) {
        EXPECT_LT((s.s_hat - s.s_true).cwiseAbs().maxCoeff(), 0.003) << s.t;
      }
  }
}


TEST(SnapfitAccelerationLevelTest, TheSameSkillRunsOnTheAccelerationLevel) {
  // Thesis 3.2: the level is chosen per skill. The YuMi snapfit, untuned for it, run with
  // (3.15)-(3.19): the states go through and the joint references come from integrated
  // accelerations (the commanded output accelerations are non-zero).
  Project p = LoadProject(kProjects + "snapfit-yumi");
  ChangeSkills(&p, [](StateMachine& sm) { sm.level = ControlLevel::kAcceleration; });
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  std::vector<std::string> states;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") states.push_back(s.name);
  EXPECT_EQ(states.size(), 9u) << r.outcome;
  EXPECT_TRUE(r.success) << r.outcome;
  double max_acc = 0.0;
  for (const RunSample& s : r.samples)
    if (s.ctrl[2] != '-') max_acc = std::max(max_acc, std::abs(s.ydd_d0[2]));
  EXPECT_GT(max_acc, 0.01);  // [m/s^2]: accelerations, not only the old velocity commands
}


TEST(DualArmLiftTest, TwoChainsMoveTheBoxRigidlyWithBothArms) {
  // Chain a carries the left gripper, chain b holds the right one relative to it: the box
  // turns about the vertical through the left grasp as a rigid body. Check the end pose
  // against the start pose turned by -20 deg (the gripper's z points down) about that point.
  const Project p = LoadProject(kProjects + "dual-arm-lift-yumi");
  RunOptions o;
  o.seed = 2;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  ASSERT_TRUE(r.success) << r.outcome;
  std::vector<std::string> states;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") {
      states.push_back(s.name);
      EXPECT_EQ(s.arm, "yumi/left+yumi/right");
    }
  EXPECT_EQ(states, (std::vector<std::string>{"lift", "turn", "set-down", "relax"}));
  // The <parallel> block: both arms' approaches run at the same time.
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].arm, "yumi/left");
  EXPECT_EQ(r.steps[1].arm, "yumi/right");
  EXPECT_LT(r.steps[1].t_start, r.steps[0].t_end);
  double left_busy = 0.0, right_busy = 0.0, grips_done = 0.0;
  for (const StepRecord& s : r.steps) {
    if (s.kind != "native") break;
    (s.arm == "yumi/left" ? left_busy : right_busy) += s.t_end - s.t_start;
    grips_done = std::max(grips_done, s.t_end);
  }
  EXPECT_LT(grips_done, 0.7 * (left_busy + right_busy));  // faster than one after the other
  ASSERT_EQ(r.initial_part_poses.size(), 1u);
  ASSERT_EQ(r.final_part_poses.size(), 1u);
  const Isometry3& X0 = r.initial_part_poses[0].second;
  const Isometry3& X1 = r.final_part_poses[0].second;
  const Vector3 pivot = X0 * Vector3(0, 0.055, 0);  // the left grasp, on the box
  const Matrix3 Rz = Eigen::AngleAxisd(-20.0 * M_PI / 180.0, Vector3::UnitZ()).toRotationMatrix();
  const Vector3 expected = pivot + Rz * (X0.translation() - pivot);
  EXPECT_LT((X1.translation().head<2>() - expected.head<2>()).norm(), 0.002)
      << X1.translation().transpose() << " vs " << expected.transpose();
  // the fingers square the box to the grippers (its +-1 deg in the tray is gone): it ends at
  // -20 deg in the world
  const double yaw1 = std::atan2(X1.linear()(1, 0), X1.linear()(0, 0));
  EXPECT_NEAR(yaw1 * 180.0 / M_PI, -20.0, 0.5);
  EXPECT_NEAR(X1.translation().z(), X0.translation().z(), 0.002);  // back on the plate
}


TEST(ShieldcanTest, TrialsSucceedMostlyAndFailTheThesisWays) {
  // Thesis 3.4: 30 runs, 83 % success, failures "the corner of the socket was not correctly
  // detected, or the shield can was not completely pressed onto the socket". Here: 12 seeded
  // runs; every success seats the can within 0.3 mm, every failure is one of those two kinds.
  const Project p = LoadProject(kProjects + "shieldcan");
  const auto cell = SimCell::Create(p.station);
  int ok = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    RunOptions o;
    o.seed = seed;
    const RunResult r = RunProject(p, cell, o);
    std::vector<std::string> states;
    for (const StepRecord& s : r.steps)
      if (s.kind == "skill") states.push_back(s.name);
    if (r.success) {
      ++ok;
      // (a recovery loop, retry-lift and retry-back, may come between the first searches)
      ASSERT_GE(states.size(), 7u);
      EXPECT_EQ(states.front(), "z-search");
      EXPECT_EQ(std::vector<std::string>(states.end() - 5, states.end()),
                (std::vector<std::string>{"x-search", "corner-search", "rotate", "press", "relax"}));
      EXPECT_LT(r.criteria.at(0).position_error, 3e-4);
      continue;
    }
    const bool corner_missed = r.outcome.find("timeout: state y-search") != std::string::npos ||
                               r.outcome.find("no socket wall found") != std::string::npos ||
                               r.outcome.find("timeout: state x-search") != std::string::npos ||
                               r.outcome.find("timeout: state corner-search") != std::string::npos;
    const bool not_pressed = r.outcome.find("from socket_seat") != std::string::npos;
    EXPECT_TRUE(corner_missed || not_pressed) << "seed " << seed << ": " << r.outcome;
  }
  EXPECT_GE(ok, 8);
}


// A copy of stock project `project` in a temporary folder, the first `from` in its
// project.xml replaced by its `to`, one edit after the other.
std::string ModifiedProject(const std::string& project,
                            const std::vector<std::pair<std::string, std::string>>& edits) {
  namespace fs = std::filesystem;
  std::string key = project;
  for (const auto& [from, to] : edits) key += from + to;
  const fs::path dir = fs::temp_directory_path() / ("fc-edit-" + std::to_string(std::hash<std::string>()(key)));
  fs::remove_all(dir);
  fs::copy(kProjects + project, dir, fs::copy_options::recursive);
  std::ifstream in(dir / "project.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    const size_t p = xml.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) xml.replace(p, from.size(), to);
  }
  std::ofstream(dir / "project.xml") << xml;
  return dir.string();
}

// The error loading `project` with `from` replaced by `to` ("" when it loads).
std::string LoadError(const std::string& from, const std::string& to,
                      const std::string& project = "dual-arm-lift-yumi") {
  try {
    LoadProject(ModifiedProject(project, {{from, to}}));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// dual-arm-lift-yumi's station with its <program> replaced.
std::string ProjectWithProgram(const std::string& name, const std::string& program) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fc-" + name);
  fs::remove_all(dir);
  fs::copy(kProjects + "dual-arm-lift-yumi", dir, fs::copy_options::recursive);
  std::ifstream in(dir / "project.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t a = xml.find("<program>"), b = xml.find("</program>");
  xml.replace(a, b + std::string("</program>").size() - a, program);
  std::ofstream(dir / "project.xml") << xml;
  return dir.string();
}

// Runs the right arm to above_right and then the left one to above_left on the work object
// the right gripper carries, taught at wobj_frame; the TCPs at the end (simulator truth).
struct WobjRun {
  Project project;
  Isometry3 X_WT_l, X_WT_r;
};
WobjRun RunOnRightGripper(const std::string& name, const std::string& wobj_frame,
                          const std::string& extra_frame = "") {
  const std::string program =
      "<program><parallel>"
      "<sequence arm=\"yumi/left\"><movej arm=\"yumi/left\" target=\"above_left\" tool=\"gripper_left\" speed=\"0.5\"/></sequence>"
      "<sequence arm=\"yumi/right\"><movej arm=\"yumi/right\" target=\"above_right\" tool=\"gripper_right\" speed=\"0.5\"/></sequence>"
      "</parallel>"
      "<movel arm=\"yumi/left\" target=\"above_left\" tool=\"gripper_left\" speed=\"0.1\""
      " wobj_arm=\"yumi/right\" wobj_tool=\"gripper_right\" wobj_frame=\"" + wobj_frame + "\"/>"
      "<wait duration=\"0.3\"/></program>";
  const std::string dir = ProjectWithProgram(name, program);
  if (!extra_frame.empty()) {
    std::ifstream in(dir + "/station.xml");
    std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    xml.insert(xml.find("</station>"), extra_frame + "\n");
    std::ofstream(dir + "/station.xml") << xml;
  }
  WobjRun w{LoadProject(dir), Isometry3::Identity(), Isometry3::Identity()};
  const auto cell = SimCell::Create(w.project.station);
  const int left = cell->FindArm("yumi/left"), right = cell->FindArm("yumi/right");
  Isometry3 X_WE_l = Isometry3::Identity(), X_WE_r = Isometry3::Identity();
  RunOptions o;
  o.observer = [&](SimCellData* d, const RunResult&) {
    X_WE_l = d->TrueFlangePose(left);
    X_WE_r = d->TrueFlangePose(right);
  };
  RunProject(w.project, cell, o);
  w.X_WT_l = X_WE_l * w.project.station.FindTool("gripper_left")->X_ET;
  w.X_WT_r = X_WE_r * w.project.station.FindTool("gripper_right")->X_ET;
  return w;
}

double AngleBetween(const Isometry3& a, const Isometry3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(CoordinatedWorkObjectTest, TheTargetGoesWhereTheOtherArmsToolIs) {
  // The right arm stands at above_right; the left arm's target is taught relative to the
  // right gripper at grasp_right, 50 mm lower: it must end 50 mm above above_left.
  const WobjRun w = RunOnRightGripper("wobj", "grasp_right");
  const StationModel& S = w.project.station;
  // Independently: the right tool is where its move put it (the taught above_right) ...
  EXPECT_LT((w.X_WT_r.translation() - S.NominalFramePose("above_right").translation()).norm(), 1e-3);
  // ... and the left tool holds the taught relation to it.
  const Isometry3 X_expected = w.X_WT_r * S.NominalFramePose("grasp_right").inverse() *
                               S.NominalFramePose("above_left");
  EXPECT_LT((w.X_WT_l.translation() - X_expected.translation()).norm(), 1e-3);
  EXPECT_LT(AngleBetween(w.X_WT_l, X_expected), 0.01);
  const Vector3 shift = w.X_WT_l.translation() - S.NominalFramePose("above_left").translation();
  EXPECT_NEAR(shift.z(), 0.05, 1.5e-3);
  EXPECT_NEAR(std::hypot(shift.x(), shift.y()), 0.0, 1.5e-3);

  // Taught with the gripper turned 15 degrees about its axis from where it stands: the
  // target turns -15 degrees about the right TCP's axis, 110 mm away, and moves with it.
  const WobjRun t = RunOnRightGripper(
      "wobj-turned", "taught_turned",
      "<frame name=\"taught_turned\" attached_to=\"above_right\" xyz=\"0 0 0\" rpy_deg=\"0 0 15\"/>");
  const StationModel& T = t.project.station;
  const Isometry3 X_turned = t.X_WT_r * T.NominalFramePose("taught_turned").inverse() *
                             T.NominalFramePose("above_left");
  EXPECT_LT((t.X_WT_l.translation() - X_turned.translation()).norm(), 1e-3);
  EXPECT_LT(AngleBetween(t.X_WT_l, X_turned), 0.01);
  EXPECT_NEAR(AngleBetween(t.X_WT_l, T.NominalFramePose("above_left")), 15.0 * M_PI / 180.0, 0.01);
  EXPECT_GT((t.X_WT_l.translation() - T.NominalFramePose("above_left").translation()).norm(), 0.02);

  // Bad input names the field.
  auto error = [&](const std::string& attrs) {
    try {
      LoadProject(ProjectWithProgram("wobj-bad",
                                     "<program><movel arm=\"yumi/left\" target=\"above_left\" "
                                     "tool=\"gripper_left\"" + attrs + "/></program>"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(" wobj_arm=\"yumi/left\" wobj_tool=\"gripper_left\" wobj_frame=\"grasp_right\"")
                .find("movel/@wobj_arm: must be another arm than yumi/left"),
            std::string::npos);
  EXPECT_NE(error(" wobj_arm=\"yumi/right\" wobj_frame=\"grasp_right\"").find("@wobj_tool"),
            std::string::npos);
  EXPECT_NE(error(" wobj_arm=\"yumi/middle\" wobj_tool=\"gripper_right\" wobj_frame=\"grasp_right\"")
                .find("@wobj_arm: unknown arm 'yumi/middle'"),
            std::string::npos);
  EXPECT_NE(error(" wobj_arm=\"yumi/right\" wobj_tool=\"gripper_right\" wobj_frame=\"nowhere\"")
                .find("@wobj_frame: unknown station frame 'nowhere'"),
            std::string::npos);
  EXPECT_NE(error(" wobj_arm=\"yumi/right\" wobj_tool=\"gripper_left\" wobj_frame=\"grasp_right\"")
                .find("@wobj_tool"),
            std::string::npos);
}

TEST(TaskReferenceTest, OneReferencePerTaskNameAndPositive) {
  const std::string move =
      "<movej arm=\"yumi/left\" target=\"above_left\" tool=\"gripper_left\" speed=\"0.5\"/>";
  const Project ok = LoadProject(ProjectWithProgram(
      "refs-ok", "<program><task name=\"Pick\" reference_s=\"3\">" + move +
                     "</task><task name=\"Pick\">" + move + "</task></program>"));
  EXPECT_EQ(ok.task_reference_s.at("Pick"), 3.0);
  auto error = [&](const std::string& program) {
    try {
      LoadProject(ProjectWithProgram("refs-bad", program));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("<program><task name=\"Pick\" reference_s=\"3\">" + move +
                  "</task><task name=\"Pick\" reference_s=\"4\">" + move + "</task></program>")
                .find("task[Pick]/@reference_s: task 'Pick' already has reference_s 3 (line "),
            std::string::npos);
  EXPECT_NE(error("<program><task name=\"Pick\" reference_s=\"0\">" + move + "</task></program>")
                .find("@reference_s: a reference time must be > 0 s"),
            std::string::npos);
}

TEST(RunObserverTest, SeesTheCellAfterEverySampleAndChangesNothing) {
  // RunOptions::observer (render --at, the studio's run dock): called once per logged sample
  // with the cell at that sample's time and the run so far (the samples up to this one, the
  // steps begun, the running one without fired_by); a run with an observer equals one without.
  const Loaded& l = Load("box-in-fixture");
  RunOptions o;
  o.seed = 3;
  const RunResult plain = RunProject(l.project, l.cell, o);
  std::vector<double> seen;
  std::vector<size_t> steps_seen;
  int bad_sofar = 0, open_steps = 0;
  o.observer = [&](SimCellData* d, const RunResult& sofar) {
    seen.push_back(d->time());
    steps_seen.push_back(sofar.steps.size());
    if (sofar.samples.size() != seen.size() || sofar.samples.back().t != d->time()) ++bad_sofar;
    // the step that runs has begun before this sample and has not ended
    if (!sofar.steps.empty() && sofar.steps.back().fired_by.empty() && sofar.steps.back().t_start < d->time()) ++open_steps;
  };
  const RunResult observed = RunProject(l.project, l.cell, o);
  ASSERT_EQ(seen.size(), observed.samples.size());
  for (size_t i = 0; i < seen.size(); ++i) ASSERT_DOUBLE_EQ(seen[i], observed.samples[i].t);
  EXPECT_EQ(bad_sofar, 0);
  EXPECT_GT(open_steps, static_cast<int>(seen.size()) / 2);
  // the steps appear as they begin: one by one, in order, all of them by the end
  EXPECT_EQ(steps_seen.front(), 1u);
  EXPECT_EQ(steps_seen.back(), observed.steps.size());
  for (size_t i = 1; i < steps_seen.size(); ++i) ASSERT_LE(steps_seen[i] - steps_seen[i - 1], 1u) << i;
  for (size_t i = 0; i < seen.size(); ++i) {
    const int k = observed.samples[i].step;   // the sample's step began before it
    ASSERT_LT(k, static_cast<int>(steps_seen[i])) << i;
  }
  EXPECT_EQ(observed.cycle_time_s, plain.cycle_time_s);
  EXPECT_EQ(observed.steps.size(), plain.steps.size());
  EXPECT_EQ(observed.outcome, plain.outcome);
}

TEST(ParallelProgramTest, BadSequencesNameFileLineAndField) {
  EXPECT_NE(LoadError("<sequence arm=\"yumi/right\">", "<sequence arm=\"yumi/left\">")
                .find("@arm: two sequences for yumi/left"),
            std::string::npos);
  EXPECT_NE(LoadError("<movej arm=\"yumi/right\" target=\"above_right\" tool=\"gripper_right\"",
                      "<movej arm=\"yumi/left\" target=\"above_left\" tool=\"gripper_left\"")
                .find("is yumi/left in the sequence of yumi/right"),
            std::string::npos);
  // a one-arm skill may run in its arm's sequence, a two-arm skill may not
  const std::string e = LoadError(
      "<grip arm=\"yumi/left\" part=\"long_box\"/>",
      "<skill arm=\"yumi/left\" arm2=\"yumi/right\" file=\"skills/lift_and_turn.xml\" sensor=\"table_ft\">"
      "<bind frame=\"w\" to=\"lift_f1\"/><bind tool=\"left\" to=\"gripper_left\"/>"
      "<bind tool=\"right\" to=\"gripper_right\"/></skill>");
  EXPECT_NE(e.find("project.xml:14: project/program/parallel/sequence/skill/@arm2: a two-arm skill "
                   "cannot run in one arm's sequence"),
            std::string::npos)
      << e;
  // tasks group instructions, but do not nest and need a name
  const std::string nested =
      LoadError("<grip arm=\"yumi/right\" part=\"long_box\"/>",
                "<task name=\"a\"><task name=\"b\"><grip arm=\"yumi/right\" part=\"long_box\"/></task></task>");
  EXPECT_NE(nested.find("project/program/parallel/sequence/task[a]/task: unknown element"),
            std::string::npos)
      << nested;
  const std::string unnamed = LoadError("<grip arm=\"yumi/right\" part=\"long_box\"/>",
                                        "<task><grip arm=\"yumi/right\" part=\"long_box\"/></task>");
  EXPECT_NE(unnamed.find("task/@name"), std::string::npos) << unnamed;
  // nor through a parallel block: a sequence of a parallel block inside a task has no tasks
  std::string in_task;
  try {
    LoadProject(ModifiedProject("dual-arm-lift-yumi",
                                {{"<parallel>", "<task name=\"outer\"><parallel>"},
                                 {"</parallel>", "</parallel></task>"},
                                 {"<grip arm=\"yumi/right\" part=\"long_box\"/>",
                                  "<task name=\"inner\"><grip arm=\"yumi/right\" part=\"long_box\"/></task>"}}));
  } catch (const InputError& e) {
    in_task = e.what();
  }
  EXPECT_NE(in_task.find("project/program/task[outer]/parallel/sequence/task: unknown element"), std::string::npos)
      << in_task;
}


TEST(PegInHoleTest, TiltedApproachTurnsBackToUprightTowardTheTargetQuaternion) {
  const Project p = LoadProject(kProjects + "peg-in-hole-yumi");
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  ASSERT_TRUE(r.success) << r.outcome;
  // In "upright" the three rotations turn together: rx goes from the 10 degree tilt to 0
  // while ry and rz stay near 0 (the shortest rotation, not one Euler angle after another).
  double rx_start = 0.0, rx_end = 0.0, off_axis = 0.0;
  bool in_state = false;
  for (const RunSample& s : r.samples) {
    if (s.step < 0 || r.steps[s.step].name != "upright") {
      if (in_state) break;
      continue;
    }
    if (!in_state) rx_start = s.y[3];
    in_state = true;
    rx_end = s.y[3];
    off_axis = std::max(off_axis, std::max(std::abs(s.y[4]), std::abs(s.y[5])));
  }
  EXPECT_LT(rx_start, -8.0 * M_PI / 180.0);
  EXPECT_GT(rx_end, -0.6 * M_PI / 180.0);
  EXPECT_LT(off_axis, 1.0 * M_PI / 180.0);
  EXPECT_LT(r.criteria.at(0).position_error, 5e-4);  // at the bottom of the hole
}

// Version 3 holds x on the hole's centre line (f1 x = 0) while the tilted button slides in y:
// the native move to the start leaves it a few tenths of a millimetre off, against 0.3 mm of
// play. Measured on seeds 1, 3, 5 (the arm's own measurement, f1): 0.06-0.07 mm mean |x| in the
// y-search; version 2, which held x where the move had left it, 0.11-0.13 mm.
TEST(PegInHoleTest, XStaysOnTheHolesCentreLineThroughTheSearch) {
  const Project p = LoadProject(kProjects + "peg-in-hole-yumi");
  const auto cell = SimCell::Create(p.station);
  for (uint64_t seed : {1, 3, 5}) {
    RunOptions o;
    o.seed = seed;
    const RunResult r = RunProject(p, cell, o);
    ASSERT_TRUE(r.success) << "seed " << seed << ": " << r.outcome;
    double sum = 0.0;
    int n = 0;
    for (const RunSample& s : r.samples)
      if (s.step >= 0 && r.steps[s.step].name == "y-search") sum += std::abs(s.y[0]), ++n;
    ASSERT_GT(n, 10) << "seed " << seed;
    EXPECT_LT(sum / n, 0.095e-3) << "seed " << seed;
  }
}

// A contact force short of the bottom (here a hole 5 mm deep, not 15) fails the skill in its
// insert state with the reason (version 1 went on as if the button were in).
TEST(PegInHoleTest, AContactShortOfTheBottomFailsTheSkillThere) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "fc_peg_in_shallow_hole";
  fs::remove_all(dir);
  fs::copy(kProjects + "peg-in-hole-yumi", dir, fs::copy_options::recursive);
  std::ifstream in(dir / "station.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string station = text.str();
  const std::string floor = "<box size=\"0.06 0.06 0.005\" xyz=\"0 0 0.0025\" rgba=\"0.95 0.8 0.1 1\"/>";
  ASSERT_NE(station.find(floor), std::string::npos);
  station.replace(station.find(floor), floor.size(),
                  floor + "<box size=\"0.02 0.02 0.01\" xyz=\"0 0 0.01\" rgba=\"0.95 0.8 0.1 1\"/>");
  std::ofstream(dir / "station.xml") << station;
  const Project p = LoadProject(dir.string());
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.outcome.find("skill peg_in_hole: the button stuck in the hole's mouth"), std::string::npos)
      << r.outcome;
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps.back().name, "insert");
  for (const StepRecord& st : r.steps) EXPECT_NE(st.name, "relax");
}


// Mean force along y in f1 (the belt's direction) over the last second of the press: the
// drag of the fingers sliding on the box top, if they slide.
double MeanDragWhilePressing(const RunResult& r) {
  double t_end = 0.0;
  for (const StepRecord& s : r.steps)
    if (s.name == "press") t_end = s.t_end;
  double sum = 0.0;
  int n = 0;
  for (const RunSample& s : r.samples)
    if (s.step >= 0 && r.steps[s.step].name == "press" && s.t > t_end - 1.0) {
      sum += s.F_y[1];
      ++n;
    }
  return n ? sum / n : 0.0;
}

TEST(ConveyorTest, KnownCoordinatesLetThePressFollowTheBelt) {
  // chi_k (thesis 3.2): f1 rides on the belt and its known velocity is fed forward, so the
  // fingers stay put on the moving box. Without it (the same skill with f1 standing still)
  // the held x-y outputs drag against the belt through friction.
  Project p = LoadProject(kProjects + "conveyor-press-yumi");
  const auto cell = SimCell::Create(p.station);
  RunOptions o;
  o.seed = 1;
  const RunResult with = RunProject(p, cell, o);
  ASSERT_TRUE(with.success) << with.outcome;
  ChangeSkills(&p, [](StateMachine& sm) {
    for (SkillState& st : sm.states) st.v_W_F1.setZero();
  });
  const RunResult without = RunProject(p, cell, o);
  const double drag_with = std::abs(MeanDragWhilePressing(with));
  const double drag_without = std::abs(MeanDragWhilePressing(without));
  // sliding friction of the finger tips on cardboard: mu 0.5 of the 5 N press
  EXPECT_GT(drag_without, 1.5) << drag_without;
  EXPECT_LT(drag_with, 0.3 * drag_without) << drag_with << " vs " << drag_without;
}


TEST(EstopRedButtonTest, BothArmsBuildTheRedButtonAssemblyAndStoreIt) {
  // The red-button half of thesis 3.3's sequence (Table 3.1 rows: pick yellow case and red
  // button at the same time, case into its fixture, align, insert the button, lift and turn
  // with both arms, intermediate storage).
  const Project p = LoadProject(kProjects + "estop-red-button");
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  ASSERT_TRUE(r.success) << r.outcome;
  ASSERT_EQ(r.criteria.size(), 2u);
  for (const CriterionResult& c : r.criteria) EXPECT_TRUE(c.ok) << c.part_frame;
  // the picks overlap in time (one arm each)
  EXPECT_EQ(r.steps[0].arm, "yumi/left");
  EXPECT_EQ(r.steps[1].arm, "yumi/right");
  EXPECT_LT(r.steps[1].t_start, r.steps[0].t_end);
  // the skills ran on the arms the thesis names: align on the left, the insertion on the
  // right, lift-turn-store on both
  std::map<std::string, std::string> arm_of;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") arm_of[s.skill] = s.arm;
  EXPECT_EQ(arm_of["align"], "yumi/left");
  EXPECT_EQ(arm_of["peg_in_hole"], "yumi/right");
  EXPECT_EQ(arm_of["lift_turn_store"], "yumi/left+yumi/right");
  EXPECT_GT(r.cycle_time_s, 15.0);
  EXPECT_LT(r.cycle_time_s, 30.0);
}

// Counts the steps of a run with this name.
int StepCount(const RunResult& r, const std::string& name) {
  int n = 0;
  for (const StepRecord& s : r.steps) n += s.name == name;
  return n;
}

const ThreadTruth* FinalThread(const RunResult& r, const std::string& name) {
  for (const auto& [n, t] : r.final_threads)
    if (n == name) return &t;
  return nullptr;
}

const Isometry3* FinalPartPose(const RunResult& r, const std::string& name) {
  for (const auto& [n, X] : r.final_part_poses)
    if (n == name) return &X;
  return nullptr;
}

TEST(ScrewNutTest, TheNutIsPickedPushedIntoPlaceAndScrewedTightWithEstimatedForces) {
  // Thesis 3.3, Fig. 3.14: the nut pushed into its pick position from both sides, the right
  // arm holding the button thread up, the left screwing a whole turn per grip; no F/T sensor:
  // both chains read forces estimated from the motor torques. The thread's helix, the seat
  // and the lost grip of a tight nut are the simulator's; the test reads them as truth.
  const Project p = LoadProject(kProjects + "screw-nut-yumi");
  ASSERT_TRUE(p.station.spec.sensors.empty());  // no F/T sensor anywhere
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  ASSERT_TRUE(r.success) << r.outcome;
  EXPECT_EQ(r.logged_sensor, "left_est");
  // both pushes ran before the pick
  EXPECT_EQ(StepCount(r, "movel push_plus_end"), 1);
  EXPECT_EQ(StepCount(r, "movel push_minus_end"), 1);
  const ThreadTruth* t = FinalThread(r, "button_thread");
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->engaged);
  // 4.8 mm of 1.5 mm thread: 3.2 turns to the seat, a little more as the thread loads up
  EXPECT_GT(t->turns, 3.1);
  EXPECT_LT(t->turns, 3.8);
  EXPECT_GT(t->clamp_force, 10.0);   // tight against the seat
  EXPECT_GE(t->grip_slips, 1);       // the grip was lost on the tight nut
  // a whole turn per grip: four grips for the skill's limit of 4 revolutions (a bad grip's
  // recovery grips again and screws on in the same grip's turn); the fourth is let go of for
  // good, no turn back and regrip after it
  EXPECT_EQ(StepCount(r, "screw"), 4 + StepCount(r, "recover"));
  EXPECT_EQ(StepCount(r, "regrip"), 3);
  EXPECT_EQ(StepCount(r, "turn-back"), 3);
  EXPECT_EQ(StepCount(r, "unwind"), 1);  // the wrist back where it started, clear of the nut
  EXPECT_EQ(StepCount(r, "put-on"), 1);
}

TEST(ScrewNutTest, AMissedThreadIsRetriedFromAShiftedPosition) {
  // The nut brought 1.8 mm off the thread's axis (it catches within 1.5 mm): the search ends
  // on the bolt's end face short of the pilot, the arm backs off, shifts and tries again
  // (thesis 3.3: "move the robot back, slightly modify the position, and try again").
  Project p = LoadProject(kProjects + "screw-nut-yumi");
  for (FrameSpec& f : p.station.spec.frames)
    if (f.name == "nut_over_stem") f.X_AF.translation().x() += 0.0018;
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  ASSERT_TRUE(r.success) << r.outcome;
  EXPECT_GE(StepCount(r, "back-off"), 1);
  EXPECT_EQ(StepCount(r, "put-on"), StepCount(r, "back-off") + 1);
  const ThreadTruth* t = FinalThread(r, "button_thread");
  ASSERT_NE(t, nullptr);
  EXPECT_GT(t->turns, 3.1);
}

TEST(EstopTest, TheWholeButtonIsAssembledInOneRun) {
  // Thesis 3.3's sequence in one cell: the case's orientation checked (it lies in its tray
  // either way round), case into its pocket the right way round and aligned, the tilted
  // insertion, the two-arm lift and turn (the case lies on the button's flange only once
  // turned: lifted by the button alone it would stay behind), nut picking, two-arm screwing
  // with estimated forces, storage; the left arm's tool change at its stand, the gray box into
  // its pocket on the same sensor, the snapfit, the gray box with the switch onto the table and
  // the yellow case from the storage on top of it while the left arm puts its tool back. Truth
  // from the simulator.
  const Loaded& l = Load("estop");
  RunOptions o;
  o.seed = 9;  // the case lies turned (seeds 1-8 draw it the right way round)
  const RunResult r = RunProject(l.project, l.cell, o);
  ASSERT_TRUE(r.success) << r.outcome;
  ASSERT_EQ(r.criteria.size(), 6u);  // with the finger extensions back in their stand
  for (const CriterionResult& c : r.criteria) EXPECT_TRUE(c.ok) << c.part_frame;
  std::map<std::string, std::string> arm_of;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") arm_of[s.skill] = s.arm;
  EXPECT_EQ(arm_of["box_in_fixture"], "yumi/left");
  EXPECT_EQ(arm_of["snapfit"], "yumi/left");
  EXPECT_EQ(arm_of["align"], "yumi/left");
  EXPECT_EQ(arm_of["peg_in_hole"], "yumi/right");
  EXPECT_EQ(arm_of["lift_turn"], "yumi/right+yumi/left");
  EXPECT_EQ(arm_of["screw_nut"], "yumi/left+yumi/right");
  // the picks overlap in time (one arm each)
  EXPECT_LT(r.steps[1].t_start, r.steps[0].t_end);
  // a skill of one arm runs while the other arm's native moves go on: the left arm puts the
  // gray box into its pocket while the right one puts the case into the storage
  const StepRecord* box_skill = nullptr;
  for (const StepRecord& s : r.steps)
    if (s.skill == "box_in_fixture" && box_skill == nullptr) box_skill = &s;
  ASSERT_NE(box_skill, nullptr);
  std::vector<std::string> right_moves_meanwhile;  // the storage task's moves
  for (const StepRecord& s : r.steps)
    if (s.arm == "yumi/right" && s.kind == "native" && s.t_start < box_skill->t_end &&
        s.t_end > box_skill->t_start)
      right_moves_meanwhile.push_back(s.name);
  EXPECT_FALSE(right_moves_meanwhile.empty());
  for (const std::string& n : right_moves_meanwhile)
    EXPECT_TRUE(n.rfind("movel storage", 0) == 0 || n.rfind("movel retract_right", 0) == 0 ||
                n == "release")
        << n;
  // the thread: caught, screwed about 3 turns (3.2 to the seat), a turn per grip
  const ThreadTruth* t = FinalThread(r, "button_thread");
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->engaged);
  EXPECT_GT(t->turns, 2.8);
  EXPECT_LT(t->turns, 3.8);
  EXPECT_GE(StepCount(r, "screw"), 4);   // 360 degrees a grip: tight in the fourth
  // screwed tight: clamping the case against the flange, the grip lost on the tight nut
  EXPECT_GT(t->clamp_force, 10.0);
  EXPECT_GE(t->grip_slips, 1);
  // turned and turned back: the case ends upright, on the gray box
  const Isometry3* X_WC = FinalPartPose(r, "yellow_case");
  ASSERT_NE(X_WC, nullptr);
  EXPECT_GT(X_WC->linear()(2, 2), 0.99);
  // seed 9's case lay turned in its tray (its peg, at (+15, +50) mm in the case, to the world's
  // -y of its centre): the check found it so, and the case ends the right way round (it
  // went into its pocket turned back, else the button would have missed its hole)
  Isometry3 X_WC0 = Isometry3::Identity();
  for (const auto& [name, X] : r.initial_part_poses)
    if (name == "yellow_case") X_WC0 = X;
  EXPECT_LT((X_WC0 * Vector3(0.015, 0.05, 0.0)).y(), X_WC0.translation().y());
  EXPECT_EQ(StepCount(r, "peg-at-min"), 1);
  EXPECT_EQ(StepCount(r, "movel case_place_turned"), 1);
  EXPECT_EQ(StepCount(r, "movel case_place"), 0);
  EXPECT_GT((*X_WC * Vector3(0.015, 0.05, 0.0)).y(), X_WC->translation().y());
  // the task table (thesis Table 3.1): the picks on one arm each, the turn and the screwing
  // on both
  std::map<std::string, std::vector<std::string>> task_arms;
  for (const StepRecord& s : r.steps)
    if (!s.task.empty() && !s.arm.empty()) task_arms[s.task].push_back(s.arm);  // a wait has none
  ASSERT_EQ(task_arms.size(), 19u);
  for (const std::string& a : task_arms["Pick red button"]) EXPECT_EQ(a, "yumi/right");
  for (const std::string& a : task_arms["Check orientation"]) EXPECT_EQ(a, "yumi/left");
  for (const std::string& a : task_arms["Pick nut"]) EXPECT_EQ(a, "yumi/left");
  for (const std::string& a : task_arms["Pick nut: push it into place"]) EXPECT_EQ(a, "yumi/left");
  // the left arm pushes the nut into place while the right one inserts the button
  double push_start = -1, push_end = -1, insert_start = -1, insert_end = -1;
  for (const StepRecord& s : r.steps) {
    if (s.task == "Pick nut: push it into place") {
      if (push_start < 0) push_start = s.t_start;
      push_end = s.t_end;
    }
    if (s.skill == "peg_in_hole") {
      if (insert_start < 0) insert_start = s.t_start;
      insert_end = s.t_end;
    }
  }
  EXPECT_LT(push_start, insert_end);
  EXPECT_GT(push_end, insert_start);
  EXPECT_EQ(task_arms["Put nut on thread, screw nut"].back(), "yumi/left+yumi/right");
  for (const std::string& a : task_arms["Do snapfit"]) EXPECT_EQ(a, "yumi/left");
  for (const std::string& a : task_arms["Put gray box and switch on table"]) EXPECT_EQ(a, "yumi/left");
  for (const std::string& a : task_arms["Put yellow case on top of gray box"]) EXPECT_EQ(a, "yumi/right");
  // the tool changes (thesis Table 3.1): the left arm's, to the extensions after the screwing
  // and before the gray box, and back while the right arm puts the case on top
  for (const char* task : {"Change tool", "Change tool (back)"}) {
    ASSERT_FALSE(task_arms[task].empty()) << task;
    for (const std::string& a : task_arms[task]) EXPECT_EQ(a, "yumi/left");
  }
  double coupled = -1, gray_box_picked = -1, uncoupled = -1, case_on_top_end = -1, case_on_top_start = -1;
  for (const StepRecord& s : r.steps) {
    if (s.name == "couple lock_a lock_b") coupled = s.t_end;
    if (s.name == "grip gray_box" && gray_box_picked < 0) gray_box_picked = s.t_start;
    if (s.name == "uncouple lock_a lock_b") uncoupled = s.t_start;
    if (s.task == "Put yellow case on top of gray box") {
      if (case_on_top_start < 0) case_on_top_start = s.t_start;
      case_on_top_end = s.t_end;
    }
  }
  EXPECT_GT(coupled, 0);
  EXPECT_LT(coupled, gray_box_picked);
  EXPECT_GT(uncoupled, case_on_top_start);
  EXPECT_LT(uncoupled, case_on_top_end);
  // the product ends on the table, off the fixture (free for the next cycle): the gray box
  // where it was put down, not in its pocket on the sensor
  const Isometry3* X_WB = FinalPartPose(r, "gray_box");
  ASSERT_NE(X_WB, nullptr);
  const Isometry3 X_WSpot = l.project.station.NominalFramePose("product_spot");
  EXPECT_LT((X_WB->translation() - X_WSpot.translation()).head<2>().norm(), 0.004);
  EXPECT_NEAR(X_WB->translation().z(), 0.0, 0.001);  // on the table top
  // no knock anywhere in the cell: the simulator's largest contact force stays that of grips
  // and presses (about 150 N here; a phantom box-box contact threw the case at 70 kN)
  EXPECT_LT(r.peak_true_contact_force, 1000.0);
  EXPECT_GT(r.cycle_time_s, 55.0);
  EXPECT_LT(r.cycle_time_s, 110.0);
}

TEST(CheckOrientationTest, TheSlideTellsWhichWayRoundTheCaseLies) {
  // Thesis 3.3, Fig. 3.18: the case lies in its tray either way round (seeded, p = 1/2); the
  // state the skill ends in must match the truth for every seed, and both ways must occur.
  const Project p = LoadProject(kProjects + "check-orientation-yumi");
  const auto cell = SimCell::Create(p.station);
  int turned = 0, as_drawn = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    RunOptions o;
    o.seed = seed;
    const RunResult r = RunProject(p, cell, o);
    ASSERT_TRUE(r.success) << "seed " << seed << ": " << r.outcome;
    Isometry3 X0 = Isometry3::Identity();
    for (const auto& [name, X] : r.initial_part_poses)
      if (name == "yellow_case") X0 = X;
    // the peg at (+15, +45) mm in the case: at the world's largest x and y unless turned
    const Vector3 peg_W = X0 * Vector3(0.015, 0.045, 0.0);
    const bool at_max = peg_W.y() > X0.translation().y();
    (at_max ? as_drawn : turned)++;
    EXPECT_EQ(StepCount(r, "peg-at-max"), at_max ? 1 : 0) << "seed " << seed;
    EXPECT_EQ(StepCount(r, "peg-at-min"), at_max ? 0 : 1) << "seed " << seed;
    // the program's <if>s on that state: one put-down or the other, never both; success
    // (the peg where it belongs) says the case ends the right way round either way
    EXPECT_EQ(StepCount(r, "movel case_back_on_plate"), at_max ? 1 : 0) << "seed " << seed;
    EXPECT_EQ(StepCount(r, "movel case_turned_on_plate"), at_max ? 0 : 1) << "seed " << seed;
    EXPECT_EQ(StepCount(r, "release"), 1) << "seed " << seed;
  }
  EXPECT_GT(turned, 0);
  EXPECT_GT(as_drawn, 0);
}

TEST(CheckOrientationTest, WithoutTheTurnATurnedCaseFailsTheCriterion) {
  // The same program with the turn's branch putting the case back unturned: a case that lay
  // turned ends with its peg in the other corner, about 10 cm from where it belongs.
  const Project p = LoadProject(ModifiedProject(
      "check-orientation-yumi", {{"target=\"case_turned_over_plate_high\"", "target=\"case_over_plate_high\""},
                                 {"target=\"case_turned_on_plate\"", "target=\"case_back_on_plate\""}}));
  const auto cell = SimCell::Create(p.station);
  RunOptions o;
  o.seed = 1;  // turned (TheSlideTellsWhichWayRoundTheCaseLies)
  const RunResult r = RunProject(p, cell, o);
  ASSERT_EQ(StepCount(r, "peg-at-min"), 1);
  EXPECT_FALSE(r.success);
  ASSERT_EQ(r.criteria.size(), 1u);
  EXPECT_GT(r.criteria[0].position_error, 0.08) << r.outcome;
}

TEST(ProgramIfTest, BadConditionsNameFileLineAndField) {
  const std::string co = "check-orientation-yumi";
  const std::string unknown =
      LoadError("<if skill=\"orientation\" ended_in=\"peg-at-max\">", "<if skill=\"orient\" ended_in=\"peg-at-max\">", co);
  EXPECT_NE(unknown.find("project.xml:22: project/program/if/@skill: no skill with id 'orient' runs before this <if>"),
            std::string::npos) << unknown;
  const std::string state =
      LoadError("ended_in=\"peg-at-max\"", "ended_in=\"peg-at-mid\"", co);
  EXPECT_NE(state.find("project.xml:22: project/program/if/@ended_in: skill 'orientation' (check_orientation) has no "
                       "state 'peg-at-mid'"), std::string::npos) << state;
  const std::string not_end = LoadError("ended_in=\"peg-at-max\"", "ended_in=\"slide\"", co);
  EXPECT_NE(not_end.find("@ended_in: state 'slide' of check_orientation never ends the skill (no transition to done)"),
            std::string::npos) << not_end;
  // an <if> before its skill
  const std::string before = LoadError("<skill id=\"orientation\"",
                                       "<if skill=\"orientation\" ended_in=\"peg-at-max\"><wait duration=\"0.1\"/></if>"
                                       "<skill id=\"orientation\"", co);
  EXPECT_NE(before.find("no skill with id 'orientation' runs before this <if>"), std::string::npos) << before;
  const std::string empty = LoadError("<release arm=\"yumi/left\"/>",
                                      "<if skill=\"orientation\" ended_in=\"peg-at-max\"></if><release arm=\"yumi/left\"/>", co);
  EXPECT_NE(empty.find("project/program/if: an <if> needs instructions"), std::string::npos) << empty;
  // ids are unique; another arm's sequence of the same parallel block may not have run its skill
  const std::string skill =
      "<skill id=\"orientation\" arm=\"yumi/left\" file=\"skills/check_orientation.xml\" sensor=\"table_ft\">"
      "<bind frame=\"f1\" to=\"plate_top\"/><bind tool=\"tcp\" to=\"gripper_left\"/></skill>";
  const std::string twice = LoadError("<release arm=\"yumi/left\"/>", skill + "<release arm=\"yumi/left\"/>", co);
  EXPECT_NE(twice.find("skill/@id: skill id 'orientation' is already given at line 17"), std::string::npos) << twice;
  const std::string upper = LoadError("<release arm=\"yumi/left\"/>",
                                      std::string(skill).replace(skill.find("orientation"), 11, "Orientation") +
                                          "<release arm=\"yumi/left\"/>", co);
  EXPECT_NE(upper.find("skill id 'Orientation' is already given at line 17"), std::string::npos) << upper;
  for (const char* bad : {"", "2nd", "a-b", "a b"}) {
    const std::string e = LoadError("<skill id=\"orientation\"", std::string("<skill id=\"") + bad + "\"", co);
    EXPECT_NE(e.find("skill/@id: '" + std::string(bad) + "' is no id: a letter, then letters, digits or _, at most 28"),
              std::string::npos) << e;
  }
  // nested <if>s: both must hold (here the same one twice, which does)
  const Project nested = LoadProject(ModifiedProject(
      co, {{"<movel arm=\"yumi/left\" target=\"case_back_on_plate\"",
            "<if skill=\"orientation\" ended_in=\"peg-at-max\"><wait duration=\"0.1\"/></if>"
            "<movel arm=\"yumi/left\" target=\"case_back_on_plate\""}}));
  const Instruction* inner = nullptr;
  for (const Instruction& in : nested.program)
    if (in.kind == Instruction::Kind::kWait) inner = &in;
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(inner->conditions.size(), 2u);
  const std::string other_arm = LoadError(
      "<release arm=\"yumi/left\"/>",
      "<parallel><sequence arm=\"yumi/left\">" + std::string(skill).replace(skill.find("orientation"), 11, "again") +
          "</sequence><sequence arm=\"yumi/right\"><if skill=\"again\" ended_in=\"peg-at-max\"><wait duration=\"0.1\"/>"
          "</if></sequence></parallel><release arm=\"yumi/left\"/>",
      co);
  EXPECT_NE(other_arm.find("project/program/parallel/sequence/if/@skill: skill 'again' (line "), std::string::npos) << other_arm;
  EXPECT_NE(other_arm.find("runs in another arm's sequence of this parallel block"), std::string::npos) << other_arm;
}


// ---- a tool change in a program (<couple>, <uncouple>) ------------------------------------

// A project in a temporary folder: YuMi with two finger extensions standing on the table, a
// program that takes them (the left gripper's seat `seat_frame`), lifts them, puts them down
// 10 cm further and leaves them there.
std::string ToolChangeProject(const std::string& name, const std::string& seat_frame,
                              const std::string& coupler = "lock_a lock_b",
                              const std::string& couple_arm = "yumi/left") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fc_tool_change_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "station.xml")
      << "<station version=\"1\">\n"
         "  <material name=\"abs\" stiffness=\"0\" damping=\"0\" friction=\"0.4\"/>\n"
         "  <robot name=\"yumi\" urdf=\"resource:robots/yumi/yumi.urdf\"/>\n"
         "  <part name=\"ext_a\" mass=\"0.0065\" material=\"abs\" xyz=\"0.375 0.2 0.015\" rpy_deg=\"180 0 0\">\n"
         "    <box size=\"0.008 0.02 0.015\" xyz=\"0.004 0 0.0075\"/></part>\n"
         "  <part name=\"ext_b\" mass=\"0.0065\" material=\"abs\" xyz=\"0.325 0.2 0.015\" rpy_deg=\"180 0 0\">\n"
         "    <box size=\"0.008 0.02 0.015\" xyz=\"-0.004 0 0.0075\"/></part>\n"
         "  <coupler name=\"lock_a\" link=\"yumi/yumi_finger_a_l\" part=\"ext_a\" xyz=\"0 0 0.0455\" capture=\"0.003\"/>\n"
         "  <coupler name=\"lock_b\" link=\"yumi/yumi_finger_b_l\" part=\"ext_b\" xyz=\"0 0 0.0455\" capture=\"0.003\"/>\n"
         "  <tool name=\"g_long\" robot=\"yumi\" arm=\"left\" xyz=\"0 0 0.1287\"/>\n"
         "  <frame name=\"seat\" xyz=\"0.35 0.2 0.0228\" rpy_deg=\"180 0 0\"/>\n"
         "  <frame name=\"seat_off\" xyz=\"0.35 0.205 0.0228\" rpy_deg=\"180 0 0\"/>\n"
         "  <frame name=\"above\" attached_to=\"seat\" xyz=\"0 0 -0.05\"/>\n"
         "  <frame name=\"put\" xyz=\"0.35 0.1 0.0228\" rpy_deg=\"180 0 0\"/>\n"
         "  <frame name=\"put_above\" attached_to=\"put\" xyz=\"0 0 -0.05\"/>\n"
         "  <frame name=\"ext_a_top\" attached_to=\"ext_a\"/>\n"
         "  <frame name=\"ext_a_put\" xyz=\"0.375 0.1 0.015\"/>\n"
         "</station>\n";
  std::ofstream(dir / "project.xml")
      << "<project version=\"1\" name=\"" << name << "\">\n"
         "  <station file=\"station.xml\"/>\n"
         "  <program>\n"
         "    <task name=\"Change tool\">\n"
         "      <movej arm=\"yumi/left\" target=\"above\" tool=\"g_long\"/>\n"
         "      <movel arm=\"yumi/left\" target=\"" << seat_frame << "\" tool=\"g_long\" speed=\"0.05\"/>\n"
         "      <couple arm=\"" << couple_arm << "\" coupler=\"" << coupler << "\"/>\n"
         "      <movel arm=\"yumi/left\" target=\"put_above\" tool=\"g_long\" speed=\"0.1\"/>\n"
         "      <movel arm=\"yumi/left\" target=\"put\" tool=\"g_long\" speed=\"0.05\"/>\n"
         "      <uncouple arm=\"yumi/left\" coupler=\"" << coupler << "\"/>\n"
         "      <movel arm=\"yumi/left\" target=\"put_above\" tool=\"g_long\" speed=\"0.1\"/>\n"
         "    </task>\n"
         "  </program>\n"
         "  <success><pose part_frame=\"ext_a_top\" target_frame=\"ext_a_put\" tolerance=\"0.003\"/></success>\n"
         "</project>\n";
  return dir.string();
}

// Taken over where they stand, the extensions are carried 10 cm and left there; the couple
// and uncouple steps take their lock time.
TEST(ToolChangeTest, TheProgramCarriesTheToolsToTheirNewPlace) {
  const Project p = LoadProject(ToolChangeProject("ok", "seat"));
  const RunResult r = RunProject(p, SimCell::Create(p.station), RunOptions{});
  ASSERT_TRUE(r.success) << r.outcome;
  for (const StepRecord& s : r.steps) {
    if (s.name.rfind("couple", 0) == 0 || s.name.rfind("uncouple", 0) == 0) {
      EXPECT_NEAR(s.t_end - s.t_start, 0.3, 0.005) << s.name;
    }
  }
  EXPECT_EQ(StepCount(r, "couple lock_a lock_b"), 1);
  EXPECT_EQ(StepCount(r, "uncouple lock_a lock_b"), 1);
  const Isometry3* X_b = FinalPartPose(r, "ext_b");
  ASSERT_NE(X_b, nullptr);
  EXPECT_NEAR(X_b->translation().y(), 0.1, 0.003);
  EXPECT_NEAR(X_b->translation().z(), 0.015, 0.001);  // standing on the table again
}

// 5 mm beside them the lock does not catch: the run fails at the couple and says how far off
// the tool was; the program stops there (the tools stay where they stood).
TEST(ToolChangeTest, ACoupleOutOfCaptureFailsTheRunWithTheDistance) {
  const Project p = LoadProject(ToolChangeProject("off", "seat_off"));
  const RunResult r = RunProject(p, SimCell::Create(p.station), RunOptions{});
  EXPECT_FALSE(r.success);
  const std::string said = "couple lock_a: the tool is ";
  const size_t at = r.outcome.find(said);
  ASSERT_NE(at, std::string::npos) << r.outcome;
  // 5 mm along y, and across x what the open fingers fall short of fully open (their drives'
  // Coulomb band, under 2 mm)
  const double mm = std::stod(r.outcome.substr(at + said.size()));
  EXPECT_GT(mm, 4.9);
  EXPECT_LT(mm, 5.5);
  EXPECT_NE(r.outcome.find("(capture 3.0 mm"), std::string::npos) << r.outcome;
  bool reported = false;
  for (const StepRecord& s : r.steps) reported |= s.name == "couple lock_a lock_b" && s.fired_by == "tool out of capture";
  EXPECT_TRUE(reported);
  const Isometry3* X_a = FinalPartPose(r, "ext_a");
  ASSERT_NE(X_a, nullptr);
  EXPECT_NEAR(X_a->translation().y(), 0.2, 0.001);
}

// An unknown coupler, one on another arm, or one named twice is an error at the line.
TEST(ToolChangeTest, ABadCouplerNamesTheProjectLine) {
  auto error = [](const std::string& name, const std::string& coupler, const std::string& arm) {
    try {
      LoadProject(ToolChangeProject(name, "seat", coupler, arm));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string unknown = error("unknown", "lock_a lock_c", "yumi/left");
  EXPECT_NE(unknown.find("project.xml:7: "), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("@coupler: unknown coupler 'lock_c'"), std::string::npos) << unknown;
  const std::string other = error("other_arm", "lock_a", "yumi/right");
  EXPECT_NE(other.find("project.xml:7: "), std::string::npos) << other;
  EXPECT_NE(other.find("'lock_a' is on yumi/yumi_finger_a_l, not on yumi/right"), std::string::npos) << other;
  const std::string twice = error("twice", "lock_a  lock_a", "yumi/left");
  EXPECT_NE(twice.find("'lock_a' named twice"), std::string::npos) << twice;
}

}  // namespace
}  // namespace fc
