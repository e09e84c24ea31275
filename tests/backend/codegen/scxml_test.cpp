// The generated SCXML is valid for QtScxml (no parse errors) for every skill of every stock
// project, and runs: `sample` events move it along its transitions. Only this test links Qt.

#include <gtest/gtest.h>

#include <QBuffer>
#include <QCoreApplication>
#include <QScxmlStateMachine>
#include <QVariantMap>

#include <filesystem>
#include <memory>

#include "backend/codegen/generate.h"
#include "backend/codegen/scxml.h"
#include "backend/codegen/skill_instances.h"
#include "tests/backend/codegen/test_util.h"

namespace fc::codegen {
namespace {

namespace fs = std::filesystem;

class CodegenScxml : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (QCoreApplication::instance() == nullptr) {
      static int argc = 1;
      static char name[] = "fc_codegen_tests";
      static char* argv[] = {name, nullptr};
      app_ = new QCoreApplication(argc, argv);
    }
  }

  static std::string Errors(const QScxmlStateMachine& sm) {
    std::string s;
    for (const QScxmlError& e : sm.parseErrors()) s += e.toString().toStdString() + "\n";
    return s;
  }

  static void Spin() {
    for (int i = 0; i < 20; ++i) QCoreApplication::processEvents();
  }

  static std::unique_ptr<QScxmlStateMachine> Load(const std::string& text, const std::string& label) {
    QByteArray bytes(text.data(), static_cast<qsizetype>(text.size()));
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::ReadOnly);
    return std::unique_ptr<QScxmlStateMachine>(
        QScxmlStateMachine::fromData(&buffer, QString::fromStdString(label)));
  }

  static QStringList Active(const QScxmlStateMachine& sm) { return sm.activeStateNames(); }

  static void Sample(QScxmlStateMachine* sm, const QVariantMap& data) {
    sm->submitEvent(QStringLiteral("sample"), data);
    Spin();
  }

  static inline QCoreApplication* app_ = nullptr;
};

TEST_F(CodegenScxml, EveryStockSkillLoadsAndStartsInQtScxml) {
  const fs::path out = fs::path(::testing::TempDir()) / "fc_codegen_scxml";
  int files = 0;
  for (const std::string& folder : test::StockProjects()) {
    SCOPED_TRACE(folder);
    const Project p = LoadProject(folder);
    const std::vector<GeneratedFile> generated = GenerateCode(p);
    WriteGeneratedFiles(generated, (out / p.name).string());
    for (const SkillInstance& s : CollectSkills(p)) {
      const fs::path file = out / p.name / "skills" / (s.name + ".scxml");
      ASSERT_TRUE(fs::exists(file)) << file;
      std::unique_ptr<QScxmlStateMachine> sm(
          QScxmlStateMachine::fromFile(QString::fromStdString(file.string())));
      ASSERT_NE(sm, nullptr);
      EXPECT_TRUE(sm->parseErrors().isEmpty()) << file << ":\n" << Errors(*sm);
      ASSERT_NE(sm->dataModel(), nullptr) << "the ecmascript data model";
      sm->start();
      Spin();
      EXPECT_TRUE(sm->isRunning()) << file;
      const std::string initial = s.instruction->skill->states.front().name;
      EXPECT_TRUE(Active(*sm).contains(QString::fromStdString(initial))) << file << " in " << initial;
      // a quiet sample (nothing reached, no force) keeps it there
      Sample(sm.get(), {{"t_state", 0.001}, {"f_norm", 0.0}});
      EXPECT_TRUE(Active(*sm).contains(QString::fromStdString(initial))) << file;
      ++files;
    }
  }
  EXPECT_GE(files, 10) << "every stock project's skills";
}

TEST_F(CodegenScxml, SnapfitRunsAlongItsTransitions) {
  const Project p = LoadProject(test::StockProject("snapfit-yumi"));
  const std::vector<SkillInstance> skills = CollectSkills(p);
  ASSERT_EQ(skills.size(), 1u);
  const std::string text = WriteScxml(*skills[0].instruction->skill, skills[0].name);
  std::unique_ptr<QScxmlStateMachine> sm = Load(text, "snapfit.scxml");
  ASSERT_TRUE(sm->parseErrors().isEmpty()) << Errors(*sm);
  sm->start();
  Spin();
  ASSERT_EQ(Active(*sm), QStringList{"approach"});
  // approach -> contact on travel z <= -3 mm
  Sample(sm.get(), {{"t_state", 0.1}, {"f_norm", 0.0}, {"travel_z", -0.0029}});
  EXPECT_EQ(Active(*sm), QStringList{"approach"});
  Sample(sm.get(), {{"t_state", 0.16}, {"f_norm", 0.0}, {"travel_z", -0.0031}});
  EXPECT_EQ(Active(*sm), QStringList{"contact"});
  // contact -> x-search on F_z >= 3 N, armed 40 ms after the state started
  Sample(sm.get(), {{"t_state", 0.02}, {"f_norm", 3.5}, {"F_z", 3.5}});
  EXPECT_EQ(Active(*sm), QStringList{"contact"}) << "not armed yet";
  Sample(sm.get(), {{"t_state", 0.3}, {"f_norm", 2.9}, {"F_z", 2.9}});
  EXPECT_EQ(Active(*sm), QStringList{"contact"});
  Sample(sm.get(), {{"t_state", 0.3}, {"f_norm", 3.1}, {"F_z", 3.1}});
  EXPECT_EQ(Active(*sm), QStringList{"x-search"});
  // the force limit ends the skill in fail, with the reason in the data model
  Sample(sm.get(), {{"t_state", 0.1}, {"f_norm", 41.0}, {"F_z", 41.0}});
  Spin();
  EXPECT_FALSE(sm->isRunning()) << "reached a final state";
  EXPECT_NE(sm->dataModel()->scxmlProperty("reason").toString().toStdString().find("force limit"),
            std::string::npos);
}

TEST_F(CodegenScxml, TimeoutFailsAndTheLastStateSucceeds) {
  const Project p = LoadProject(test::StockProject("box-in-fixture"));
  const StateMachine& machine = *CollectSkills(p).at(0).instruction->skill;
  std::unique_ptr<QScxmlStateMachine> sm = Load(WriteScxml(machine), "box.scxml");
  ASSERT_TRUE(sm->parseErrors().isEmpty()) << Errors(*sm);
  sm->start();
  Spin();
  ASSERT_EQ(Active(*sm), QStringList{"z-search"});
  Sample(sm.get(), {{"t_state", machine.states[0].timeout_s + 0.01}, {"f_norm", 0.0}});
  EXPECT_FALSE(sm->isRunning());
  EXPECT_NE(sm->dataModel()->scxmlProperty("reason").toString().toStdString().find("timeout"),
            std::string::npos);

  // z-search, y-search, x-search (threshold F_x <= -6 N) and done
  sm = Load(WriteScxml(machine), "box.scxml");
  sm->start();
  Spin();
  Sample(sm.get(), {{"t_state", 0.5}, {"f_norm", 3.2}, {"F_z", 3.2}});
  ASSERT_EQ(Active(*sm), QStringList{"y-search"});
  Sample(sm.get(), {{"t_state", 0.5}, {"f_norm", 4.0}, {"F_y", 3.2}});
  ASSERT_EQ(Active(*sm), QStringList{"x-search"});
  Sample(sm.get(), {{"t_state", 0.5}, {"f_norm", 6.5}, {"F_x", -5.0}});
  ASSERT_EQ(Active(*sm), QStringList{"x-search"});
  Sample(sm.get(), {{"t_state", 0.5}, {"f_norm", 6.5}, {"F_x", -6.5}});
  EXPECT_FALSE(sm->isRunning());
  EXPECT_EQ(sm->dataModel()->scxmlProperty("reason").toString(), QString());
}

TEST(CodegenScxmlText, ConditionsCarryTheirDescription) {
  Condition c;
  c.kind = Condition::Kind::kAll;
  Condition f;
  f.kind = Condition::Kind::kForce;
  f.output = 3;
  f.greater = false;
  f.threshold = -0.3;
  Condition t;
  t.kind = Condition::Kind::kTravel;
  t.output = 3;
  t.threshold = 0.2;
  c.children = {t, f};
  EXPECT_EQ(ScxmlCondition(c),
            "/* all(travel rx >= 11.46 deg, M_rx <= -0.30 Nm) */ (_event.data.travel_rx >= 0.2 && "
            "(_event.data.t_state >= arm_delay && _event.data.F_rx <= -0.3))");
}

}  // namespace
}  // namespace fc::codegen
