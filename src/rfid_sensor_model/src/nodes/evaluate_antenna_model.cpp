// evaluate_antenna_model: scores an antenna model on a bag it was not learned from (mean log-likelihood of
// detections and non-detections, Brier score). See AntennaModelScore.h.
#include <cstdio>
#include <iostream>

#include "rfid_sensor_model/AntennaModelFile.h"
#include "rfid_sensor_model/AntennaModelScore.h"
#include "rfid_core/CommandLine.h"
#include "rfid_sensor_model/ros/BagLearning.h"

using namespace rfid_sensor_model;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("evaluate_antenna_model",
                 "Mean log-likelihood per observation and Brier score of an antenna model on held-out bags.");
  cl.option("model", "antenna model file", "", true);
  cl.option("bag", "test bag(s), comma-separated", "", true);
  cl.option("world", "world file with the reference tags", "", true);
  cl.option("pose-topic", "as for learn_antenna_model (default: tf)", "");
  cl.option("antennas", "comma-separated antenna frames (default: all)", "");
  cl.option("exclude", "comma-separated EPCs to leave out", "");
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    const AntennaModel model = loadAntennaModel(cl.get("model"));
    AntennaModelScore score(model);
    AntennaBagLearningOptions o;
    o.world = cl.get("world");
    o.pose_topic = cl.get("pose-topic");
    o.antennas = cl.getList("antennas");
    o.exclude = cl.getList("exclude");
    for (const auto& bag : cl.getList("bag")) {
      o.bag = bag;
      forEachAntennaObservation(o, [&](const AntennaObservation& a) {
        if (!a.extra_rss_sample) score.add(a.tag_in_antenna, a.detected, a.rssi);
      });
    }
    std::printf("evaluate_antenna_model: %s: %lld observations (%lld detections, %lld outside the grid): "
                "mean log-lik detection/miss %.4f, mean log-lik of detections with RSS %.4f, Brier %.4f\n",
                cl.get("model").c_str(), score.observations(), score.detections(), score.outsideGrid(),
                score.meanDetectionLogLikelihood(), score.meanCombinedLogLikelihoodOfDetections(), score.brierScore());
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "evaluate_antenna_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
