#include "backend/library/skill_record.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "backend/library/sha256.h"
#include "backend/library/skill_parameters.h"
#include "backend/skills/skill_spec.h"
#include "backend/skills/state_machine.h"
#include "station/errors.h"

namespace fc {
namespace {

constexpr const char* kGrippers[] = {"none", "parallel", "vacuum"};
constexpr const char* kSensing[] = {"any", "ft_table", "ft_wrist", "estimated"};

template <size_t N>
bool OneOf(const std::string& s, const char* const (&words)[N]) {
  return std::any_of(std::begin(words), std::end(words), [&](const char* w) { return s == w; });
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

bool IsIdentifier(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-' || c == '.';
  });
}

bool ParseDouble(const std::string& s, double* v) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, *v);
  return ec == std::errc() && p == e && std::isfinite(*v);
}

void Field(std::string* out, const char* key, const std::string& value) {
  *out += key;
  *out += ':';
  *out += std::to_string(value.size());
  *out += ':';
  *out += value;
  *out += '\n';
}

std::string OptText(const std::optional<double>& v) { return v ? FormatDouble(*v) : ""; }

}  // namespace

std::string CheckParameterValue(const SkillParameter& p, const std::string& value,
                                std::vector<double>* numbers) {
  std::vector<double> values;
  switch (p.type) {
    case SkillParameter::Type::kString: break;
    case SkillParameter::Type::kBool:
      if (value != "true" && value != "false") return "a bool is true or false (got \"" + value + "\")";
      break;
    case SkillParameter::Type::kDouble:
    case SkillParameter::Type::kInt: {
      double v = 0;
      if (!ParseDouble(value, &v)) return "not a number: \"" + value + "\"";
      if (p.type == SkillParameter::Type::kInt && v != std::floor(v)) return "not an integer: \"" + value + "\"";
      values.push_back(v);
      break;
    }
    case SkillParameter::Type::kVector3: {
      const std::vector<std::string> w = SplitWords(value);
      if (w.size() != 3) return "a vector3 is three numbers (got \"" + value + "\")";
      for (const std::string& s : w) {
        double v = 0;
        if (!ParseDouble(s, &v)) return "not a number: \"" + s + "\"";
        values.push_back(v);
      }
      break;
    }
  }
  for (double v : values) {
    if (p.min && v < *p.min) return FormatDouble(v) + " is below min " + FormatDouble(*p.min);
    if (p.max && v > *p.max) return FormatDouble(v) + " is above max " + FormatDouble(*p.max);
  }
  if (numbers != nullptr) *numbers = values;
  return "";
}

const char* ToString(SkillParameter::Type t) {
  switch (t) {
    case SkillParameter::Type::kDouble: return "double";
    case SkillParameter::Type::kInt: return "int";
    case SkillParameter::Type::kString: return "string";
    case SkillParameter::Type::kBool: return "bool";
    case SkillParameter::Type::kVector3: return "vector3";
  }
  return "double";
}

bool ParseParameterType(const std::string& s, SkillParameter::Type* t) {
  for (auto k : {SkillParameter::Type::kDouble, SkillParameter::Type::kInt,
                 SkillParameter::Type::kString, SkillParameter::Type::kBool,
                 SkillParameter::Type::kVector3})
    if (s == ToString(k)) {
      *t = k;
      return true;
    }
  return false;
}

std::string FormatDouble(double v) {
  if (v == 0.0) return "0";  // also -0
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  FC_DEMAND(ec == std::errc());
  return std::string(buf, p);
}

std::string JoinWords(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) {
    if (!s.empty()) s += ' ';
    s += w;
  }
  return s;
}

std::vector<std::string> SplitWords(const std::string& s) {
  // without a stream per call (the hot part of reading many library rows): the words
  // std::isspace separates in the "C" locale
  constexpr const char* kSpace = " \t\n\v\f\r";
  std::vector<std::string> out;
  for (size_t b = s.find_first_not_of(kSpace); b != std::string::npos;) {
    const size_t e = s.find_first_of(kSpace, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    b = e == std::string::npos ? e : s.find_first_not_of(kSpace, e);
  }
  return out;
}

std::string CanonicalContent(const SkillRecord& r) {
  std::string c = "forcecell-skill-record-1\n";
  Field(&c, "name", r.name);
  Field(&c, "description", r.description);
  const DeviceRequirements& q = r.requirements;
  Field(&c, "robots", JoinWords(q.robot_kinds));
  Field(&c, "arms", std::to_string(q.arms));
  Field(&c, "grippers", JoinWords(q.grippers));
  Field(&c, "force_sensing", JoinWords(q.force_sensing));
  Field(&c, "fixture", q.fixture ? "true" : "false");
  // fields added later enter only when set, so records without them keep their hashes
  if (!r.matings.empty()) Field(&c, "matings", JoinWords(r.matings));
  for (const SkillParameter& p : r.parameters) {
    Field(&c, "parameter", p.name);
    Field(&c, "type", ToString(p.type));
    Field(&c, "unit", p.unit);
    Field(&c, "default", p.default_value);
    Field(&c, "min", OptText(p.min));
    Field(&c, "max", OptText(p.max));
    Field(&c, "visibility", p.expert ? "expert" : "basic");
    Field(&c, "parameter_description", p.description);
    if (!p.at.empty()) Field(&c, "at", p.at);
  }
  Field(&c, "format", r.format);
  Field(&c, "specification", r.specification);
  return c;
}

std::string ContentHash(const SkillRecord& r) { return Sha256Hex(CanonicalContent(r)); }

std::string DetectSpecificationFormat(const std::string& text) {
  // The root element is the first tag that is not a declaration, comment or doctype.
  size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = text.find("-->", i);
      if (i == std::string::npos) return "";
      continue;
    }
    if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      ++i;
      continue;
    }
    if (text.compare(i, 19, "<SkillSpecification") == 0) return kFormatSkillSpecification;
    if (text.compare(i, 6, "<skill") == 0 &&
        (i + 6 < text.size() && (text[i + 6] == ' ' || text[i + 6] == '>' ||
                                 text[i + 6] == '\n' || text[i + 6] == '\t')))
      return kFormatForcecellSkill;
    return "";
  }
  return "";
}

void ValidateSpecification(const std::string& format, const std::string& text,
                           const std::string& file_label) {
  if (format == kFormatForcecellSkill) {
    ParseStateMachineSkill(text, file_label);  // throws InputError
    return;
  }
  if (format == kFormatSkillSpecification) {
    const SkillParseResult r = ParseSkillSpecString(text, file_label);
    if (!r.diagnostics.empty()) {
      const SkillDiagnostic& d = r.diagnostics.front();
      std::string msg = d.message;
      if (r.diagnostics.size() > 1)
        msg += " (and " + std::to_string(r.diagnostics.size() - 1) + " more problem(s))";
      throw InputError(d.file, d.line, d.field, msg);
    }
    return;
  }
  throw InputError(file_label, 0, "format",
                   "unknown specification format \"" + format + "\" (expected " +
                       kFormatSkillSpecification + " or " + kFormatForcecellSkill + ")");
}

void ValidateRecord(const SkillRecord& r, const std::string& file, int line, int spec_line) {
  const std::string where = "skill \"" + r.name + "\"";
  FC_THROW_UNLESS(IsIdentifier(r.name), file, line, "name",
                  "a skill name is letters, digits, '_', '-' or '.' (got \"" + r.name + "\")");
  FC_THROW_UNLESS(r.version >= 0, file, line, where + ": version", "must be >= 1");
  const DeviceRequirements& q = r.requirements;
  FC_THROW_UNLESS(q.arms == 1 || q.arms == 2, file, line, where + ": requires/@arms",
                  "must be 1 or 2 (got " + std::to_string(q.arms) + ")");
  for (const std::string& k : q.robot_kinds)
    FC_THROW_UNLESS(IsIdentifier(k), file, line, where + ": requires/@robots",
                    "bad robot kind \"" + k + "\"");
  for (const std::string& g : q.grippers)
    FC_THROW_UNLESS(OneOf(g, kGrippers), file, line, where + ": requires/@grippers",
                    "unknown gripper \"" + g + "\" (none, parallel, vacuum)");
  FC_THROW_UNLESS(!q.force_sensing.empty(), file, line, where + ": requires/@force_sensing",
                  "name the force sensing (any, ft_table, ft_wrist, estimated)");
  for (const std::string& s : q.force_sensing)
    FC_THROW_UNLESS(OneOf(s, kSensing), file, line, where + ": requires/@force_sensing",
                    "unknown force sensing \"" + s + "\" (any, ft_table, ft_wrist, estimated)");
  for (const std::string& m : r.matings)
    FC_THROW_UNLESS(IsIdentifier(m), file, line, where + ": @matings", "bad mating kind \"" + m + "\"");
  std::vector<std::string> seen;
  for (const SkillParameter& p : r.parameters) {
    const std::string f = where + ": parameter \"" + p.name + "\"";
    FC_THROW_UNLESS(IsIdentifier(p.name), file, line, f, "bad parameter name");
    FC_THROW_UNLESS(!Contains(seen, p.name), file, line, f, "duplicated parameter");
    seen.push_back(p.name);
    if (p.min && p.max)
      FC_THROW_UNLESS(*p.min <= *p.max, file, line, f + ": min", "min > max");
    const std::string why = CheckParameterValue(p, p.default_value);
    FC_THROW_UNLESS(why.empty(), file, line, f + ": default", why);
  }
  const std::string detected = DetectSpecificationFormat(r.specification);
  FC_THROW_UNLESS(!detected.empty(), file, line, where + ": specification",
                  "neither a <SkillSpecification> nor a <skill> document");
  FC_THROW_UNLESS(detected == r.format, file, line, where + ": specification/@format",
                  "says \"" + r.format + "\" but the text is " + detected);
  // every parameter's places exist in the specification and hold its default there
  CheckParameterPlaces(r, file, line);
  if (spec_line <= 0) {
    ValidateSpecification(r.format, r.specification, file + " (" + where + " specification)");
    return;
  }
  const std::string label = "specification of " + r.name;
  try {
    ValidateSpecification(r.format, r.specification, label);
  } catch (const InputError& e) {
    const std::string prefix = InputError::Format(e.file(), e.line(), e.field(), "");
    const std::string message = std::string(e.what()).substr(prefix.size());
    throw InputError(file, e.line() > 0 ? spec_line + e.line() - 1 : spec_line,
                     where + ": specification" + (e.field().empty() ? "" : ": " + e.field()),
                     message);
  }
}

std::vector<std::string> UnmetRequirements(const StationCapabilities& st,
                                           const DeviceRequirements& q) {
  std::vector<std::string> why;
  if (!q.robot_kinds.empty() &&
      std::none_of(q.robot_kinds.begin(), q.robot_kinds.end(),
                   [&](const std::string& k) { return Contains(st.robot_kinds, k); }))
    why.push_back("needs robot " + JoinWords(q.robot_kinds) + " (station has " +
                  (st.robot_kinds.empty() ? "none" : JoinWords(st.robot_kinds)) + ")");
  if (st.arms < q.arms)
    why.push_back("needs " + std::to_string(q.arms) + " arms on one robot (station has " +
                  std::to_string(st.arms) + ")");
  const bool any_gripper = q.grippers.empty() || Contains(q.grippers, "none");
  if (!any_gripper &&
      std::none_of(q.grippers.begin(), q.grippers.end(),
                   [&](const std::string& g) { return Contains(st.grippers, g); }))
    why.push_back("needs a " + JoinWords(q.grippers) + " gripper");
  const bool any_sensing = Contains(q.force_sensing, "any");
  if (any_sensing ? st.force_sensing.empty()
                  : std::none_of(q.force_sensing.begin(), q.force_sensing.end(),
                                 [&](const std::string& s) { return Contains(st.force_sensing, s); }))
    why.push_back("needs force sensing " + JoinWords(q.force_sensing) + " (station has " +
                  (st.force_sensing.empty() ? "none" : JoinWords(st.force_sensing)) + ")");
  if (q.fixture && !st.fixture) why.push_back("needs a fixture");
  return why;
}

bool CanRun(const StationCapabilities& station, const DeviceRequirements& req) {
  return UnmetRequirements(station, req).empty();
}

}  // namespace fc
