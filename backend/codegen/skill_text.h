#pragma once
// Readable text of a skill state's constraints, shared by the generated files.

#include <array>
#include <string>

#include "backend/skills/state_machine.h"

namespace fc::codegen {

extern const char* const kOutputNames[6];  // x y z rx ry rz

// "velocity -20 mm/s", "force 3 N (M 10 kg, D 200 N s/m)", "position 0 deg", "hold".
std::string DescribeOutput(const OutputSpec& o, int output);
// "z: velocity -20 mm/s; x: force 3 N (...); y rx ry rz: hold"
std::string DescribeOutputs(const std::array<OutputSpec, 6>& outputs);
const char* ToString(OutputSpec::Kind k);

}  // namespace fc::codegen
