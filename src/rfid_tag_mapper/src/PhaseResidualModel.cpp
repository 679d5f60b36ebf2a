#include "rfid_tag_mapper/PhaseResidualModel.h"

#include <rfid_core/AtomicFile.h>
#include <rfid_core/ConfigError.h>
#include <rfid_core/YamlMap.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace rfid_tag_mapper {

void PhaseResidualModel::checkEdges(const std::vector<double>& edges, const char* what) {
  if (edges.size() < 2) throw std::invalid_argument(std::string(what) + " needs at least 2 edges");
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (!std::isfinite(edges[i])) throw std::invalid_argument(std::string(what) + " must be finite");
    if (i > 0 && !(edges[i] > edges[i - 1])) throw std::invalid_argument(std::string(what) + " must increase");
  }
}

namespace {

bool validResultant(double r) { return r > 0.0 && r <= 1.0; }

}  // namespace

PhaseResidualModel::PhaseResidualModel(std::vector<double> rss_edges, std::vector<double> baseline_edges,
                                       std::vector<double> resultant, std::vector<long long> samples, double overall)
    : rss_edges_(std::move(rss_edges)),
      baseline_edges_(std::move(baseline_edges)),
      resultant_(std::move(resultant)),
      samples_(std::move(samples)),
      overall_(overall) {
  checkEdges(rss_edges_, "rss_edges");
  checkEdges(baseline_edges_, "baseline_edges");
  const std::size_t cells = static_cast<std::size_t>(rssBins()) * baselineBins();
  if (resultant_.size() != cells) {
    throw std::invalid_argument("resultant needs " + std::to_string(cells) + " values (baseline bins x RSS bins), got " +
                                std::to_string(resultant_.size()));
  }
  if (samples_.size() != cells) {
    throw std::invalid_argument("samples needs " + std::to_string(cells) + " values, got " + std::to_string(samples_.size()));
  }
  for (double r : resultant_) {
    if (!validResultant(r)) throw std::invalid_argument("every resultant must be in (0, 1], got " + std::to_string(r));
  }
  for (long long n : samples_) {
    if (n < 0) throw std::invalid_argument("samples must be >= 0");
  }
  if (!validResultant(overall_)) throw std::invalid_argument("overall must be in (0, 1], got " + std::to_string(overall_));
}

int PhaseResidualModel::binOf(const std::vector<double>& edges, double v) {
  const int bins = static_cast<int>(edges.size()) - 1;
  const int i = static_cast<int>(std::upper_bound(edges.begin(), edges.end(), v) - edges.begin()) - 1;
  return std::clamp(i, 0, bins - 1);
}

double PhaseResidualModel::resultant(double rss, double baseline) const {
  if (!std::isfinite(rss) || !std::isfinite(baseline)) return overall_;
  return resultant_[static_cast<std::size_t>(binOf(baseline_edges_, baseline)) * rssBins() + binOf(rss_edges_, rss)];
}

double PhaseResidualModel::sd(double rss, double baseline) const {
  return std::sqrt(-2.0 * std::log(resultant(rss, baseline)));
}

PhaseResidualModel PhaseResidualModel::load(const std::string& path) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  rfid_core::YamlMap m = root.map("phase_residual_model");
  root.finish();
  std::vector<double> rss = m.numbers("rss_edges", -1), baseline = m.numbers("baseline_edges", -1);
  std::vector<double> resultant = m.numbers("resultant", -1);
  std::vector<long long> samples;
  for (double n : m.numbers("samples", -1)) {
    if (n != std::floor(n)) throw rfid_core::ConfigError(path + ": samples must be whole numbers");
    samples.push_back(static_cast<long long>(n));
  }
  const double overall = m.number("overall");
  m.text("source", "");
  m.finish();
  try {
    return PhaseResidualModel(std::move(rss), std::move(baseline), std::move(resultant), std::move(samples), overall);
  } catch (const std::invalid_argument& e) {
    throw rfid_core::ConfigError(path + ": phase_residual_model: " + e.what());
  }
}

void PhaseResidualModel::save(const std::string& path, const std::string& source) const {
  std::ostringstream out;
  out.precision(9);
  const auto list = [&](const auto& v) {
    out << "[";
    for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
    out << "]\n";
  };
  out << "# Phase-pair residual model (rfid_tag_mapper PhaseResidualModel.h): mean resultant length of the\n"
         "# residual per (baseline row, RSS column) bin, the weaker read's RSS in dBm, the baseline in m.\n";
  out << "phase_residual_model:\n  source: \"" << source << "\"\n  rss_edges: ";
  list(rss_edges_);
  out << "  baseline_edges: ";
  list(baseline_edges_);
  out << "  resultant: ";
  list(resultant_);
  out << "  samples: ";
  list(samples_);
  out << "  overall: " << overall_ << "\n";
  rfid_core::writeFileAtomically(path, out.str());
}

std::string PhaseResidualModel::table() const {
  std::ostringstream out;
  char buf[64];
  out << "| baseline \\ weaker RSS |";
  for (int r = 0; r < rssBins(); ++r) {
    std::snprintf(buf, sizeof buf, " %.0f..%.0f |", rss_edges_[r], rss_edges_[r + 1]);
    out << buf;
  }
  out << "\n|---|";
  for (int r = 0; r < rssBins(); ++r) out << "---|";
  out << "\n";
  for (int b = 0; b < baselineBins(); ++b) {
    std::snprintf(buf, sizeof buf, "| %.2f..%.2f m |", baseline_edges_[b], baseline_edges_[b + 1]);
    out << buf;
    for (int r = 0; r < rssBins(); ++r) {
      const std::size_t i = static_cast<std::size_t>(b) * rssBins() + r;
      std::snprintf(buf, sizeof buf, " %.2f (%lld) |", resultant_[i], samples_[i]);
      out << buf;
    }
    out << "\n";
  }
  std::snprintf(buf, sizeof buf, "all pairs: %.3f\n", overall_);
  out << buf;
  return out.str();
}

}  // namespace rfid_tag_mapper
