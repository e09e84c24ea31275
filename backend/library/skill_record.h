#pragma once
// A skill record of the skill library (DESIGN.md "Skill library"): the specification text of
// a skill file with what it needs from a station, its typed parameters and its provenance.
//
// Versions are kept: adding a name again with different content makes version N+1, and a
// project pins a version. The content hash is SHA-256 over the canonical content (every
// field but version and provenance), so the same skill hashes the same in any library.

#include <optional>
#include <string>
#include <vector>

namespace fc {

// Format tags of the specification text (projects/FORMAT.md "Skill files").
inline constexpr const char* kFormatSkillSpecification = "skill_specification";  // thesis 6.4
inline constexpr const char* kFormatForcecellSkill = "forcecell_skill";          // <skill>

// What a skill needs from a station. Lists are alternatives: the skill runs when the station
// has one of them; an empty robot list means any robot.
struct DeviceRequirements {
  std::vector<std::string> robot_kinds;     // "yumi", "irb140", "irb120"; empty: any
  int arms = 1;                             // arms on one robot the skill drives: 1 or 2
  std::vector<std::string> grippers;        // "parallel", "vacuum"; {"none"} or empty: none needed
  std::vector<std::string> force_sensing;   // "ft_table", "ft_wrist", "estimated"; {"any"}: any
  bool fixture = false;                     // needs a fixture in the station

  bool operator==(const DeviceRequirements&) const = default;
};

struct SkillParameter {
  enum class Type { kDouble, kInt, kString, kBool, kVector3 };
  std::string name;
  Type type = Type::kDouble;
  std::string unit;                         // as written in the specification ("mm/s", "N")
  std::string default_value;                // text of a value of `type` ("0 0 1" for vector3)
  std::optional<double> min, max;           // range of numbers (each component of vector3)
  bool expert = false;                      // visibility: basic (false) or expert
  std::string description;
  // Where the value goes in the specification (skill_parameters.h): paths like
  // "state[down]/velocity[z]/@value" or "Action[z-search]/Direction/searchVelocity",
  // space-separated when one value goes to several places. Empty: the parameter is set by the
  // project's bindings (a frame) and cannot be set by value.
  std::string at;

  bool operator==(const SkillParameter&) const = default;
};
const char* ToString(SkillParameter::Type t);
// "" when `value` is a value of p's type within its range, else why not; its numbers (one,
// three for a vector3, none for a string or bool) into `numbers` when given.
std::string CheckParameterValue(const SkillParameter& p, const std::string& value,
                                std::vector<double>* numbers = nullptr);
// false when `s` names no type.
bool ParseParameterType(const std::string& s, SkillParameter::Type* t);

struct Provenance {
  std::string author;
  std::string created;                      // ISO 8601 UTC, "2015-06-01T12:00:00Z"
  int runs = 0;
  int successes = 0;
  double mean_cycle_time_s = 0.0;           // over the successful runs [s]
  std::string last_run;                     // ISO 8601 UTC, "" before the first run

  bool operator==(const Provenance&) const = default;
};

struct SkillRecord {
  int64_t id = 0;                           // row id in its library (0: not stored)
  std::string name;
  int version = 0;                          // 1, 2, ...; 0: not stored yet
  std::string description;
  DeviceRequirements requirements;
  // The kinds of mating the skill makes (the assembly planner chooses a skill for an
  // operation's mating= by them): words such as fixture_corner, snap_fit, peg_in_hole, screw,
  // place, shield_can. Empty: not an assembly skill (a building block, a check).
  std::vector<std::string> matings;
  std::vector<SkillParameter> parameters;
  std::string format;                       // kFormatSkillSpecification | kFormatForcecellSkill
  std::string specification;                // the skill file's text
  std::string content_hash;                 // Sha256Hex(CanonicalContent(*this))
  Provenance provenance;

  double success_rate() const {
    return provenance.runs ? double(provenance.successes) / provenance.runs : 0.0;
  }
};

// Everything the hash covers, in a fixed order with length-prefixed fields.
std::string CanonicalContent(const SkillRecord& r);
std::string ContentHash(const SkillRecord& r);

// The format tag of a specification text by its root element; "" when it is neither.
std::string DetectSpecificationFormat(const std::string& text);

// Checks the record's fields (names, types, defaults within range, known requirement words)
// and parses its specification with the project's own skill loaders. Throws InputError
// naming `file_label` and the field. spec_line > 0: the line of `file_label` where the
// specification text starts, so a problem inside it names the line of the file.
void ValidateRecord(const SkillRecord& r, const std::string& file_label, int line = 0,
                    int spec_line = 0);
// Parses the specification with LoadSkillFile's parsers; InputError on the first problem.
void ValidateSpecification(const std::string& format, const std::string& text,
                           const std::string& file_label);

// What a station offers (derived from a station file by station_capabilities.h).
struct StationCapabilities {
  std::vector<std::string> robot_kinds;
  int arms = 0;                             // most arms on one robot
  std::vector<std::string> grippers;        // kinds of grippers present
  std::vector<std::string> force_sensing;   // "ft_table", "ft_wrist", "estimated"
  bool fixture = false;
};

bool CanRun(const StationCapabilities& station, const DeviceRequirements& req);
// Why not, one phrase per unmet requirement ("needs 2 arms (station has 1)").
std::vector<std::string> UnmetRequirements(const StationCapabilities& station,
                                           const DeviceRequirements& req);

// Space-separated word lists as stored in the database and the bundle.
std::string JoinWords(const std::vector<std::string>& words);
std::vector<std::string> SplitWords(const std::string& s);

// Shortest text that reads back to the same double ("0.1", "-30", "1e-05").
std::string FormatDouble(double v);

}  // namespace fc
