// Typed parameters set into a skill's specification (backend/library/skill_parameters.h):
// paths into both formats, a record whose places do not hold its defaults is refused, values
// are checked against type and range, and every stock record's parameters have places that
// hold their defaults (the default library validates on seeding).

#include "backend/library/skill_parameters.h"

#include <gtest/gtest.h>

#include "backend/library/default_library.h"
#include "backend/skills/skill_spec.h"
#include "backend/skills/state_machine.h"
#include "station/errors.h"
#include "tests/backend/library/library_test_util.h"

namespace fc {
namespace {

SkillRecord Guarded() {
  SkillRecord r;
  r.name = "probe";
  r.version = 1;
  r.format = kFormatForcecellSkill;
  r.specification = testing::GuardedSpec("probe", -10);
  r.requirements.force_sensing = {"any"};
  SkillParameter speed;
  speed.name = "search_speed";
  speed.unit = "mm/s";
  speed.default_value = "-10";
  speed.min = -50;
  speed.max = -1;
  speed.at = "state[search]/velocity[z]/@value";
  r.parameters.push_back(speed);
  return r;
}

std::string Error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SkillParameters, AValueIsWrittenAtItsPlaceAndTheSkillStillLoads) {
  const SkillRecord r = Guarded();
  EXPECT_EQ(ParameterTextAt(r, r.parameters[0], "x", 0), std::vector<std::string>{"-10"});
  EXPECT_EQ(ApplyParameters(r, {}, "x", "f"), r.specification);   // nothing set: the text as is
  SkillRecord set = r;
  set.specification = ApplyParameters(r, {{"search_speed", "-25", 3}}, "station.xml", "op/skill");
  EXPECT_EQ(ParameterTextAt(set, r.parameters[0], "x", 0), std::vector<std::string>{"-25"});
  // the instance is a skill with the new speed: -25 mm/s along z
  const StateMachine sm = ParseStateMachineSkill(set.specification, "instance");
  ASSERT_EQ(sm.states.size(), 1u);
  EXPECT_NEAR(sm.states[0].outputs[2].value, -0.025, 1e-12);
}

TEST(SkillParameters, BadValuesNameTheLineAndTheParameter) {
  const SkillRecord r = Guarded();
  const auto apply = [&](const std::string& name, const std::string& value) {
    return Error([&] { ApplyParameters(r, {{name, value, 7}}, "station.xml", "op/skill"); });
  };
  EXPECT_NE(apply("search_speed", "-60").find("station.xml:7: op/skill/param[search_speed]/@value: -60 is below min -50 [mm/s]"),
            std::string::npos)
      << apply("search_speed", "-60");
  EXPECT_NE(apply("search_speed", "fast").find("not a number"), std::string::npos);
  EXPECT_NE(apply("speed", "-5").find("op/skill/param[speed]/@name: skill probe v1 has no parameter 'speed' (its parameters: search_speed)"),
            std::string::npos)
      << apply("speed", "-5");
  SkillRecord bound = r;
  bound.parameters[0].at.clear();
  EXPECT_NE(Error([&] { ApplyParameters(bound, {{"search_speed", "-5", 1}}, "s", "f"); }).find("set by the project's bindings"),
            std::string::npos);
}

TEST(SkillParameters, ARecordWhosePlacesDoNotHoldItsDefaultsIsRefused) {
  SkillRecord r = Guarded();
  EXPECT_NO_THROW(ValidateRecord(r, "lib.xml", 4));
  r.parameters[0].default_value = "-12";
  EXPECT_NE(Error([&] { ValidateRecord(r, "lib.xml", 4); })
                .find("lib.xml:4: skill \"probe\": parameter \"search_speed\": default: \"-12\" but the specification has \"-10\""),
            std::string::npos)
      << Error([&] { ValidateRecord(r, "lib.xml", 4); });
  r = Guarded();
  r.parameters[0].at = "state[seek]/velocity[z]/@value";
  EXPECT_NE(Error([&] { ValidateRecord(r, "lib.xml", 4); }).find("<skill> has no <state[seek]>"), std::string::npos)
      << Error([&] { ValidateRecord(r, "lib.xml", 4); });
  r.parameters[0].at = "state/@timeout";   // one state: no key needed, but the value differs
  EXPECT_NE(Error([&] { ValidateRecord(r, "lib.xml", 4); }).find("has \"5\""), std::string::npos);
  r.parameters[0].at = "frame/@xyz/x";
  EXPECT_NE(Error([&] { ValidateRecord(r, "lib.xml", 4); }).find("is not the last step"), std::string::npos);
}

TEST(SkillParameters, ThesisFormatTextPlacesAndVectors) {
  testing::TempDir dir;
  SkillLibrary lib = OpenLibrary(dir / "library.db");
  const SkillRecord r = lib.Show("box_in_fixture");   // a thesis SkillSpecification
  ASSERT_EQ(r.format, kFormatSkillSpecification);
  const SkillRecord inst = [&] {
    SkillRecord x = r;
    x.specification = ApplyParameters(r, {{"z_search_speed", "-20", 1}, {"contact_threshold", "4", 2}}, "s", "f");
    return x;
  }();
  const SkillParseResult p = ParseSkillSpecString(inst.specification, "instance");
  ASSERT_TRUE(p.spec) << (p.diagnostics.empty() ? "" : p.diagnostics[0].message);
  for (const SkillParameter& q : r.parameters) {
    if (q.at.empty()) continue;
    const std::vector<std::string> got = ParameterTextAt(inst, q, "i", 0);
    const std::string want = q.name == "z_search_speed" ? "-20" : q.name == "contact_threshold" ? "4" : "";
    for (const std::string& t : got) {
      if (!want.empty()) EXPECT_EQ(t, want) << q.name;
      else EXPECT_EQ(ParameterTextAt(r, q, "r", 0)[0], t) << q.name;
    }
  }
  // every stock record: its parameters have places (or say they are bound), holding their defaults
  for (const SkillRecord& rec : lib.List()) {
    for (const SkillParameter& q : rec.parameters) {
      if (q.at.empty()) {
        EXPECT_NE(q.description.find("frame binding"), std::string::npos) << rec.name << "/" << q.name;
        continue;
      }
      EXPECT_FALSE(ParameterTextAt(rec, q, "lib", 0).empty()) << rec.name << "/" << q.name;
    }
  }
}

}  // namespace
}  // namespace fc
