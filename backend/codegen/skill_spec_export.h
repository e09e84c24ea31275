#pragma once
// A bound state machine back in the thesis' SkillSpecification (thesis 6.4), when that is
// faithful: a one-arm sequence of guarded motions, one state per Action, each state one
// velocity-controlled search output plus force-controlled outputs (the Constraints), the rest
// held, and one transition: that output's force threshold (F >= t for t > 0, F <= t for
// t < 0) to the next state, the last one to done. Anything else the format cannot say
// (position, travel, time or compound conditions, failure or recovery transitions, gripper
// actions, learned speeds, limits, a moving frame, two arms) makes it unfaithful, and the
// reason is returned instead.

#include <optional>
#include <string>

#include "backend/skills/skill_spec.h"
#include "backend/skills/state_machine.h"

namespace fc::codegen {

struct SkillSpecExport {
  std::optional<SkillSpec> spec;   // set when the machine is a guarded-motion sequence
  std::string why_not;             // otherwise: the first thing the format cannot say
};

// Controllers are named "<dir>-controller" after the first output that uses them (as in the
// thesis listing); frames and tools keep the machine's ids with their bound poses.
SkillSpecExport ToSkillSpec(const StateMachine& sm);

}  // namespace fc::codegen
