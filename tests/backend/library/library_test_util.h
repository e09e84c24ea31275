#pragma once
// Shared helpers of the skill-library tests: a temporary folder and small records.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "backend/library/skill_record.h"

namespace fc::testing {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("fc-library-" + std::to_string(::getpid()) + "-" +
             (info ? std::string(info->test_suite_name()) + "." + info->name() : "x"));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A valid one-state forcecell skill whose search speed is `speed_mm_s`.
inline std::string GuardedSpec(const std::string& name, double speed_mm_s) {
  return R"(<?xml version="1.0"?>
<skill version="1" name=")" + name + R"(" force_limit="30">
  <frame id="f1" xyz="0.4 0 0.05" rpy_deg="0 0 0"/>
  <tool id="tcp" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <state id="search" frame="f1" tool="tcp" timeout="5">
    <velocity dir="z" value=")" + FormatDouble(speed_mm_s) + R"(" unit="mm/s"/>
    <transition to="done"><force dir="z" ge="3" unit="N"/></transition>
  </state>
</skill>
)";
}

inline SkillRecord MakeRecord(const std::string& name, double speed_mm_s = -10.0) {
  SkillRecord r;
  r.name = name;
  r.description = "search down until contact";
  r.requirements.force_sensing = {"any"};
  r.format = kFormatForcecellSkill;
  r.specification = GuardedSpec(name, speed_mm_s);
  SkillParameter p;
  p.name = "search_speed";
  p.unit = "mm/s";
  p.default_value = FormatDouble(speed_mm_s);
  p.min = -50;
  p.max = 0;
  r.parameters.push_back(p);
  r.provenance.author = "test";
  r.provenance.created = "2020-01-01T00:00:00Z";
  return r;
}

inline std::string DefaultBundle() { return std::string(FC_SOURCE_DIR) + "/resources/library/default.xml"; }

}  // namespace fc::testing
