// The skill composer's document (app/skill_composer): composing box-in-fixture's three
// guarded motions from nothing gives the stock skill (compared numerically after both are
// loaded by the skill loader) and that skill runs the stock project headless; open, edit,
// save round trips; validation messages name the field; undo and redo; forcecell <skill>
// files of guarded-motion form load, more general ones are refused with the reasons; adding
// to a skill library makes versions.

#include "app/skill_composer.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "backend/library/skill_library.h"
#include "backend/skills/executor.h"
#include "gui_test_env.h"
#include "station/errors.h"

namespace fc::studio {
namespace {

namespace fs = std::filesystem;
const std::string kProject = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture";
const std::string kStockSkill = kProject + "/skills/box_in_fixture.xml";

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fc_gui_composer_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Isometry3 Translation(double x, double y, double z) {
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vector3(x, y, z);
  return X;
}

// Box-in-fixture's skill composed from an empty composer with the composer's own edits
// (thesis 6.4 listing: z-search; y-search keeping F_z; x-search keeping F_z and F_y).
void ComposeBoxInFixture(SkillComposer* c) {
  c->New();
  ASSERT_TRUE(c->SetFrame({"f1", Translation(0.420, 0.010, 0.038), 0}).ok);
  ASSERT_TRUE(c->SetTool({"tool1", Translation(0.0, 0.0, 0.1132), 0}).ok);
  ASSERT_TRUE(c->SetController({"z-controller", 10.0, 200.0, 0}).ok);   // 0.01 N s^2/mm, 0.2 N s/mm
  ASSERT_TRUE(c->SetController({"y-controller", 20.0, 600.0, 0}).ok);

  // search in -z of f1 at 30 mm/s until F_z >= 3 N
  ASSERT_TRUE(c->AddAction().ok);
  ActionSpec a = c->spec().actions[0];
  EXPECT_EQ(a.direction.motiondir, MotionDir::kZ);
  EXPECT_LT(a.direction.search_velocity, 0.0);
  a.direction.search_velocity = -30.0 / 1000.0;
  a.direction.threshold = 3.0;
  ASSERT_TRUE(c->SetAction(0, a).ok);

  // search in -y at 40 mm/s keeping F_z = 3 N until F_y >= 3 N
  ASSERT_TRUE(c->AddAction().ok);
  ASSERT_TRUE(c->SetSearch(1, MotionDir::kY, -1).ok);
  ASSERT_TRUE(c->AddConstraint(1).ok);
  a = c->spec().actions[1];
  ASSERT_EQ(a.constraints.size(), 1u);
  EXPECT_EQ(a.constraints[0].motiondir, MotionDir::kZ);      // the first free direction
  EXPECT_EQ(a.constraints[0].controller_id, "z-controller");
  a.id = "y-search";
  a.direction.search_velocity = -40.0 / 1000.0;
  a.direction.threshold = 3.0;
  a.constraints[0].value = 3.0;
  ASSERT_TRUE(c->SetAction(1, a).ok);

  // search in +x at 40 mm/s keeping F_z = 2 N and F_y = 3 N until F_x <= -6 N
  ASSERT_TRUE(c->AddAction().ok);
  ASSERT_TRUE(c->SetSearch(2, MotionDir::kX, +1).ok);
  EXPECT_LT(c->spec().actions[2].direction.threshold, 0.0);  // a contact pushes back against +x
  ASSERT_TRUE(c->AddConstraint(2).ok);
  ASSERT_TRUE(c->AddConstraint(2).ok);
  a = c->spec().actions[2];
  ASSERT_EQ(a.constraints.size(), 2u);
  EXPECT_EQ(a.constraints[1].motiondir, MotionDir::kY);
  a.id = "x-search";
  a.direction.search_velocity = 40.0 / 1000.0;
  a.direction.threshold = -6.0;
  a.constraints[0].value = 2.0;
  a.constraints[1].value = 3.0;
  a.constraints[1].controller_id = "y-controller";
  ASSERT_TRUE(c->SetAction(2, a).ok);
  // the first action's default id
  a = c->spec().actions[0];
  EXPECT_EQ(a.id, "z-search");
}

void ExpectPoseNear(const Isometry3& a, const Isometry3& b, const std::string& what) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12) << what;
}

// Both specs as the loader reads them, compared field by field, numerically.
void ExpectEquivalent(const SkillSpec& got, const SkillSpec& want) {
  ASSERT_EQ(got.frames.size(), want.frames.size());
  for (const SkillFrameSpec& f : want.frames) {
    const SkillFrameSpec* g = got.FindFrame(f.id);
    ASSERT_NE(g, nullptr) << f.id;
    ExpectPoseNear(g->X_RF, f.X_RF, "frame " + f.id);
  }
  ASSERT_EQ(got.tools.size(), want.tools.size());
  for (const ToolTransformSpec& t : want.tools) {
    const ToolTransformSpec* g = got.FindTool(t.id);
    ASSERT_NE(g, nullptr) << t.id;
    ExpectPoseNear(g->X_ET, t.X_ET, "tool " + t.id);
  }
  EXPECT_DOUBLE_EQ(got.force_limit, want.force_limit);
  ASSERT_EQ(got.actions.size(), want.actions.size());
  for (size_t i = 0; i < want.actions.size(); ++i) {
    const ActionSpec &g = got.actions[i], &w = want.actions[i];
    SCOPED_TRACE(w.id);
    EXPECT_EQ(g.id, w.id);
    EXPECT_EQ(g.tool, w.tool);
    EXPECT_EQ(g.direction.motionframe, w.direction.motionframe);
    EXPECT_EQ(g.direction.motiondir, w.direction.motiondir);
    EXPECT_NEAR(g.direction.search_velocity, w.direction.search_velocity, 1e-12);
    EXPECT_NEAR(g.direction.threshold, w.direction.threshold, 1e-12);
    EXPECT_NEAR(g.timeout_s, w.timeout_s, 1e-12);
    ASSERT_EQ(g.constraints.size(), w.constraints.size());
    for (size_t k = 0; k < w.constraints.size(); ++k) {
      const ConstraintSpec &gc = g.constraints[k], &wc = w.constraints[k];
      EXPECT_EQ(gc.type, wc.type);
      EXPECT_EQ(gc.motionframe, wc.motionframe);
      EXPECT_EQ(gc.motiondir, wc.motiondir);
      EXPECT_NEAR(gc.value, wc.value, 1e-12);
      // the controller by its gains (ids may differ in another composition)
      const ImpedanceParamsSpec* gp = got.FindController(gc.controller_id);
      const ImpedanceParamsSpec* wp = want.FindController(wc.controller_id);
      ASSERT_NE(gp, nullptr);
      ASSERT_NE(wp, nullptr);
      EXPECT_NEAR(gp->M, wp->M, 1e-9);
      EXPECT_NEAR(gp->D, wp->D, 1e-9);
    }
  }
}

void ExpectSameMachine(const StateMachine& got, const StateMachine& want) {
  ASSERT_EQ(got.states.size(), want.states.size());
  EXPECT_DOUBLE_EQ(got.force_limit, want.force_limit);
  for (size_t i = 0; i < want.states.size(); ++i) {
    const SkillState &g = got.states[i], &w = want.states[i];
    SCOPED_TRACE(w.name);
    EXPECT_EQ(g.name, w.name);
    ExpectPoseNear(g.X_RF1, w.X_RF1, "X_RF1");
    ExpectPoseNear(g.X_ET, w.X_ET, "X_ET");
    for (int o = 0; o < 6; ++o) {
      EXPECT_EQ(g.outputs[o].kind, w.outputs[o].kind) << o;
      EXPECT_NEAR(g.outputs[o].value, w.outputs[o].value, 1e-12) << o;
      EXPECT_NEAR(g.outputs[o].M, w.outputs[o].M, 1e-9) << o;
      EXPECT_NEAR(g.outputs[o].D, w.outputs[o].D, 1e-9) << o;
    }
    ASSERT_EQ(g.transitions.size(), w.transitions.size());
    for (size_t k = 0; k < w.transitions.size(); ++k) {
      EXPECT_EQ(g.transitions[k].target, w.transitions[k].target);
      EXPECT_EQ(g.transitions[k].when.output, w.transitions[k].when.output);
      EXPECT_EQ(g.transitions[k].when.greater, w.transitions[k].when.greater);
      EXPECT_NEAR(g.transitions[k].when.threshold, w.transitions[k].when.threshold, 1e-12);
    }
  }
}

class SkillComposerTest : public ::testing::Test {
 protected:
  void SetUp() override { testing::App(); }
};

TEST_F(SkillComposerTest, ComposedFromNothingEqualsTheStockSkill) {
  SkillComposer c;
  ComposeBoxInFixture(&c);
  ASSERT_TRUE(c.valid()) << (c.messages().empty() ? "" : c.messages().front().text);
  const fs::path dir = TempDir("equal");
  const std::string file = (dir / "composed.xml").string();
  ASSERT_TRUE(c.SaveXml(file).ok);
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  const SkillSpec composed = LoadSkillSpec(file);
  const SkillSpec stock = LoadSkillSpec(kStockSkill);
  ExpectEquivalent(composed, stock);
  ExpectSameMachine(GenerateStateMachine(composed), GenerateStateMachine(stock));
  // the machine the composer shows is the one the executor gets
  ASSERT_TRUE(c.machine().has_value());
  ExpectSameMachine(*c.machine(), GenerateStateMachine(stock));
  EXPECT_EQ(c.machine()->states[1].transitions[0].target, "x-search");
  EXPECT_EQ(c.machine()->states[2].transitions[0].target, "done");
}

TEST_F(SkillComposerTest, ComposedSkillRunsTheStockProjectHeadless) {
  SkillComposer c;
  ComposeBoxInFixture(&c);
  const fs::path dir = TempDir("run");
  fs::copy(kProject, dir / "box-in-fixture", fs::copy_options::recursive);
  const fs::path skill = dir / "box-in-fixture" / "skills" / "box_in_fixture.xml";
  // the composer's own XML replaces the stock file
  ASSERT_TRUE(c.SaveXml(skill.string()).ok);
  {
    std::ifstream in(skill);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), c.Xml());
  }
  const Project p = LoadProject((dir / "box-in-fixture").string());
  bool uses_it = false;
  for (const Instruction& i : p.program)
    if (i.skill && fs::equivalent(i.skill_file, skill)) uses_it = true;
  ASSERT_TRUE(uses_it);
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(p, SimCell::Create(p.station), o);
  EXPECT_TRUE(r.success) << r.outcome;
  std::vector<std::string> skills;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") {
      skills.push_back(s.name);
      if (s.threshold > 0)
        EXPECT_GE(s.signal, s.threshold) << s.name;
      else
        EXPECT_LE(s.signal, s.threshold) << s.name;
    }
  EXPECT_EQ(skills, (std::vector<std::string>{"z-search", "y-search", "x-search"}));
  ASSERT_EQ(r.criteria.size(), 1u);
  EXPECT_LT(r.criteria[0].position_error, 0.0005);
}

TEST_F(SkillComposerTest, OpenEditSaveRoundTrip) {
  SkillComposer c;
  ASSERT_TRUE(c.Open(kStockSkill).ok);
  EXPECT_EQ(c.path(), kStockSkill);
  EXPECT_EQ(c.skill().name, "box_in_fixture");
  ASSERT_EQ(c.spec().actions.size(), 3u);
  EXPECT_TRUE(c.valid());
  EXPECT_FALSE(c.dirty());
  ActionSpec y = c.spec().actions[1];
  y.direction.threshold = 4.0;
  y.constraints[0].value = 2.5;
  ASSERT_TRUE(c.SetAction(1, y).ok);
  EXPECT_TRUE(c.dirty());

  const fs::path dir = TempDir("roundtrip");
  const std::string file = (dir / "edited.xml").string();
  ASSERT_TRUE(c.SaveXml(file).ok);
  EXPECT_FALSE(c.dirty());
  EXPECT_EQ(c.path(), file);
  SkillSpec want = LoadSkillSpec(kStockSkill);
  want.actions[1].direction.threshold = 4.0;
  want.actions[1].constraints[0].value = 2.5;
  ExpectEquivalent(LoadSkillSpec(file), want);

  SkillComposer again;
  ASSERT_TRUE(again.Open(file).ok);
  EXPECT_EQ(again.Xml(), c.Xml());
  // saving over an existing file replaces it whole
  ASSERT_TRUE(again.RemoveAction(2).ok);
  ASSERT_TRUE(again.SaveXml(file).ok);
  EXPECT_EQ(LoadSkillSpec(file).actions.size(), 2u);
  EXPECT_FALSE(fs::exists(file + ".tmp"));
}

TEST_F(SkillComposerTest, ValidationMessagesNameTheField) {
  SkillComposer c;
  ASSERT_TRUE(c.Open(kStockSkill).ok);
  ActionSpec z = c.spec().actions[0];
  z.direction.threshold = 0.0;
  ASSERT_TRUE(c.SetAction(0, z).ok);   // kept: the message says what is wrong
  ASSERT_EQ(c.messages().size(), 1u);
  EXPECT_EQ(c.messages()[0].field, "Action[z-search]/Direction/threshold");
  EXPECT_EQ(c.messages()[0].action, 0);
  EXPECT_NE(c.messages()[0].message.find("threshold must not be zero"), std::string::npos);
  EXPECT_NE(c.messages()[0].text.find("box_in_fixture.xml:"), std::string::npos) << c.messages()[0].text;
  EXPECT_FALSE(c.machine().has_value());
  // an invalid skill is neither saved nor added
  const fs::path dir = TempDir("invalid");
  const EditResult saved = c.SaveXml((dir / "bad.xml").string());
  EXPECT_FALSE(saved.ok);
  EXPECT_EQ(saved.field, "Action[z-search]/Direction/threshold");
  EXPECT_FALSE(fs::exists(dir / "bad.xml"));

  // and an unknown frame on the next action
  ActionSpec y = c.spec().actions[1];
  y.direction.motionframe = "f9";
  ASSERT_TRUE(c.SetAction(1, y).ok);
  ASSERT_EQ(c.messages().size(), 2u);
  EXPECT_EQ(c.messages()[1].field, "Action[y-search]/Direction/motionframe");
  EXPECT_EQ(c.messages()[1].action, 1);
  EXPECT_NE(c.messages()[1].message.find("unknown frame 'f9'"), std::string::npos) << c.messages()[1].message;
  // the same messages `forcecell skill validate` prints for the XML
  const SkillParseResult r = ParseSkillSpecString(c.Xml(), "x.xml");
  ASSERT_EQ(r.diagnostics.size(), c.messages().size());
  for (size_t i = 0; i < r.diagnostics.size(); ++i) EXPECT_EQ(r.diagnostics[i].field, c.messages()[i].field);

  // a constraint in another frame than the search passes the loader but not the generator
  ASSERT_TRUE(c.undo_stack()->canUndo());
  c.undo_stack()->undo();
  c.undo_stack()->undo();
  ASSERT_TRUE(c.valid());
  ASSERT_TRUE(c.SetFrame({"f2", Isometry3::Identity(), 0}).ok);
  y = c.spec().actions[1];
  y.constraints[0].motionframe = "f2";
  ASSERT_TRUE(c.SetAction(1, y).ok);
  ASSERT_EQ(c.messages().size(), 1u);
  EXPECT_EQ(c.messages()[0].field, "Action[y-search]/Constraint/motionframe");
  EXPECT_NE(c.messages()[0].message.find("second kinematic chain"), std::string::npos);
  EXPECT_EQ(c.messages()[0].action, 1);
}

TEST_F(SkillComposerTest, UndoAndRedoEveryEdit) {
  SkillComposer c;
  const std::string empty = c.Xml();
  ComposeBoxInFixture(&c);
  const std::string composed = c.Xml();
  const int n = c.undo_stack()->count();
  EXPECT_GE(n, 12);
  ASSERT_TRUE(c.MoveAction(2, 0).ok);
  EXPECT_EQ(c.spec().actions[0].id, "x-search");
  c.undo_stack()->undo();
  EXPECT_EQ(c.Xml(), composed);
  c.undo_stack()->redo();
  EXPECT_EQ(c.spec().actions[0].id, "x-search");
  const std::string moved = c.Xml();
  c.undo_stack()->undo();
  // an edit that changes nothing makes no command
  ASSERT_TRUE(c.SetAction(0, c.spec().actions[0]).ok);
  EXPECT_EQ(c.undo_stack()->index(), n);
  // refused edits leave no command either
  EXPECT_FALSE(c.RemoveAction(7).ok);
  EXPECT_FALSE(c.MoveAction(0, 3).ok);
  EXPECT_EQ(c.undo_stack()->index(), n);
  while (c.undo_stack()->canUndo()) c.undo_stack()->undo();
  EXPECT_EQ(c.Xml(), empty);
  EXPECT_TRUE(c.spec().actions.empty());
  while (c.undo_stack()->index() < n) c.undo_stack()->redo();
  EXPECT_EQ(c.Xml(), composed);
  while (c.undo_stack()->canRedo()) c.undo_stack()->redo();   // the move again
  EXPECT_EQ(c.Xml(), moved);
  EXPECT_TRUE(c.valid());
}

TEST_F(SkillComposerTest, GuardedMotionSkillFilesLoadOthersAreRefused) {
  const std::string chain = R"(<?xml version="1.0"?>
<skill version="1" name="press_down" force_limit="25">
  <description>Down onto the plate, then along it.</description>
  <frame id="plate" xyz="0.4 0 0.02" rpy_deg="0 0 90"/>
  <tool id="tcp" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <impedance id="press" M="10" D="250"/>
  <state id="down" frame="plate" tool="tcp" timeout="3">
    <velocity dir="z" value="-8" unit="mm/s"/>
    <transition to="slide"><force dir="z" ge="2" unit="N"/></transition>
  </state>
  <state id="slide" frame="plate" tool="tcp" timeout="4">
    <velocity dir="y" value="5" unit="mm/s"/>
    <force dir="z" value="1.5" unit="N" impedance="press"/>
    <transition to="done"><force dir="y" le="-2.5" unit="N"/></transition>
  </state>
</skill>
)";
  SkillComposer c;
  const EditResult r = c.OpenXml(chain, "press_down.xml");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(c.skill().name, "press_down");
  EXPECT_EQ(c.skill().description, "Down onto the plate, then along it.");
  EXPECT_EQ(c.path(), "");   // saving writes the thesis format: never over the <skill> file
  ASSERT_TRUE(c.valid()) << c.messages().front().text;
  ASSERT_EQ(c.spec().actions.size(), 2u);
  const ActionSpec& slide = c.spec().actions[1];
  EXPECT_EQ(slide.direction.motiondir, MotionDir::kY);
  EXPECT_NEAR(slide.direction.search_velocity, 0.005, 1e-12);
  EXPECT_NEAR(slide.direction.threshold, -2.5, 1e-12);
  EXPECT_NEAR(slide.timeout_s, 4.0, 1e-12);
  ASSERT_EQ(slide.constraints.size(), 1u);
  EXPECT_NEAR(slide.constraints[0].value, 1.5, 1e-12);
  EXPECT_NEAR(c.spec().FindController(slide.constraints[0].controller_id)->D, 250.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.spec().force_limit, 25.0);
  // the thesis XML it writes runs as the same machine
  ASSERT_TRUE(c.machine().has_value());
  ExpectSameMachine(*c.machine(), ParseStateMachineSkill(chain, "press_down.xml"));

  // a loop back is too general
  std::string loop = chain;
  loop.replace(loop.find("<transition to=\"done\">"), 22, "<transition to=\"down\">");
  const EditResult refused = c.OpenXml(loop, "loop.xml");
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find("too general"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("state 'slide' loops back to 'down'"), std::string::npos) << refused.message;
  EXPECT_EQ(c.skill().name, "press_down");   // unchanged
  // so are the stock projects' state-machine skills with time, travel or position conditions
  const EditResult orient = c.Open(std::string(FC_SOURCE_DIR) + "/projects/check-orientation-yumi/skills/check_orientation.xml");
  EXPECT_FALSE(orient.ok);
  EXPECT_NE(orient.message.find("too general"), std::string::npos) << orient.message;
  // a broken file names its problems
  const EditResult broken = c.OpenXml("<SkillSpecification><Action id=\"a\"/></SkillSpecification>", "broken.xml");
  EXPECT_FALSE(broken.ok);
  EXPECT_NE(broken.message.find("broken.xml:1: Action[a]/@tool"), std::string::npos) << broken.message;
}

TEST_F(SkillComposerTest, AddToLibraryMakesVersions) {
  const fs::path dir = TempDir("library");
  SkillLibrary lib((dir / "lib.db").string());
  SkillComposer c;
  ComposeBoxInFixture(&c);
  ASSERT_TRUE(c.SetName("composed_box").ok);
  ASSERT_TRUE(c.SetDescription("Box into the corner fixture by three guarded motions").ok);
  DeviceRequirements req;
  req.robot_kinds = {"yumi"};
  req.force_sensing = {"ft_table"};
  req.fixture = true;
  int v = 0;
  ASSERT_TRUE(c.AddToLibrary(&lib, req, &v).ok);
  EXPECT_EQ(v, 1);
  ASSERT_TRUE(c.AddToLibrary(&lib, req, &v).ok);   // same content: the same version
  EXPECT_EQ(v, 1);
  ActionSpec z = c.spec().actions[0];
  z.direction.search_velocity = -0.02;
  ASSERT_TRUE(c.SetAction(0, z).ok);
  ASSERT_TRUE(c.AddToLibrary(&lib, req, &v).ok);
  EXPECT_EQ(v, 2);
  const std::optional<SkillRecord> r = lib.Find("composed_box", 2);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->format, kFormatSkillSpecification);
  EXPECT_EQ(r->requirements, req);
  EXPECT_EQ(r->description, "Box into the corner fixture by three guarded motions");
  const SkillParseResult parsed = ParseSkillSpecString(r->specification, "lib");
  ASSERT_TRUE(parsed.spec.has_value());
  EXPECT_NEAR(parsed.spec->actions[0].direction.search_velocity, -0.02, 1e-12);
  EXPECT_EQ(lib.Versions("composed_box"), (std::vector<int>{1, 2}));
  // a name the library refuses comes back as a message naming the field
  ASSERT_TRUE(c.SetName("no spaces allowed").ok);
  const EditResult bad = c.AddToLibrary(&lib, req, &v);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("skill name"), std::string::npos) << bad.message;
}

}  // namespace
}  // namespace fc::studio
