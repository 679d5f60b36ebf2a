// Position and heading errors of an estimated trajectory against the truth (no alignment), as text or
// JSON, the error series over time and the empirical CDFs as CSV.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "rfid_floor_localizer/PoseEvaluation.h"
#include "rfid_core/CommandLine.h"

using namespace rfid_floor_localizer;

namespace {

void printSummary(const char* name, const rfid_sensor_model::ErrorStatistics& s, double scale, bool json,
                  bool last) {
  const auto m = s.summary();
  if (json) {
    std::printf("  \"%s\": {\"count\": %zu, \"mean\": %.6f, \"std\": %.6f, \"rmse\": %.6f, \"median\": %.6f, "
                "\"p90\": %.6f, \"p95\": %.6f, \"max\": %.6f}%s\n",
                name, m.count, m.mean * scale, m.std * scale, m.rmse * scale, m.median * scale, m.p90 * scale,
                m.p95 * scale, m.max * scale, last ? "" : ",");
  } else {
    std::printf("%-12s n=%zu mean=%.4f std=%.4f rmse=%.4f median=%.4f p90=%.4f p95=%.4f max=%.4f\n", name,
                m.count, m.mean * scale, m.std * scale, m.rmse * scale, m.median * scale, m.p90 * scale,
                m.p95 * scale, m.max * scale);
  }
}

}  // namespace

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("evaluate_poses",
                                    "position and heading errors of an estimate against the truth (no alignment)");
  cl.option("estimate", "estimated trajectory (TUM)", "", true);
  cl.option("truth", "true trajectory (TUM, e.g. <bag>.truth.tum)", "", true);
  cl.flag("json", "print JSON instead of text");
  cl.option("cdf", "write the empirical CDFs: columns quantity (position_m | heading_deg), error, fraction");
  cl.option("series", "write the errors over time: columns t, position_m, heading_deg");
  cl.option("skip", "ignore the first <seconds> of the estimate", "0");
  std::string estimate_path, truth_path, cdf_path, series_path;
  bool json = false;
  double skip = 0.0;
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    estimate_path = cl.get("estimate");
    truth_path = cl.get("truth");
    json = cl.given("json");
    cdf_path = cl.get("cdf");
    series_path = cl.get("series");
    skip = cl.getDouble("skip", 0.0, 1e9);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n" << cl.help();
    return 2;
  }
  try {
    auto estimate = rfid_core::readTum(estimate_path);
    const auto truth = rfid_core::readTum(truth_path);
    if (!estimate.empty() && skip > 0.0) {
      const double t0 = estimate.front().stamp + skip;
      std::vector<rfid_core::StampedPose> kept;
      for (const auto& p : estimate) {
        if (p.stamp >= t0) kept.push_back(p);
      }
      estimate.swap(kept);
    }
    const PoseEvaluation ev = evaluatePoses(estimate, truth);
    if (ev.samples.empty()) throw std::runtime_error("no estimated pose lies within the truth's time span");
    const double deg = 180.0 / M_PI;
    const double duration = ev.samples.back().stamp - ev.samples.front().stamp;
    if (json) {
      std::printf("{\n  \"estimate\": \"%s\",\n  \"truth\": \"%s\",\n  \"count\": %zu,\n  \"outside_truth\": %zu,\n"
                  "  \"duration_s\": %.3f,\n",
                  estimate_path.c_str(), truth_path.c_str(), ev.samples.size(), ev.outside_truth, duration);
      printSummary("position_m", ev.position, 1.0, true, false);
      printSummary("heading_deg", ev.heading, deg, true, true);
      std::printf("}\n");
    } else {
      std::printf("%s vs %s: %zu poses over %.1f s (%zu outside the truth)\n", estimate_path.c_str(),
                  truth_path.c_str(), ev.samples.size(), duration, ev.outside_truth);
      printSummary("position_m", ev.position, 1.0, false, false);
      printSummary("heading_deg", ev.heading, deg, false, true);
    }
    if (!cdf_path.empty()) {
      std::ofstream out(cdf_path);
      if (!out) throw std::runtime_error(cdf_path + ": cannot write");
      out << "quantity,error,fraction\n";
      for (const auto& [v, f] : ev.position.cdfCurve()) out << "position_m," << v << "," << f << "\n";
      for (const auto& [v, f] : ev.heading.cdfCurve()) out << "heading_deg," << v * deg << "," << f << "\n";
    }
    if (!series_path.empty()) {
      std::ofstream out(series_path);
      if (!out) throw std::runtime_error(series_path + ": cannot write");
      out << "t,position_m,heading_deg\n";
      out.precision(10);
      for (const auto& s : ev.samples) out << s.stamp << "," << s.position << "," << s.heading * deg << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "evaluate_poses: " << e.what() << "\n";
    return 1;
  }
}
