// The XML bundle: errors name file, line and field; a specification's own problems are
// reported at their line in the bundle; hashes are checked; "]]>" survives CDATA.

#include <gtest/gtest.h>

#include "backend/library/library_bundle.h"
#include "library_test_util.h"
#include "station/errors.h"

namespace fc {
namespace {

std::string Bundle(const std::string& skill_body, const std::string& spec) {
  return "<skill_library version=\"1\">\n"
         "  <skill name=\"probe\" version=\"1\">\n" +
         skill_body + "    <specification format=\"forcecell_skill\"><![CDATA[" + spec +
         "]]></specification>\n  </skill>\n</skill_library>\n";
}

const std::string kRequires = "    <requires arms=\"1\" force_sensing=\"any\"/>\n";

InputError ParseError(const std::string& xml) {
  try {
    ParseBundle(xml, "lib.xml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without error";
  return InputError("", 0, "", "");
}

TEST(LibraryBundle, ParsesAndWritesBack) {
  const std::string xml = Bundle(kRequires, testing::GuardedSpec("probe", -5));
  const std::vector<SkillRecord> r = ParseBundle(xml, "lib.xml");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].name, "probe");
  EXPECT_EQ(r[0].specification, testing::GuardedSpec("probe", -5));
  EXPECT_EQ(r[0].content_hash.size(), 64u);
  const std::string out = WriteBundle(r);
  EXPECT_EQ(WriteBundle(ParseBundle(out, "out.xml")), out);
  EXPECT_NE(out.find("hash=\"" + r[0].content_hash + "\""), std::string::npos);
}

TEST(LibraryBundle, ErrorsNameFileLineAndField) {
  InputError e = ParseError(Bundle("    <requires arms=\"3\" force_sensing=\"any\"/>\n",
                                   testing::GuardedSpec("probe", -5)));
  EXPECT_EQ(e.file(), "lib.xml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.field().find("requires/@arms"), std::string::npos) << e.what();

  e = ParseError(Bundle("    <requires arms=\"1\" force_sensing=\"any\" colour=\"red\"/>\n",
                        testing::GuardedSpec("probe", -5)));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "skill[probe]/requires/@colour");

  e = ParseError(Bundle(kRequires + "    <parameter name=\"speed\" type=\"float\" default=\"1\"/>\n",
                        testing::GuardedSpec("probe", -5)));
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.field(), "skill[probe]/parameter[speed]/@type");

  e = ParseError(Bundle(kRequires + "    <parameter name=\"speed\" type=\"double\" default=\"fast\"/>\n",
                        testing::GuardedSpec("probe", -5)));
  EXPECT_NE(std::string(e.what()).find("not a number: \"fast\""), std::string::npos) << e.what();

  e = ParseError("<skill_library version=\"1\">\n  <skill name=\"x\" version=\"1\">\n</skill_library>\n");
  EXPECT_EQ(e.file(), "lib.xml");
  EXPECT_GT(e.line(), 0);  // malformed XML: tinyxml2's line
}

TEST(LibraryBundle, SpecificationProblemsAtTheirBundleLine) {
  // The spec starts on line 4 of the bundle; its unknown element is on its own line 6.
  std::string spec = testing::GuardedSpec("probe", -5);
  spec.replace(spec.find("    <transition"), 0, "    <bogus/>\n");
  const std::string xml = Bundle(kRequires, spec);
  const InputError e = ParseError(xml);
  EXPECT_EQ(e.file(), "lib.xml");
  size_t bogus_line = 1;
  for (size_t i = 0; i < xml.find("<bogus/>"); ++i) bogus_line += xml[i] == '\n';
  EXPECT_EQ(e.line(), static_cast<int>(bogus_line)) << e.what();
  EXPECT_NE(e.field().find("specification"), std::string::npos) << e.what();
}

TEST(LibraryBundle, HashIsChecked) {
  std::string xml = WriteBundle(ParseBundle(Bundle(kRequires, testing::GuardedSpec("probe", -5)), "a"));
  xml.replace(xml.find("value=\"-5\""), 10, "value=\"-6\"");
  const InputError e = ParseError(xml);
  EXPECT_NE(e.field().find("@hash"), std::string::npos) << e.what();
}

TEST(LibraryBundle, CdataTerminatorInsideASpecificationSurvives) {
  std::string spec = testing::GuardedSpec("probe", -5);
  spec.replace(spec.find("<skill "), 0, "<!-- a ]]> inside -->\n");
  std::vector<SkillRecord> one = {testing::MakeRecord("probe")};
  one[0].version = 1;
  one[0].specification = spec;
  const std::string xml = WriteBundle(one);
  const std::vector<SkillRecord> back = ParseBundle(xml, "a.xml");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].specification, spec);
  EXPECT_EQ(WriteBundle(back), xml);
}

}  // namespace
}  // namespace fc
