#pragma once
// A skill state machine as W3C SCXML (https://www.w3.org/TR/scxml/), the executable
// coordination view of thesis 6.4 (JGrafchart there). Loads and runs in QtScxml.
//
// The ECMAScript data model carries the constraints; the machine runs on one event:
//   sample   sent by the external controller's monitor every 4 ms with _event.data =
//            { t_state [s] since the state was entered, f_norm [N] |F| of the skill's sensor,
//              F_<dir> [N|Nm] force along output dir (x y z rx ry rz) in f1,
//              y_<dir> [m|rad] output dir of f2 in f1, travel_<dir> since the state started,
//              converged_<estimator> (bool), gripper_arm / gripper_arm2 (-1 moving, 0 settled
//              empty, 1 holding) }; two-arm skills name the chain: F_<chain>_<dir>, ...
// Each skill state is one <state> (its id: the state's name with characters an XML ID does
// not allow replaced by '_'; constraints.state keeps the name): <onentry> assigns `constraints` (frame, tool, one entry
// per controlled output, SI) and logs them; its transitions, tried in document order as the
// StateMonitor tries them, are: the force limit (to fail), the skill's transitions (cond =
// "/* Condition::Describe() */ expression"), the state's timeout (to fail). Force conditions
// are armed `arm_delay` after the state starts (in the expression); the monitor's debounce
// (`debounce_samples` consecutive samples) is the sender's part. <final id="done"/> and
// <final id="fail"/> hand back to the native controller.

#include <string>

#include "backend/skills/state_machine.h"

namespace fc::codegen {

// `name`: the skill instance's name (the file name); sm.name when empty.
std::string WriteScxml(const StateMachine& sm, const std::string& name = "");

// The ECMAScript expression of a condition over a `sample` event (public for tests).
std::string ScxmlCondition(const Condition& c);

}  // namespace fc::codegen
