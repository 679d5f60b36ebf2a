// Exact quantiles of the chi-square distribution for the KLD-sampling bound n = chi2(k-1, 1-delta) / (2 eps)
// (Liu et al. Eq. 7, Fox 2003). ROS amcl's Wilson-Hilferty shortcut is fed the probability where the normal
// quantile belongs; here the quantile is found by inverting the regularized incomplete gamma function.
#pragma once

namespace rfid_tag_mapper {

// P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0: the chi-square CDF is P(dof / 2, x / 2).
double regularizedLowerGamma(double a, double x);

// x with P(chi2_dof <= x) = p, for dof > 0 and p in [0, 1). Relative accuracy ~1e-12.
// Throws std::invalid_argument for dof <= 0 or p outside [0, 1).
double chiSquareQuantile(double dof, double p);

}  // namespace rfid_tag_mapper
