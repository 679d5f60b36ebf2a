// Where the shipped worlds and scenarios are: a world or scenario argument is either a file path or a
// name that resolves to <package>/worlds/<name>.yaml or <package>/scenarios/<name>.yaml. The package's
// source directory is configured by CMake; RFID_SIM_READER_DATA overrides it.
#pragma once

#include <string>

namespace rfid_sim_reader {

std::string packageDataDirectory();
// Throws rfid_core::ConfigError listing where it looked.
std::string resolveWorld(const std::string& name_or_path);
std::string resolveScenario(const std::string& name_or_path);

}  // namespace rfid_sim_reader
