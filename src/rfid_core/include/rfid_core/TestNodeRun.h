// For node tests of every package: runs a node binary to its end (against the test's master, which
// ROS_MASTER_URI passes on) and returns its exit code and output, stderr included.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace rfid_core_test {

struct NodeRun {
  int exit_code = -1;
  std::string output;
};

inline NodeRun runNode(const std::string& binary, const std::string& args) {
  NodeRun r;
  const std::string command = binary + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) r.output += buffer;
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace rfid_core_test
