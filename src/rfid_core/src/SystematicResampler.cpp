#include "rfid_core/SystematicResampler.h"

namespace rfid_core {

void SystematicResampler::resample(const std::vector<double>& weights, double offset, std::vector<int>& sources) {
  const int n = static_cast<int>(weights.size());
  sources.resize(n);
  if (n == 0) return;
  double cumulative = weights[0];
  int source = 0;
  for (int i = 0; i < n; ++i) {
    const double pointer = offset + static_cast<double>(i) / n;
    // Rounding may leave the total just below 1: the last particle takes what is left.
    while (pointer > cumulative && source < n - 1) cumulative += weights[++source];
    sources[i] = source;
  }
}

}  // namespace rfid_core
