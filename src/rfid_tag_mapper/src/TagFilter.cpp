#include "rfid_tag_mapper/TagFilter.h"

#include "rfid_tag_mapper/TagMapperParameters.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <rfid_core/SystematicResampler.h>

namespace rfid_tag_mapper {

namespace {
constexpr double kMinScale = 1e-3;  // m per step
constexpr double kSteps = 32000.0;  // usable int16 half range
constexpr float kRenormaliseAt = 16.0f;
constexpr long long kMovedRefreshDetections = 10;
}  // namespace

void TagFilterParams::validate() const {
  // Every range a user can set is written once, in the tag mapper's table (TagMapperParameters.cpp).
  TagMapperParameters p;
  p.mapper.filter = *this;
  p.validate();
  // What no table shows (the mapper derives it): checked here alone.
  const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(spread_floor.allFinite() && spread_floor.minCoeff() >= 0.0 && spread_floor.maxCoeff() <= 100.0)) {
    fail("spread_floor must be in [0, 100] m per axis");
  }
  if (!(phase_noise.baseline_sd_min >= 0.0 && phase_noise.baseline_sd_min <= 1.0)) {
    fail("phase/baseline_sd_min must be in [0, 1] m, got " + std::to_string(phase_noise.baseline_sd_min));
  }
}

TagFilter::TagFilter(const TagFilterParams& params, std::uint64_t seed)
    : TagFilter((params.validate(), std::make_shared<const TagFilterParams>(params)), seed) {}

TagFilter::TagFilter(std::shared_ptr<const TagFilterParams> params, std::uint64_t seed)
    : params_(std::move(params)), rng_(seed) {
  if (!params_) throw std::invalid_argument("TagFilter: no parameters");
}

void TagFilter::clearParticles() {
  qx_.clear();
  qy_.clear();
  qz_.clear();
  log_weights_.clear();
  max_log_weight_ = 0.0f;
  estimate_valid_ = false;
  phase_reference_valid_ = false;
  dormant_ = false;
  evidence_since_test_ = 0.0f;
}

void TagFilter::setOrigin(const Eigen::Vector3d& origin, double extent) {
  origin_ = origin;
  if (params_->dims == FilterDims::k2D) origin_.z() = params_->fixed_height;
  scale_ = std::max(kMinScale, extent / kSteps);
}

std::int16_t TagFilter::quantize(double offset) const {
  const double steps = std::round(offset / scale_);
  return static_cast<std::int16_t>(std::clamp(steps, -32767.0, 32767.0));
}

void TagFilter::initializeUniform(const Eigen::Vector3d& antenna_position, double range) {
  if (!(range > 0.0) || !std::isfinite(range)) throw std::invalid_argument("TagFilter: init range must be > 0");
  clearParticles();
  const bool three_d = params_->dims == FilterDims::k3D;
  const double z_mid = 0.5 * (params_->z_min + params_->z_max);
  const double z_half = 0.5 * (params_->z_max - params_->z_min);
  setOrigin(Eigen::Vector3d(antenna_position.x(), antenna_position.y(), z_mid), std::max(range, z_half));
  const int n = params_->particles;
  qx_.resize(n);
  qy_.resize(n);
  if (three_d) qz_.resize(n);
  log_weights_.assign(n, 0.0f);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    // Uniform in the disc: radius ~ sqrt(u).
    const double r = range * std::sqrt(unit(rng_));
    const double phi = 2.0 * M_PI * unit(rng_);
    qx_[i] = quantize(r * std::cos(phi));
    qy_[i] = quantize(r * std::sin(phi));
    if (three_d) {
      double z;
      if (params_->z_levels >= 2) {
        const int level = i % params_->z_levels;
        z = params_->z_min + (params_->z_max - params_->z_min) * level / (params_->z_levels - 1);
      } else {
        z = params_->z_min + (params_->z_max - params_->z_min) * unit(rng_);
      }
      qz_[i] = quantize(z - z_mid);
    }
  }
  initialized_ = true;
  compact_ = false;
  contradiction_streak_ = 0;
}

void TagFilter::initializeGaussian(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, int particles) {
  if (particles < 1) throw std::invalid_argument("TagFilter: particles must be >= 1");
  const bool three_d = params_->dims == FilterDims::k3D;
  Eigen::Matrix3d c = 0.5 * (cov + cov.transpose());
  if (!three_d) {
    c.row(2).setZero();
    c.col(2).setZero();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  const Eigen::Vector3d sd = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::Matrix3d transform = eig.eigenvectors() * sd.asDiagonal();
  clearParticles();
  setOrigin(mean, 6.0 * sd.maxCoeff() + 0.1);
  qx_.resize(particles);
  qy_.resize(particles);
  if (three_d) qz_.resize(particles);
  log_weights_.assign(particles, 0.0f);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < particles; ++i) {
    const Eigen::Vector3d u(normal(rng_), normal(rng_), normal(rng_));
    Eigen::Vector3d p = mean + transform * u;
    if (three_d) p.z() = std::clamp(p.z(), params_->z_min, params_->z_max);
    qx_[i] = quantize(p.x() - origin_.x());
    qy_[i] = quantize(p.y() - origin_.y());
    if (three_d) qz_[i] = quantize(p.z() - origin_.z());
  }
  initialized_ = true;
  compact_ = false;
  contradiction_streak_ = 0;
  disagreement_streak_ = 0;
}

void TagFilter::setParticles(const std::vector<Eigen::Vector3d>& positions, const std::vector<double>& weights) {
  if (positions.empty() || positions.size() != weights.size()) {
    throw std::invalid_argument("TagFilter::setParticles: need as many weights as positions (> 0)");
  }
  Eigen::Vector3d lo = positions[0], hi = positions[0];
  for (const auto& p : positions) {
    if (!p.allFinite()) throw std::invalid_argument("TagFilter::setParticles: non-finite position");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double max_w = 0.0;
  for (double w : weights) {
    if (!(w > 0.0) || !std::isfinite(w)) throw std::invalid_argument("TagFilter::setParticles: weights must be > 0");
    max_w = std::max(max_w, w);
  }
  clearParticles();
  setOrigin(0.5 * (lo + hi), 0.5 * (hi - lo).maxCoeff() + 1e-3);
  const bool three_d = params_->dims == FilterDims::k3D;
  const int n = static_cast<int>(positions.size());
  qx_.resize(n);
  qy_.resize(n);
  if (three_d) qz_.resize(n);
  log_weights_.resize(n);
  for (int i = 0; i < n; ++i) {
    qx_[i] = quantize(positions[i].x() - origin_.x());
    qy_[i] = quantize(positions[i].y() - origin_.y());
    if (three_d) qz_[i] = quantize(positions[i].z() - origin_.z());
    log_weights_[i] = static_cast<float>(std::log(weights[i] / max_w));
  }
  initialized_ = true;
  compact_ = false;
}

void TagFilter::makeCompact(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov) {
  clearParticles();
  qx_.shrink_to_fit();
  qy_.shrink_to_fit();
  qz_.shrink_to_fit();
  log_weights_.shrink_to_fit();
  mean_ = mean;
  covariance_ = cov;
  estimate_valid_ = true;
  initialized_ = true;
  compact_ = true;
  disagreement_streak_ = 0;
}

Eigen::Vector3d TagFilter::position(int i) const {
  return origin_ + scale_ * Eigen::Vector3d(qx_[i], qy_[i], qz_.empty() ? 0.0 : qz_[i]);
}

namespace {

// The update's inner loop. The particle -> antenna frame -> grid cell chain is one affine map of the int16
// offsets, u = A q + b in units of cells, so a particle costs 9 multiply-adds, 3 range checks and a lookup.
// It indexes the grid exactly as AntennaModel::cellIndex does (tested against it), in float. Without
// branches (bitwise range test, clamped conversion, masked index); on CPUs with AVX2 an intrinsics version
// of it below does 8 particles at a time (GCC does not vectorise the gather by itself).
// A float's bits as an int32 that orders like the float (negative floats: the magnitude bits flipped).
__attribute__((always_inline)) inline std::int32_t orderedKey(float f) {
  std::int32_t i;
  std::memcpy(&i, &f, sizeof i);
  return i ^ ((i >> 31) & 0x7FFFFFFF);
}

inline float fromOrderedKey(std::int32_t k) {
  const std::int32_t i = k ^ ((k >> 31) & 0x7FFFFFFF);
  float f;
  std::memcpy(&f, &i, sizeof f);
  return f;
}

template <bool kParticles3D, bool kModel3D>
__attribute__((always_inline)) inline void updateLoop(
    int n, const std::int16_t* qx, const std::int16_t* qy, const std::int16_t* qz, float* log_w,
    const Eigen::Matrix3f& a, const Eigen::Vector3f& b, const Eigen::Vector3i& cells, const float* log_lik,
    float weight, float& max_ll_out, float& max_w_out) {
  const float nx = static_cast<float>(cells.x()), ny = static_cast<float>(cells.y()), nz = static_cast<float>(cells.z());
  const float hx = nx - 1.0f, hy = ny - 1.0f, hz = nz - 1.0f;
  const int sx = cells.x(), sxy = cells.x() * cells.y();
  const float a00 = a(0, 0), a01 = a(0, 1), a02 = a(0, 2), a10 = a(1, 0), a11 = a(1, 1), a12 = a(1, 2);
  const float a20 = a(2, 0), a21 = a(2, 1), a22 = a(2, 2), b0 = b.x(), b1 = b.y(), b2 = b.z();
  // The maxima are kept as order-preserving integer keys of the floats: a float max reduction is not
  // vectorised without -ffinite-math-only, an integer one is (log-likelihoods and weights are finite).
  std::int32_t max_ll = std::numeric_limits<std::int32_t>::min();
  std::int32_t max_w = std::numeric_limits<std::int32_t>::min();
  for (int i = 0; i < n; ++i) {
    const float x = qx[i], y = qy[i];
    const float z = kParticles3D ? static_cast<float>(qz[i]) : 0.0f;
    const float ux = a00 * x + a01 * y + a02 * z + b0;
    const float uy = a10 * x + a11 * y + a12 * z + b1;
    int inside = (ux >= 0.0f) & (ux < nx) & (uy >= 0.0f) & (uy < ny);
    // Clamped before the conversion (float -> int of an out-of-range value is undefined); inside the grid
    // the clamp changes nothing.
    int cell = static_cast<int>(std::min(std::max(ux, 0.0f), hx)) + sx * static_cast<int>(std::min(std::max(uy, 0.0f), hy));
    if (kModel3D) {
      const float uz = a20 * x + a21 * y + a22 * z + b2;
      inside &= (uz >= 0.0f) & (uz < nz);
      cell += sxy * static_cast<int>(std::min(std::max(uz, 0.0f), hz));
    }
    const float ll = log_lik[(cell + 1) * inside];  // slot 0 outside the grid (a product, not a select: gathers)
    const std::int32_t kll = orderedKey(ll);
    max_ll = max_ll > kll ? max_ll : kll;
    const float w = log_w[i] + weight * ll;
    log_w[i] = w;
    const std::int32_t kw = orderedKey(w);
    max_w = max_w > kw ? max_w : kw;
  }
  max_ll_out = n > 0 ? fromOrderedKey(max_ll) : -std::numeric_limits<float>::infinity();
  max_w_out = n > 0 ? fromOrderedKey(max_w) : -std::numeric_limits<float>::infinity();
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same loop, 8 particles at a time with AVX2 (the grid lookup is a gather). Same operations in the same
// order as the scalar loop (multiplies and adds, no FMA), so the results are bitwise the same; the tail of
// fewer than 8 particles goes through the scalar loop.
__attribute__((target("avx2"), always_inline)) inline __m256i orderedKeyAvx2(__m256 f, __m256i magnitude) {
  const __m256i i = _mm256_castps_si256(f);
  return _mm256_xor_si256(i, _mm256_and_si256(_mm256_srai_epi32(i, 31), magnitude));
}

template <bool kParticles3D, bool kModel3D>
__attribute__((target("avx2"))) void updateLoopAvx2(
    int n, const std::int16_t* qx, const std::int16_t* qy, const std::int16_t* qz, float* log_w,
    const Eigen::Matrix3f& a, const Eigen::Vector3f& b, const Eigen::Vector3i& cells, const float* log_lik,
    float weight, float& max_ll_out, float& max_w_out) {
  const int blocks = n / 8 * 8;
  const __m256 zero = _mm256_setzero_ps();
  const __m256 nx = _mm256_set1_ps(static_cast<float>(cells.x())), ny = _mm256_set1_ps(static_cast<float>(cells.y()));
  const __m256 nz = _mm256_set1_ps(static_cast<float>(cells.z()));
  const __m256 hx = _mm256_set1_ps(cells.x() - 1.0f), hy = _mm256_set1_ps(cells.y() - 1.0f), hz = _mm256_set1_ps(cells.z() - 1.0f);
  const __m256i sx = _mm256_set1_epi32(cells.x()), sxy = _mm256_set1_epi32(cells.x() * cells.y());
  const __m256i one = _mm256_set1_epi32(1), magnitude = _mm256_set1_epi32(0x7FFFFFFF);
  const __m256 vw = _mm256_set1_ps(weight);
  const __m256 a00 = _mm256_set1_ps(a(0, 0)), a01 = _mm256_set1_ps(a(0, 1)), a02 = _mm256_set1_ps(a(0, 2));
  const __m256 a10 = _mm256_set1_ps(a(1, 0)), a11 = _mm256_set1_ps(a(1, 1)), a12 = _mm256_set1_ps(a(1, 2));
  const __m256 a20 = _mm256_set1_ps(a(2, 0)), a21 = _mm256_set1_ps(a(2, 1)), a22 = _mm256_set1_ps(a(2, 2));
  const __m256 b0 = _mm256_set1_ps(b.x()), b1 = _mm256_set1_ps(b.y()), b2 = _mm256_set1_ps(b.z());
  __m256i max_ll = _mm256_set1_epi32(std::numeric_limits<std::int32_t>::min()), max_w = max_ll;
  for (int i = 0; i < blocks; i += 8) {
    const __m256 x = _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(qx + i))));
    const __m256 y = _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(qy + i))));
    const __m256 z = kParticles3D
        ? _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(qz + i))))
        : zero;
    const __m256 ux = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a00, x), _mm256_mul_ps(a01, y)), _mm256_mul_ps(a02, z)), b0);
    const __m256 uy = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a10, x), _mm256_mul_ps(a11, y)), _mm256_mul_ps(a12, z)), b1);
    __m256 inside = _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(ux, zero, _CMP_GE_OQ), _mm256_cmp_ps(ux, nx, _CMP_LT_OQ)),
                                  _mm256_and_ps(_mm256_cmp_ps(uy, zero, _CMP_GE_OQ), _mm256_cmp_ps(uy, ny, _CMP_LT_OQ)));
    __m256i cell = _mm256_add_epi32(
        _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(ux, zero), hx)),
        _mm256_mullo_epi32(sx, _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(uy, zero), hy))));
    if (kModel3D) {
      const __m256 uz = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a20, x), _mm256_mul_ps(a21, y)), _mm256_mul_ps(a22, z)), b2);
      inside = _mm256_and_ps(inside, _mm256_and_ps(_mm256_cmp_ps(uz, zero, _CMP_GE_OQ), _mm256_cmp_ps(uz, nz, _CMP_LT_OQ)));
      cell = _mm256_add_epi32(cell, _mm256_mullo_epi32(sxy, _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(uz, zero), hz))));
    }
    const __m256i index = _mm256_and_si256(_mm256_add_epi32(cell, one), _mm256_castps_si256(inside));
    const __m256 ll = _mm256_i32gather_ps(log_lik, index, 4);
    max_ll = _mm256_max_epi32(max_ll, orderedKeyAvx2(ll, magnitude));
    const __m256 w = _mm256_add_ps(_mm256_loadu_ps(log_w + i), _mm256_mul_ps(vw, ll));
    _mm256_storeu_ps(log_w + i, w);
    max_w = _mm256_max_epi32(max_w, orderedKeyAvx2(w, magnitude));
  }
  alignas(32) std::int32_t lanes_ll[8], lanes_w[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes_ll), max_ll);
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes_w), max_w);
  float tail_ll = -std::numeric_limits<float>::infinity(), tail_w = tail_ll;
  updateLoop<kParticles3D, kModel3D>(n - blocks, qx + blocks, qy + blocks, kParticles3D ? qz + blocks : nullptr,
                                     log_w + blocks, a, b, cells, log_lik, weight, tail_ll, tail_w);
  std::int32_t k_ll = orderedKey(tail_ll), k_w = orderedKey(tail_w);
  for (int l = 0; l < 8; ++l) {
    k_ll = std::max(k_ll, lanes_ll[l]);
    k_w = std::max(k_w, lanes_w[l]);
  }
  max_ll_out = blocks > 0 || n > blocks ? fromOrderedKey(k_ll) : -std::numeric_limits<float>::infinity();
  max_w_out = blocks > 0 || n > blocks ? fromOrderedKey(k_w) : -std::numeric_limits<float>::infinity();
}

const bool kHaveAvx2 = __builtin_cpu_supports("avx2");
#endif

template <bool kParticles3D, bool kModel3D>
void runUpdateLoop(int n, const std::int16_t* qx, const std::int16_t* qy, const std::int16_t* qz, float* log_w,
                   const Eigen::Matrix3f& a, const Eigen::Vector3f& b, const Eigen::Vector3i& cells,
                   const float* log_lik, float weight, float& max_ll, float& max_w) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (kHaveAvx2) {
    updateLoopAvx2<kParticles3D, kModel3D>(n, qx, qy, qz, log_w, a, b, cells, log_lik, weight, max_ll, max_w);
    return;
  }
#endif
  updateLoop<kParticles3D, kModel3D>(n, qx, qy, qz, log_w, a, b, cells, log_lik, weight, max_ll, max_w);
}

}  // namespace

float TagFilter::applyLogLikelihood(const rfid_sensor_model::AntennaModel& model,
                                    const Eigen::Isometry3d& antenna_in_map, const float* log_lik, float weight) {
  // delta = R^T (origin + scale q - t); cell coordinates u = (delta - min_corner) / cell_size.
  const auto& grid = model.grid();
  const Eigen::Matrix3d rt = antenna_in_map.linear().transpose();
  const Eigen::Vector3d inv_cell = grid.cell_size.cwiseInverse();
  const Eigen::Matrix3f a = (inv_cell.asDiagonal() * (scale_ * rt)).cast<float>();
  const Eigen::Vector3f b =
      (inv_cell.asDiagonal() * (rt * (origin_ - antenna_in_map.translation()) - grid.min_corner)).cast<float>();
  const int n = size();
  const bool particles_3d = !qz_.empty();
  const bool model_3d = model.dims() == rfid_sensor_model::ModelDims::k3D;
  float max_ll = -std::numeric_limits<float>::infinity(), max_w = max_ll;
  if (n > 0 && model.cellCount() > 0) {
    if (particles_3d && model_3d) {
      runUpdateLoop<true, true>(n, qx_.data(), qy_.data(), qz_.data(), log_weights_.data(), a, b, grid.cells, log_lik, weight, max_ll, max_w);
    } else if (particles_3d) {
      runUpdateLoop<true, false>(n, qx_.data(), qy_.data(), qz_.data(), log_weights_.data(), a, b, grid.cells, log_lik, weight, max_ll, max_w);
    } else if (model_3d) {
      runUpdateLoop<false, true>(n, qx_.data(), qy_.data(), nullptr, log_weights_.data(), a, b, grid.cells, log_lik, weight, max_ll, max_w);
    } else {
      runUpdateLoop<false, false>(n, qx_.data(), qy_.data(), nullptr, log_weights_.data(), a, b, grid.cells, log_lik, weight, max_ll, max_w);
    }
  } else if (n > 0) {
    for (float& w : log_weights_) w += weight * log_lik[0];
    max_ll = log_lik[0];
    max_w = *std::max_element(log_weights_.begin(), log_weights_.end());
  }
  max_log_weight_ = max_w;
  if (n > 0 && std::abs(max_w) > kRenormaliseAt) {
    for (float& w : log_weights_) w -= max_w;
    max_log_weight_ = 0.0f;
  }
  estimate_valid_ = false;
  return max_ll;
}

std::vector<double> TagFilter::weights() const {
  std::vector<double> w(log_weights_.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    w[i] = std::exp(static_cast<double>(log_weights_[i]) - max_log_weight_);
    sum += w[i];
  }
  if (sum > 0.0) {
    for (double& v : w) v /= sum;
  }
  return w;
}

void TagFilter::updateEstimate() const {
  if (estimate_valid_ || compact_) return;
  const std::vector<double> w = weights();
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  const bool three_d = !qz_.empty();
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Eigen::Vector3d q(qx_[i], qy_[i], three_d ? qz_[i] : 0.0);
    s += w[i] * q;
    ss += w[i] * q * q.transpose();
  }
  // Offsets from the origin in steps keep the second moment well conditioned.
  mean_ = origin_ + scale_ * s;
  covariance_ = scale_ * scale_ * (ss - s * s.transpose());
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());
  // E[q²] − E[q]² of a cloud collapsed onto one point rounds to ±1e-15: a variance is never negative.
  for (int d = 0; d < 3; ++d) covariance_(d, d) = std::max(covariance_(d, d), 0.0);
  estimate_valid_ = true;
}

const Eigen::Vector3d& TagFilter::mean() const {
  updateEstimate();
  return mean_;
}

Eigen::Matrix3d TagFilter::covariance() const {
  updateEstimate();
  Eigen::Matrix3d published = covariance_;
  const int floor_axes = params_->dims == FilterDims::k3D ? 3 : 2;
  for (int d = 0; d < floor_axes; ++d) published(d, d) += params_->spread_floor[d] * params_->spread_floor[d];
  return published;
}

const Eigen::Matrix3d& TagFilter::cloudCovariance() const {
  updateEstimate();
  return covariance_;
}

void TagFilter::restoreCompact(const Eigen::Vector3d& mean, const Eigen::Matrix3d& published) {
  Eigen::Matrix3d own = published;
  const int floor_axes = params_->dims == FilterDims::k3D ? 3 : 2;
  for (int d = 0; d < floor_axes; ++d) {
    own(d, d) = std::max(0.0, own(d, d) - params_->spread_floor[d] * params_->spread_floor[d]);
  }
  makeCompact(mean, own);
}

void TagFilter::keep(const std::vector<int>& indices) {
  std::vector<int> sorted = indices;
  std::sort(sorted.begin(), sorted.end());
  const bool three_d = !qz_.empty();
  std::size_t out = 0;
  for (int i : sorted) {
    qx_[out] = qx_[i];
    qy_[out] = qy_[i];
    if (three_d) qz_[out] = qz_[i];
    log_weights_[out] = log_weights_[i];
    ++out;
  }
  qx_.resize(out);
  qy_.resize(out);
  if (three_d) qz_.resize(out);
  log_weights_.resize(out);
  if (out < log_weights_.capacity() / 2) {  // KLD shrinks a cloud once or twice: give the memory back
    qx_.shrink_to_fit();
    qy_.shrink_to_fit();
    qz_.shrink_to_fit();
    log_weights_.shrink_to_fit();
  }
  max_log_weight_ = log_weights_.empty() ? 0.0f : *std::max_element(log_weights_.begin(), log_weights_.end());
  estimate_valid_ = false;
}

KldSelection TagFilter::reduce(KldSampler& kld) {
  const std::vector<double> w = weights();
  const bool three_d = !qz_.empty();
  KldSelection selection = kld.select(
      w,
      [&](int i) {
        const Eigen::Vector3d p =
            origin_ + scale_ * Eigen::Vector3d(qx_[i], qy_[i], three_d ? qz_[i] : 0.0);
        return kld.binKey(p.x(), p.y(), p.z());
      },
      rng_);
  if (static_cast<int>(selection.indices.size()) < size()) keep(selection.indices);
  return selection;
}

TagRoundReport TagFilter::processRound(const std::vector<DetectionInput>& detections,
                                       const std::vector<MissInput>& misses, KldSampler* kld,
                                       const std::vector<PhasePairInput>& phase_pairs) {
  TagRoundReport report;
  if (detections.empty()) return report;
  const auto initRange = [&](const DetectionInput& d) {
    return params_->init_range > 0.0 ? params_->init_range : std::max(d.table->model().maxRange(), 0.5);
  };
  if (!initialized_) {
    initializeUniform(detections.front().antenna_in_map.translation(), initRange(detections.front()));
    report.initialized = true;
  } else if (checkMoved(detections)) {
    initializeUniform(detections.front().antenna_in_map.translation(), initRange(detections.front()));
    ++moves_;
    detections_ = 0;
    report.moved = true;
  }
  if (dormant_) {
    // The thinned cloud is a sample of the posterior it stood for: drawn back up with the kernel of its size.
    resampleRegularised(std::max(params_->expand_particles, size()), size());
    dormant_ = false;
    report.woken = true;
  }

  if (compact_) {
    for (const auto& d : detections) {
      const auto& model = d.table->model();
      const int cell = model.cellIndex(d.antenna_in_map.inverse() * mean_);
      if (model.detectionProbability(cell) < params_->disagree_p_detect) {
        ++disagreement_streak_;
      } else {
        disagreement_streak_ = 0;
      }
    }
    if (disagreement_streak_ < params_->expand_after) {
      // Agreeing evidence is counted; the Gaussian stands for everything integrated before.
      detections_ += static_cast<long long>(detections.size());
      report.detections = static_cast<int>(detections.size());
      return report;
    }
    const Eigen::Vector3d mean = mean_;
    const double inflate = params_->expand_inflation * params_->expand_inflation;
    const Eigen::Matrix3d cov = inflate * covariance_ + 0.01 * Eigen::Matrix3d::Identity();
    initializeGaussian(mean, cov, params_->expand_particles);
    report.expanded = true;
  }

  for (const auto& d : detections) {
    if (!params_->rss_likelihood) {  // observation: phase: the detection placed the cloud, phase weighs it
      ++detections_;
      ++report.detections;
      continue;
    }
    const auto table = d.table->detection(d.rssi);
    float max_ll = applyLogLikelihood(d.table->model(), d.antenna_in_map, table->data(), d.weight);
    // Slot 0 (outside the grid) is the floor: no particle lies where the model expects detections.
    if (max_ll <= (*table)[0] + 1e-4f) {
      if (++contradiction_streak_ >= params_->collapse_detections && params_->collapse_enabled) {
        initializeUniform(d.antenna_in_map.translation(), initRange(d));
        report.reinitialized = true;
        if (params_->moved_after > 0.0 && detections_ >= params_->moved_min_detections) {
          // A mapped tag that every particle contradicts has moved (the collapse test catches it first
          // when the old cloud is compact).
          ++moves_;
          detections_ = 0;
          moved_reference_valid_ = false;
          moved_streak_ = 0.0;
          report.moved = true;
        }
        applyLogLikelihood(d.table->model(), d.antenna_in_map, table->data(), d.weight);
      }
    } else {
      contradiction_streak_ = 0;
    }
    ++detections_;
    ++report.detections;
  }
  for (const auto& m : misses) {
    if (!params_->rss_likelihood) break;
    applyLogLikelihood(m.table->model(), m.antenna_in_map, m.table->miss().data(), m.weight);
    ++report.misses;
  }
  if (params_->rss_likelihood && params_->rss_resample_ess > 0.0) {
    for (const auto& d : detections) evidence_since_test_ += d.weight;
    for (const auto& m : misses) evidence_since_test_ += m.weight;
    // 1e-4: reads sharing a weight add up to it only within float rounding.
    if (evidence_since_test_ >= 1.0f - 1e-4f) {
      evidence_since_test_ = 0.0f;
      // The approximate test only skips clouds clearly above the threshold; the exact one decides the rest.
      if (approximateEffectiveSampleSize() < params_->rss_resample_ess * size() * (1.0 + 1e-3)) {
        report.resampled = resampleIfDepleted(params_->rss_resample_ess, params_->rss_roughening);
      }
    }
  }
  // Phase refines a cloud the antenna model has narrowed (phase_gate_sd): on a cloud metres wide its
  // lambda / 2 fringes would pick a lobe among hundreds at random.
  const bool gate_open = params_->phase_gate_sd <= 0.0 || !params_->rss_likelihood ||
                         cloudCovariance().diagonal().maxCoeff() <= params_->phase_gate_sd * params_->phase_gate_sd;
  if (!phase_pairs.empty() && gate_open) {
    // The tag's range enters kappa (the common pose shift); the cloud's mean before this round's pairs is
    // close enough for it.
    const Eigen::Vector3d reference = phase_reference_valid_ ? phase_reference_ : mean();
    for (const auto& pair : phase_pairs) {
      applyPhasePair(pair, (reference - pair.antenna_new).norm());
      ++report.phase_pairs;
    }
    report.resampled = resampleIfDepleted() || report.resampled;
  }
  if (kld != nullptr && kld->params().enabled && size() > kld->params().k_min) reduce(*kld);

  if (params_->compact_enabled && detections_ >= params_->converge_min_detections) {
    // The cloud's own spread: the spread floor is what the model cannot resolve, not a lack of convergence.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cloudCovariance());
    if (eig.eigenvalues().maxCoeff() <= params_->converge_std * params_->converge_std) {
      makeCompact(mean(), cloudCovariance());
      report.compacted = true;
    }
  }
  return report;
}

bool TagFilter::checkMoved(const std::vector<DetectionInput>& detections) {
  if (params_->moved_after <= 0.0 || detections_ < params_->moved_min_detections) {
    moved_streak_ = 0.0;
    moved_reference_valid_ = false;
    return false;
  }
  if (!moved_reference_valid_ || compact_ || detections_ - moved_reference_at_ >= kMovedRefreshDetections) {
    moved_reference_ = mean();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance());
    moved_reference_sd_ = std::sqrt(std::max(eig.eigenvalues().maxCoeff(), 0.0));
    moved_reference_at_ = detections_;
    moved_reference_valid_ = true;
  }
  if (moved_reference_sd_ > params_->moved_max_std) {
    moved_streak_ = 0.0;
    return false;
  }
  // A round disagrees when none of its detections fits the estimate; it adds its evidence (the sum of its
  // detections' weights: 1 per read in the paper's update, 1 per stretch of travel in the decorrelated one),
  // so that the test does not depend on the read rate either.
  bool disagree = true;
  double evidence = 0.0;
  for (const auto& d : detections) {
    const auto& model = d.table->model();
    const int cell = model.cellIndex(d.antenna_in_map.inverse() * moved_reference_);
    if (model.detectionProbability(cell) >= params_->moved_p_detect) disagree = false;
    evidence += d.weight;
  }
  if (!disagree) {
    moved_streak_ = 0.0;
    return false;
  }
  moved_streak_ += evidence;
  if (moved_streak_ < params_->moved_after) return false;
  moved_streak_ = 0.0;
  moved_reference_valid_ = false;
  compact_ = false;
  disagreement_streak_ = 0;
  contradiction_streak_ = 0;
  return true;
}

float TagFilter::applyPhasePair(const PhasePairInput& pair, double range) {
  const int n = size();
  if (n == 0) return max_log_weight_;
  const double baseline = (pair.antenna_new - pair.antenna_old).norm();
  // Residual sd on the pair's circle (period P) scaled to the 2 pi circle of the von Mises.
  const double to_circle = 2.0 * M_PI / pair.period;
  double sd;
  if (params_->phase_residual) {
    const double learned = params_->phase_residual->sd(pair.rss, baseline);  // on the 2 pi circle already
    const double pose = params_->phase_noise.poseSd(baseline, pair.wavenumber, range) * to_circle;
    sd = std::sqrt(learned * learned + pose * pose);
  } else {
    sd = params_->phase_noise.residualSd(baseline, pair.wavenumber, range) * to_circle;
  }
  const PhaseLikelihood likelihood(PhaseLikelihood::kappaFromSd(sd), params_->phase_outlier_probability);
  const float max_w = likelihood.apply(pair, n, qx_.data(), qy_.data(), qz_.empty() ? nullptr : qz_.data(),
                                       origin_, scale_, log_weights_.data());
  max_log_weight_ = max_w;
  if (std::abs(max_w) > kRenormaliseAt) {
    for (float& w : log_weights_) w -= max_w;
    max_log_weight_ = 0.0f;
  }
  estimate_valid_ = false;
  return max_log_weight_;
}

double TagFilter::effectiveSampleSize() const {
  const std::vector<double> w = weights();
  double s2 = 0.0;
  for (double v : w) s2 += v * v;
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

namespace {

// exp(x) in float for x <= 0 (below -87: about 0), relative error < 1e-4: 2^t = 2^i * 2^f with i = trunc(t)
// and f in (-1, 0], 2^f by its degree-5 Taylor polynomial, 2^i added to the exponent bits. Without branches,
// so that the loop over the particles vectorises.
inline float approximateExp(float x) {
  const float t = std::max(x * 1.44269504f, -126.0f);
  const std::int32_t i = static_cast<std::int32_t>(t);
  const float f = t - static_cast<float>(i);
  const float p =
      1.0f + f * (0.693147181f + f * (0.240226507f + f * (0.0555041087f + f * (0.00961812911f + f * 0.00133335581f))));
  std::uint32_t bits;
  std::memcpy(&bits, &p, sizeof bits);
  bits += static_cast<std::uint32_t>(i) << 23;
  float out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}

}  // namespace

double TagFilter::approximateEffectiveSampleSize() const {
  const int n = size();
  if (n == 0) return 0.0;
  // Eight partial sums: the compiler does not reassociate (vectorise) a float sum by itself.
  constexpr int kLanes = 8;
  float s[kLanes] = {}, s2[kLanes] = {};
  const float* lw = log_weights_.data();
  const float top = max_log_weight_;
  const int blocks = n / kLanes * kLanes;
  for (int i = 0; i < blocks; i += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const float w = approximateExp(lw[i + l] - top);
      s[l] += w;
      s2[l] += w * w;
    }
  }
  double sum = 0.0, sum2 = 0.0;
  for (int l = 0; l < kLanes; ++l) {
    sum += s[l];
    sum2 += s2[l];
  }
  for (int i = blocks; i < n; ++i) {
    const double w = approximateExp(lw[i] - top);
    sum += w;
    sum2 += w * w;
  }
  return sum2 > 0.0 ? sum * sum / sum2 : 0.0;
}

bool TagFilter::resampleIfDepleted() { return resampleIfDepleted(params_->resample_ess, params_->roughening); }

bool TagFilter::resampleIfDepleted(double ess_share, double roughening) {
  const int n = size();
  if (n < 2 || compact_ || ess_share <= 0.0) return false;
  const std::vector<double> w = weights();
  const bool three_d = !qz_.empty();
  // Weighted mean and spread per axis, in int16 steps.
  Eigen::Vector3d s = Eigen::Vector3d::Zero(), ss = Eigen::Vector3d::Zero();
  double s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q(qx_[i], qy_[i], three_d ? qz_[i] : 0.0);
    s += w[i] * q;
    ss += w[i] * q.cwiseProduct(q);
    s2 += w[i] * w[i];
  }
  phase_reference_ = origin_ + scale_ * s;
  phase_reference_valid_ = true;
  if (!(s2 > 0.0) || 1.0 / s2 >= ess_share * n) return false;
  const Eigen::Vector3d sd = (ss - s.cwiseProduct(s)).cwiseMax(0.0).cwiseSqrt();
  const double dims = three_d ? 3.0 : 2.0;
  const double factor = roughening * std::pow(static_cast<double>(n), -1.0 / dims);
  const double min_steps = 1e-3 / scale_;
  const Eigen::Vector3d jitter = (factor * sd).cwiseMax(min_steps);
  std::uniform_real_distribution<double> unit(0.0, 1.0 / n);
  std::vector<int> sources;
  rfid_core::SystematicResampler::resample(w, unit(rng_), sources);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto rough = [&](std::int16_t q, double sd_steps) {
    return static_cast<std::int16_t>(std::clamp(std::round(q + sd_steps * normal(rng_)), -32767.0, 32767.0));
  };
  // Heights stay inside [z_min, z_max] (in steps from the origin).
  const auto [z_lo, z_hi] = heightSteps();
  std::vector<std::int16_t> nx(n), ny(n), nz(three_d ? n : 0);
  for (int i = 0; i < n; ++i) {
    const int src = sources[i];
    nx[i] = rough(qx_[src], jitter.x());
    ny[i] = rough(qy_[src], jitter.y());
    if (three_d) {
      const std::int16_t z = rough(qz_[src], jitter.z());
      nz[i] = static_cast<std::int16_t>(std::clamp(static_cast<double>(z), z_lo, z_hi));
    }
  }
  qx_.swap(nx);
  qy_.swap(ny);
  qz_.swap(nz);
  std::fill(log_weights_.begin(), log_weights_.end(), 0.0f);
  max_log_weight_ = 0.0f;
  estimate_valid_ = false;
  return true;
}

std::pair<double, double> TagFilter::heightSteps() const {
  double lo = std::ceil((params_->z_min - origin_.z()) / scale_);
  double hi = std::floor((params_->z_max - origin_.z()) / scale_);
  if (lo > hi) lo = hi = std::round((params_->z_min - origin_.z()) / scale_);
  return {lo, hi};
}

void TagFilter::resampleRegularised(int n, int kernel_of) {
  const std::vector<double> w = weights();
  const bool three_d = !qz_.empty();
  const int dims = three_d ? 3 : 2;
  // In int16 steps from the origin, like the cloud: mean and covariance of the weighted particles.
  const Eigen::Vector3d mean_steps = (mean() - origin_) / scale_;
  Eigen::Matrix3d cov_steps = cloudCovariance() / (scale_ * scale_);
  if (!three_d) {
    cov_steps.row(2).setZero();
    cov_steps.col(2).setZero();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov_steps);
  const Eigen::Matrix3d root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  // Silverman's rule for a Gaussian kernel in d dimensions, h = (4 / ((d + 2) k))^(1 / (d + 4)); the copies
  // are shrunk by a = sqrt(1 - h^2) so that the kernel adds no spread.
  const double h = std::min(0.99, std::pow(4.0 / ((dims + 2.0) * std::max(1, kernel_of)), 1.0 / (dims + 4.0)));
  const double a = std::sqrt(1.0 - h * h);
  std::vector<int> sources;
  std::uniform_real_distribution<double> unit(0.0, 1.0 / n);
  rfid_core::SystematicResampler::resample(w, unit(rng_), sources, n);
  const auto [z_lo, z_hi] = heightSteps();
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto step = [](double v, double lo, double hi) {
    return static_cast<std::int16_t>(std::clamp(std::round(v), std::max(lo, -32767.0), std::min(hi, 32767.0)));
  };
  std::vector<std::int16_t> nx(n), ny(n), nz(three_d ? n : 0);
  for (int i = 0; i < n; ++i) {
    const int src = sources[i];
    const Eigen::Vector3d q(qx_[src], qy_[src], three_d ? qz_[src] : 0.0);
    // Three draws in 2D too: the eigenvalues come sorted, so in 2D the zero one (z) is the first column of
    // `root`, not the last; its draw adds nothing, and the plane's two get one each.
    const Eigen::Vector3d u(normal(rng_), normal(rng_), normal(rng_));
    const Eigen::Vector3d p = a * q + (1.0 - a) * mean_steps + h * (root * u);
    nx[i] = step(p.x(), -32767.0, 32767.0);
    ny[i] = step(p.y(), -32767.0, 32767.0);
    if (three_d) nz[i] = step(p.z(), z_lo, z_hi);
  }
  qx_.swap(nx);
  qy_.swap(ny);
  qz_.swap(nz);
  log_weights_.assign(n, 0.0f);
  log_weights_.shrink_to_fit();
  max_log_weight_ = 0.0f;
  estimate_valid_ = false;
}

bool TagFilter::makeDormant() {
  const int k = params_->dormant_particles;
  if (!initialized_ || compact_ || dormant_ || size() <= k) return false;
  resampleRegularised(k, k);
  dormant_ = true;
  return true;
}

float TagFilter::plainPass() const {
  const int n = size();
  const bool three_d = !qz_.empty();
  float sum = 0.0f;
  int coords = 0;
  for (int i = 0; i < n; ++i) {
    coords += qx_[i] + qy_[i] + (three_d ? qz_[i] : 0);
    sum += log_weights_[i];
  }
  return sum + 1e-9f * static_cast<float>(coords);
}

std::size_t TagFilter::memoryBytes() const {
  return sizeof(*this) + (qx_.capacity() + qy_.capacity() + qz_.capacity()) * sizeof(std::int16_t) +
         log_weights_.capacity() * sizeof(float);
}

}  // namespace rfid_tag_mapper
