// Scores an estimated trajectory against the ground truth the way Vorst & Zell do (Sect. VI): residual
// Cartesian error after a least-squares rigid alignment (mean, max) and the final deviation between the
// first and last estimated position (the loops end where they start).
#include <iostream>
#include <map>
#include <string>

#include "rfid_core/TumTrajectory.h"
#include "rfid_trajectory_pf/TrajectoryAlignment.h"

int main(int argc, char** argv) {
  const char* usage = "usage: evaluate_trajectory --estimate <traj.tum> --truth <truth.tum> [--json]\n";
  std::map<std::string, std::string> args;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      json = true;
    } else if ((a == "--estimate" || a == "--truth") && i + 1 < argc) {
      args[a] = argv[++i];
    } else {
      std::cerr << (a == "--help" ? "" : "evaluate_trajectory: bad argument '" + a + "'\n") << usage;
      return a == "--help" ? 0 : 2;
    }
  }
  if (args.size() != 2) {
    std::cerr << usage;
    return 2;
  }
  try {
    const auto estimate = rfid_core::readTum(args["--estimate"]);
    const auto truth = rfid_core::readTum(args["--truth"]);
    const auto r = rfid_trajectory_pf::TrajectoryAlignment::alignByStamp(estimate, truth);
    if (json) {
      std::cout << "{\"points\": " << r.points << ", \"mean_error\": " << r.mean_error
                << ", \"rms_error\": " << r.rms_error << ", \"max_error\": " << r.max_error
                << ", \"final_deviation\": " << r.final_deviation << ", \"rotation\": " << r.transform.rotation
                << ", \"translation\": [" << r.transform.translation.x() << ", " << r.transform.translation.y()
                << "]}\n";
    } else {
      std::cout << "poses matched:        " << r.points << "\n"
                << "residual error mean:  " << r.mean_error << " m\n"
                << "residual error rms:   " << r.rms_error << " m\n"
                << "residual error max:   " << r.max_error << " m\n"
                << "final deviation:      " << r.final_deviation << " m\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "evaluate_trajectory: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
