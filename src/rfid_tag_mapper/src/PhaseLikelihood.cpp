#include "rfid_tag_mapper/PhaseLikelihood.h"

#include <algorithm>
#include <cmath>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <limits>
#include <stdexcept>

namespace rfid_tag_mapper {

double PhaseNoiseModel::residualSd(double baseline, double wavenumber, double range) const {
  const double pose = poseSd(baseline, wavenumber, range);
  return std::sqrt(2.0 * phase_sd * phase_sd + pose * pose);
}

double PhaseNoiseModel::poseSd(double baseline, double wavenumber, double range) const {
  const double relative = baseline_sd_min + baseline_sd_per_m * baseline;
  // A common shift s of both antennas changes |x - a_new| - |x - a_old| by s . (u_old - u_new), u the unit
  // vectors towards the tag; |u_new - u_old| is about baseline / range, at most 2.
  const double common = position_sd * std::min(2.0, baseline / std::max(range, 0.3));
  return wavenumber * std::sqrt(relative * relative + common * common);
}

double PhaseLikelihood::kappaFromSd(double sd) {
  if (!(sd >= 0.0)) throw std::invalid_argument("PhaseLikelihood::kappaFromSd: sd must be >= 0");
  const double r = std::exp(-0.5 * sd * sd);  // mean resultant length of a wrapped normal
  if (r < 0.53) return 2.0 * r + r * r * r + 5.0 * std::pow(r, 5) / 6.0;
  if (r < 0.85) return -0.4 + 1.39 * r + 0.43 / (1.0 - r);
  const double denom = r * r * r - 4.0 * r * r + 3.0 * r;
  return denom > 1e-9 ? std::min(1.0 / denom, 1e9) : 1e9;
}

double PhaseLikelihood::logBesselI0(double kappa) {
  if (kappa < 0.0) kappa = -kappa;
  if (kappa < 100.0) return std::log(std::cyl_bessel_i(0.0, kappa));
  // Asymptotic expansion: I0(k) ~ e^k / sqrt(2 pi k) (1 + 1/(8k) + 9/(128 k^2)).
  return kappa - 0.5 * std::log(2.0 * M_PI * kappa) + std::log1p(1.0 / (8.0 * kappa) + 9.0 / (128.0 * kappa * kappa));
}

PhaseLikelihood::PhaseLikelihood(double kappa, double outlier_probability)
    : kappa_(kappa), eps_(outlier_probability) {
  if (!(kappa >= 0.0) || !std::isfinite(kappa)) throw std::invalid_argument("PhaseLikelihood: kappa must be finite, >= 0");
  if (!(eps_ >= 0.0 && eps_ < 1.0)) throw std::invalid_argument("PhaseLikelihood: outlier probability must be in [0, 1)");
  // vonMises(theta) = exp(kappa (cos theta - 1)) / (2 pi I0(kappa) e^-kappa): no overflow at large kappa.
  log_norm_ = std::log(2.0 * M_PI) + logBesselI0(kappa_) - kappa_;
  for (int j = 0; j < kTableSize; ++j) {
    table_[j] = static_cast<float>(logDensity(2.0 * M_PI * (j + 0.5) / kTableSize));
  }
}

double PhaseLikelihood::logDensity(double theta) const {
  const double vm = std::exp(kappa_ * (std::cos(theta) - 1.0) - log_norm_);
  return std::log((1.0 - eps_) * vm + eps_ / (2.0 * M_PI));
}

double PhaseLikelihood::pairLogLikelihood(const PhasePairInput& pair, const Eigen::Vector3d& x, double kappa,
                                          double outlier_probability) {
  const double predicted = pair.wavenumber * ((x - pair.antenna_new).norm() - (x - pair.antenna_old).norm());
  const double theta = 2.0 * M_PI / pair.period * (pair.dphi - predicted);
  return PhaseLikelihood(kappa, outlier_probability).logDensity(theta);
}

namespace {

// The per-particle loop (scalar). Same operations in the same order as the AVX2 version below (no FMA), so
// both give bitwise the same weights.
float phaseLoop(int begin, int n, const std::int16_t* qx, const std::int16_t* qy, const std::int16_t* qz, float s,
                const Eigen::Vector3f& an, const Eigen::Vector3f& ao, float k, float dphi, float inv_period, float w,
                const float* table, float* log_w) {
  float max_w = -std::numeric_limits<float>::infinity();
  for (int i = begin; i < n; ++i) {
    const float x = s * qx[i], y = s * qy[i], z = qz ? s * qz[i] : 0.0f;
    const float nx = x - an.x(), ny = y - an.y(), nz = z - an.z();
    const float ox = x - ao.x(), oy = y - ao.y(), oz = z - ao.z();
    const float d_new = std::sqrt(nx * nx + ny * ny + nz * nz);
    const float d_old = std::sqrt(ox * ox + oy * oy + oz * oz);
    const float t = (dphi - k * (d_new - d_old)) * inv_period;  // residual in periods
    const float frac = t - std::floor(t);                       // [0, 1]: theta / (2 pi)
    const int bin = std::min(static_cast<int>(frac * PhaseLikelihood::kTableSize), PhaseLikelihood::kTableSize - 1);
    const float lw = log_w[i] + w * table[bin];
    log_w[i] = lw;
    max_w = std::max(max_w, lw);
  }
  return max_w;
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"), always_inline)) inline __m256 load(const std::int16_t* q) {
  return _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q))));
}

__attribute__((target("avx2"))) float phaseLoopAvx2(int n, const std::int16_t* qx, const std::int16_t* qy,
                                                    const std::int16_t* qz, float s, const Eigen::Vector3f& an,
                                                    const Eigen::Vector3f& ao, float k, float dphi, float inv_period,
                                                    float w, const float* table, float* log_w) {
  const int blocks = n / 8 * 8;
  const __m256 vs = _mm256_set1_ps(s), vk = _mm256_set1_ps(k), vd = _mm256_set1_ps(dphi);
  const __m256 vp = _mm256_set1_ps(inv_period), vw = _mm256_set1_ps(w);
  const __m256 anx = _mm256_set1_ps(an.x()), any = _mm256_set1_ps(an.y()), anz = _mm256_set1_ps(an.z());
  const __m256 aox = _mm256_set1_ps(ao.x()), aoy = _mm256_set1_ps(ao.y()), aoz = _mm256_set1_ps(ao.z());
  const __m256 size = _mm256_set1_ps(static_cast<float>(PhaseLikelihood::kTableSize));
  const __m256i last = _mm256_set1_epi32(PhaseLikelihood::kTableSize - 1);
  __m256 max_w = _mm256_set1_ps(-std::numeric_limits<float>::infinity());
  for (int i = 0; i < blocks; i += 8) {
    const __m256 x = _mm256_mul_ps(vs, load(qx + i)), y = _mm256_mul_ps(vs, load(qy + i));
    const __m256 z = qz ? _mm256_mul_ps(vs, load(qz + i)) : _mm256_setzero_ps();
    const __m256 nx = _mm256_sub_ps(x, anx), ny = _mm256_sub_ps(y, any), nz = _mm256_sub_ps(z, anz);
    const __m256 ox = _mm256_sub_ps(x, aox), oy = _mm256_sub_ps(y, aoy), oz = _mm256_sub_ps(z, aoz);
    const __m256 d_new = _mm256_sqrt_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, nx), _mm256_mul_ps(ny, ny)), _mm256_mul_ps(nz, nz)));
    const __m256 d_old = _mm256_sqrt_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ox, ox), _mm256_mul_ps(oy, oy)), _mm256_mul_ps(oz, oz)));
    const __m256 t = _mm256_mul_ps(_mm256_sub_ps(vd, _mm256_mul_ps(vk, _mm256_sub_ps(d_new, d_old))), vp);
    const __m256 frac = _mm256_sub_ps(t, _mm256_floor_ps(t));
    const __m256i bin = _mm256_min_epi32(_mm256_cvttps_epi32(_mm256_mul_ps(frac, size)), last);
    const __m256 lw = _mm256_add_ps(_mm256_loadu_ps(log_w + i), _mm256_mul_ps(vw, _mm256_i32gather_ps(table, bin, 4)));
    _mm256_storeu_ps(log_w + i, lw);
    max_w = _mm256_max_ps(max_w, lw);
  }
  alignas(32) float lanes[8];
  _mm256_store_ps(lanes, max_w);
  float m = phaseLoop(blocks, n, qx, qy, qz, s, an, ao, k, dphi, inv_period, w, table, log_w);
  for (float v : lanes) m = std::max(m, v);
  return m;
}

const bool kPhaseAvx2 = __builtin_cpu_supports("avx2");
#endif

}  // namespace

float PhaseLikelihood::apply(const PhasePairInput& pair, int n, const std::int16_t* qx, const std::int16_t* qy,
                             const std::int16_t* qz, const Eigen::Vector3d& origin, double scale, float* log_w) const {
  // Offsets from the filter's origin keep the distances exact in float (metres of range, micrometres of error).
  const Eigen::Vector3f an = (pair.antenna_new - origin).cast<float>();
  const Eigen::Vector3f ao = (pair.antenna_old - origin).cast<float>();
  const float s = static_cast<float>(scale), k = static_cast<float>(pair.wavenumber);
  const float dphi = static_cast<float>(std::remainder(pair.dphi, pair.period));
  const float inv_period = static_cast<float>(1.0 / pair.period);
  const float w = pair.weight;
#if defined(__x86_64__) && defined(__GNUC__)
  if (kPhaseAvx2) return phaseLoopAvx2(n, qx, qy, qz, s, an, ao, k, dphi, inv_period, w, table_.data(), log_w);
#endif
  return phaseLoop(0, n, qx, qy, qz, s, an, ao, k, dphi, inv_period, w, table_.data(), log_w);
}

}  // namespace rfid_tag_mapper
