#include "rfid_tag_mapper/ChiSquareQuantile.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rfid_tag_mapper {

namespace {

constexpr double kEps = 1e-16;
constexpr int kMaxIterations = 100000;

// Series  P(a, x) = e^-x x^a / Gamma(a) * sum_n x^n / (a (a+1) ... (a+n)), good for x < a + 1.
double lowerGammaSeries(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for Q(a, x) = 1 - P(a, x) (modified Lentz), good for x >= a + 1.
double upperGammaFraction(double a, double x) {
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

double chiSquarePdf(double dof, double x) {
  const double k2 = 0.5 * dof;
  return std::exp((k2 - 1.0) * std::log(x) - 0.5 * x - k2 * std::log(2.0) - std::lgamma(k2));
}

}  // namespace

double regularizedLowerGamma(double a, double x) {
  if (!(a > 0.0)) throw std::invalid_argument("regularizedLowerGamma: a must be > 0");
  if (!(x >= 0.0)) throw std::invalid_argument("regularizedLowerGamma: x must be >= 0");
  if (x == 0.0) return 0.0;
  if (x < a + 1.0) return lowerGammaSeries(a, x);
  return 1.0 - upperGammaFraction(a, x);
}

double chiSquareQuantile(double dof, double p) {
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw std::invalid_argument("chiSquareQuantile: dof must be finite and > 0, got " + std::to_string(dof));
  }
  if (!(p >= 0.0 && p < 1.0)) {
    throw std::invalid_argument("chiSquareQuantile: p must be in [0, 1), got " + std::to_string(p));
  }
  if (p == 0.0) return 0.0;
  const double a = 0.5 * dof;
  const auto cdf = [&](double x) { return regularizedLowerGamma(a, 0.5 * x); };
  // Bracket the root, then Newton steps that fall back to bisection whenever they leave the bracket.
  double lo = 0.0;
  double hi = std::max(1.0, dof);
  while (cdf(hi) < p) {
    lo = hi;
    hi *= 2.0;
  }
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 200; ++i) {
    const double f = cdf(x) - p;
    if (f < 0.0) lo = x; else hi = x;
    const double pdf = chiSquarePdf(dof, x);
    double next = pdf > 0.0 ? x - f / pdf : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-13 * std::max(1.0, x)) return next;
    x = next;
  }
  return x;
}

}  // namespace rfid_tag_mapper
