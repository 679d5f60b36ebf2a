// libFuzzer target: readTum on arbitrary bytes (see FuzzInputFile.h); a loaded
// trajectory must be in time order and interpolate to finite poses.
#include <cmath>
#include <cstdlib>

#include "rfid_core/FuzzInputFile.h"
#include "rfid_core/TumTrajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rfid_core;
  fuzzLoader(".tum", data, size, [](const std::string& path) {
               const std::vector<StampedPose> poses = readTum(path);
               for (std::size_t i = 1; i < poses.size(); ++i) {
                 if (poses[i].stamp < poses[i - 1].stamp) std::abort();
               }
               StampedPose p;
               const double t = 0.5 * (poses.front().stamp + poses.back().stamp);
               if (std::isfinite(t) && interpolatePose(poses, t, p) &&
                   (!p.position.allFinite() || !p.orientation.coeffs().allFinite())) {
                 std::abort();
               }
             });
  return 0;
}
