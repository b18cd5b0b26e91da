#include "methods/blue_noise_matrix.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace stipple {

namespace {

// Binary pattern on a torus with its filtered "energy": the Gaussian-weighted
// count of ones around every pixel. Clusters are maxima among the ones, voids
// minima among the zeros.
class EnergyField {
 public:
  EnergyField(int size, double sigma) : n_(size), kernel_(cell()), energy_(cell()), ones_(cell()) {
    for (int dy = 0; dy < n_; ++dy)
      for (int dx = 0; dx < n_; ++dx) {
        const double ty = std::min(dy, n_ - dy), tx = std::min(dx, n_ - dx);  // distance on the torus
        kernel_[static_cast<size_t>(dy * n_ + dx)] = std::exp(-(tx * tx + ty * ty) / (2 * sigma * sigma));
      }
  }

  void set(int p, bool one) {
    if (ones_[static_cast<size_t>(p)] == one) return;
    ones_[static_cast<size_t>(p)] = one;
    addKernelAt(p, one ? 1.0 : -1.0);
  }
  bool isOne(int p) const { return ones_[static_cast<size_t>(p)] != 0; }

  int tightestCluster() const { return extremum(true, +1); }
  int largestVoid() const { return extremum(false, -1); }

 private:
  size_t cell() const { return static_cast<size_t>(n_) * static_cast<size_t>(n_); }

  void addKernelAt(int p, double sign) {
    const int px = p % n_, py = p / n_;
    for (int dy = 0; dy < n_; ++dy) {
      double* row = &energy_[static_cast<size_t>(((py + dy) % n_) * n_)];
      const double* k = &kernel_[static_cast<size_t>(dy * n_)];
      for (int dx = 0, x = px; dx < n_; ++dx, x = x + 1 == n_ ? 0 : x + 1) row[x] += sign * k[dx];
    }
  }

  // The first pixel (in raster order: ties are broken deterministically) with
  // the largest sign·energy among the pixels whose state is `among`.
  int extremum(bool among, double sign) const {
    int best = -1;
    for (int p = 0; p < n_ * n_; ++p)
      if (isOne(p) == among && (best < 0 || sign * energy_[static_cast<size_t>(p)] > sign * energy_[static_cast<size_t>(best)]))
        best = p;
    return best;
  }

  int n_;
  std::vector<double> kernel_, energy_;
  std::vector<uint8_t> ones_;
};

// Ulichney's initial pattern: random minority pixels, then the tightest
// cluster moved into the largest void until that move would undo itself.
EnergyField initialPattern(const VoidAndClusterOptions& o, int ones) {
  EnergyField field(o.size, o.sigma);
  std::mt19937 rng(o.seed);
  const int cells = o.size * o.size;
  for (int placed = 0; placed < ones;) {
    const int p = static_cast<int>(rng() % static_cast<uint32_t>(cells));
    if (field.isOne(p)) continue;
    field.set(p, true);
    ++placed;
  }
  for (int moves = 0; moves < cells; ++moves) {
    const int cluster = field.tightestCluster();
    field.set(cluster, false);
    const int gap = field.largestVoid();
    field.set(gap, true);
    if (gap == cluster) break;
  }
  return field;
}

}  // namespace

cv::Mat voidAndClusterMatrix(const VoidAndClusterOptions& o) {
  if (o.size < 2 || o.size > 512 || !(o.sigma > 0)) throw std::invalid_argument("voidAndClusterMatrix: bad options");
  const int cells = o.size * o.size;
  const int initialOnes = std::max(1, cells / 10);
  const EnergyField start = initialPattern(o, initialOnes);
  cv::Mat ranks(o.size, o.size, CV_32SC1, cv::Scalar(-1));
  int* rank = ranks.ptr<int>(0);
  // Phase 1: the initial ones get ranks below theirs, tightest cluster first removed.
  EnergyField field = start;
  for (int r = initialOnes - 1; r >= 0; --r) {
    const int cluster = field.tightestCluster();
    field.set(cluster, false);
    rank[cluster] = r;
  }
  // Phases 2 and 3: the rest, largest void first. Ulichney's phase 3 takes the
  // tightest cluster of zeros; on a torus the zeros' energy is a constant minus
  // the ones', so that pixel is exactly the largest void of the ones.
  field = start;
  for (int r = initialOnes; r < cells; ++r) {
    const int gap = field.largestVoid();
    field.set(gap, true);
    rank[gap] = r;
  }
  return ranks;
}

const cv::Mat& blueNoiseMatrix64() {
  static const cv::Mat matrix = voidAndClusterMatrix();
  return matrix;
}

}  // namespace stipple
