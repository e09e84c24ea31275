#pragma once
// What a station offers to skills (skill_record.h StationCapabilities), derived from its
// document: robot kinds (the URDF's robot name), the most arms on one robot, the grippers the
// robots' URDFs declare (forcecell's grippers are all parallel-finger), table and wrist F/T
// sensors, and whether there is a fixture.
//
// Force estimation from joint torques (thesis ch. 8) is not derived: the simulated cell
// does not estimate forces yet, so "estimated" is only there when a caller adds it.

#include <string>

#include "backend/library/skill_record.h"
#include "station/station.h"

namespace fc {

// Loads each robot's URDF to count arms and grippers.
StationCapabilities DeriveCapabilities(const StationSpec& station);
StationCapabilities LoadStationCapabilities(const std::string& station_xml_path);

std::string Describe(const StationCapabilities& c);  // "yumi, 2 arms, parallel, ft_table, fixture"

}  // namespace fc
