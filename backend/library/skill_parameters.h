#pragma once
// A skill record's typed parameters set into its specification (thesis 6.2-6.4: the
// generic skill from the library, instantiated with this task's values).
//
// Each parameter names its places in the specification (SkillParameter::at): paths from the
// root element, one per place, space-separated. A step is an element name, optionally with a
// key in brackets that picks among siblings of that name by their id, name or dir attribute
// ("state[down]", "Action[z-search]", "velocity[z]") or by position ("Constraint[2]", from
// 1); the last step is "@attribute" for an attribute, else the element's text is the value:
//   state[down]/velocity[z]/@value                  a forcecell <skill>
//   Action[z-search]/Direction/searchVelocity       a thesis SkillSpecification
// A parameter without places is set by the project's bindings (a frame) and cannot be set by
// value. A record is consistent when every place exists and holds the parameter's default.

#include <string>
#include <utility>
#include <vector>

#include "backend/library/skill_record.h"

namespace fc {

// A value for one parameter, and where it was given (for errors).
struct ParameterValue {
  std::string name;
  std::string value;   // text of a value of the parameter's type ("0 0 1" for a vector3)
  int line = 0;        // line of `file` it came from (0: none)
};

// Checks that every parameter's places exist in r.specification and hold its default.
// InputError naming `file`, `line` and the parameter's field.
void CheckParameterPlaces(const SkillRecord& r, const std::string& file, int line);

// The text at each place of `p` in r.specification, in the order of p.at. InputError when a
// place is missing or ambiguous.
std::vector<std::string> ParameterTextAt(const SkillRecord& r, const SkillParameter& p,
                                         const std::string& file, int line);

// r.specification with `values` written at their parameters' places; the text is unchanged
// when `values` is empty. Unknown names, values of the wrong type or out of range, a value for
// a parameter without places, and a parameter given twice are InputErrors naming `file`, the
// value's line and `field` + "/param[<name>]".
std::string ApplyParameters(const SkillRecord& r, const std::vector<ParameterValue>& values,
                            const std::string& file, const std::string& field);

}  // namespace fc
