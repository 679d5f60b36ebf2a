// evaluate_fingerprint_model: mean log p(Z = EQU | d) of a fingerprint model over all pairs of held-out
// fingerprints (and over the pairs with EQU >= e_min, the ones the trajectory filter uses), to compare
// models (e.g. bandwidths) on data they were not learned from.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "rfid_core/CommandLine.h"
#include "rfid_sensor_model/FingerprintModelFile.h"
#include "rfid_sensor_model/ros/BagLearning.h"

using namespace rfid_sensor_model;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("evaluate_fingerprint_model", "Mean log-likelihood of held-out fingerprint pairs under a model.");
  cl.option("model", "fingerprint model file", "", true);
  cl.option("bag", "test bag(s) with /rfid/inventory and true poses, comma-separated", "", true);
  cl.option("pose-topic", "nav_msgs/Odometry topic with the true pose", "/ground_truth/odom");
  cl.option("e-min", "also report pairs with at least this many equal keys", "5");
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    const FingerprintModel model = loadFingerprintModel(cl.get("model"));
    const int e_min = static_cast<int>(cl.getInt("e-min", 0, 100000));
    FingerprintModelLearner collected;
    IdDictionary tags, antennas;
    FingerprintBagLearningOptions o;
    o.pose_topic = cl.get("pose-topic");
    for (const auto& bag : cl.getList("bag")) {
      o.bag = bag;
      learnFingerprintModelFromBag(o, collected, tags, antennas);
    }
    const auto& fs = collected.fingerprints();
    const auto& xs = collected.positions();
    double sum_all = 0.0, sum_min = 0.0;
    long long n_all = 0, n_min = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const int k = equ(fs[i], fs[j]);
        const double ll = std::log(model.likelihood(k, (xs[i] - xs[j]).norm()));
        sum_all += ll;
        ++n_all;
        if (k >= e_min) {
          sum_min += ll;
          ++n_min;
        }
      }
    }
    std::printf("evaluate_fingerprint_model: %s: %zu fingerprints, %lld pairs: mean log p(Z=k|d) %.4f; "
                "%lld pairs with k >= %d: %.4f\n",
                cl.get("model").c_str(), fs.size(), n_all, n_all ? sum_all / n_all : 0.0, n_min, e_min,
                n_min ? sum_min / n_min : 0.0);
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "evaluate_fingerprint_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
