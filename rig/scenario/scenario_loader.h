// Loading a scenario file (YAML) into a Scenario. Every key is checked: unknown keys,
// missing required keys, wrong types and values out of range are ScenarioErrors naming the
// file, the line and the key path. fixtures/scenarios/README.md documents the format.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

#include "rig/scenario/scenario.h"
#include "rig/scenario/scenario_error.h"

namespace rig::scenario {

// Reads and checks a scenario file. A world given by file name is read relative to the
// scenario's own directory. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file);

// The same for text already in memory; file_name is what messages call it, and base_dir
// is where a world given by file name is looked for.
Scenario parse_scenario(std::string_view yaml, const std::string& file_name,
                        const std::filesystem::path& base_dir);

// A world file alone (fixtures/worlds), for the tools that need a world but no mission
// (`benchrig hokuyo --world`). The same reader and the same errors as a scenario's world:
// file, line and key. The start's clearance is not checked (that is the vehicle's, and a
// scenario checks it once its own start is known). Throws ScenarioError.
struct WorldFile {
  rig::world::World world;
  WorldSource source;
};
WorldFile load_world_file(const std::filesystem::path& file);

// The bit rates a wire accepts (bits/s).
const std::vector<uint32_t>& laser_bit_rates();   // SCIP 2.0's SS set
const std::vector<uint32_t>& serial_bit_rates();  // vehicle and telemetry UARTs

}  // namespace rig::scenario
