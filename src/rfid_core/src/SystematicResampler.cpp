#include "rfid_core/SystematicResampler.h"

#include <algorithm>

namespace rfid_core {

void SystematicResampler::resample(const std::vector<double>& weights, double offset, std::vector<int>& sources) {
  resample(weights, offset, sources, static_cast<int>(weights.size()));
}

void SystematicResampler::resample(const std::vector<double>& weights, double offset, std::vector<int>& sources,
                                   int count) {
  const int n = static_cast<int>(weights.size());
  sources.resize(n == 0 ? 0 : static_cast<std::size_t>(std::max(count, 0)));
  if (n == 0) return;
  double cumulative = weights[0];
  int source = 0;
  for (int i = 0; i < count; ++i) {
    const double pointer = offset + static_cast<double>(i) / count;
    // Rounding may leave the total just below 1: the last particle takes what is left.
    while (pointer > cumulative && source < n - 1) cumulative += weights[++source];
    sources[i] = source;
  }
}

}  // namespace rfid_core
