#pragma once
// The XML bundle of a skill library: readable by people and stable for diffs. Skills sorted
// by name, then version; attributes in a fixed order; numbers in their shortest exact form;
// specifications verbatim in CDATA.
//
// <skill_library version="1">
//   <skill name="snapfit" version="1" hash="<sha-256>">
//     <description>..</description>
//     <requires robots="yumi irb140" arms="1" grippers="parallel" force_sensing="ft_table ft_wrist" fixture="true"/>
//     <parameter name="contact_threshold" type="double" unit="N" default="3" min="0.5" max="20"
//                visibility="basic" description=".."/>
//     <specification format="forcecell_skill"><![CDATA[<?xml ...]]></specification>
//     <provenance author=".." created="2015-06-01T12:00:00Z" runs="0" successes="0"
//                 mean_cycle_time_s="0" last_run=""/>
//   </skill>
// </skill_library>
//
// `hash` is optional on reading; when present it must match the content. Every problem is an
// InputError naming file:line:field.

#include <string>
#include <vector>

#include "backend/library/skill_record.h"

namespace fc {

inline constexpr int kBundleFormatVersion = 1;

std::string WriteBundle(std::vector<SkillRecord> records);
// Parses and validates each record (ValidateRecord, so every specification is parsed with
// the project's loaders). Lines of the records are those of their <skill> elements.
std::vector<SkillRecord> ParseBundle(const std::string& xml, const std::string& file_label);
std::vector<SkillRecord> LoadBundle(const std::string& path);

}  // namespace fc
