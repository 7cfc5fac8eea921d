#pragma once
// Internal to the inner solver: the Newton unknowns of a chain of blocks, by name.
//
// Block b has w_b (the hold or switch speed as xi, or a line or ratio parameter, by shape:
// see block_shapes.hpp), sigma_b (hold fraction, cut depth, or a wait or time ratio) and,
// unless it is the final block, u_b (the speed at its end signal as xi). They are stored
// interleaved, w_0 sigma_0 u_0 w_1 ... w_{n-1} sigma_{n-1}: block b's rows of the Jacobian
// reach one unknown back, which keeps the system banded.

#include <cmath>
#include <vector>

namespace ttsep::detail {

// Speeds enter the unknowns as xi with v = v_top (1 - exp(-xi)): the power arc's distance
// grows like -log(v_top - v), so in xi it is nearly linear and no iterate can pass v_top.
inline double speed_of(double xi, double v_top) { return -v_top * std::expm1(-xi); }
inline double coord_of(double v, double v_top) { return -std::log1p(-v / v_top); }

class Unknowns {
 public:
  enum Slot { kW = 0, kSigma = 1, kU = 2 };
  static constexpr int kPerBlock = 3;

  Unknowns() = default;
  explicit Unknowns(std::vector<double> values) : v_(std::move(values)) {}
  // A single block from rest to rest.
  Unknowns(double w, double sigma) : v_{w, sigma} {}

  static int size_for(int n_blocks) { return kPerBlock * n_blocks - 1; }
  static int index(int b, Slot s) { return kPerBlock * b + s; }
  static int block_of(int idx) { return idx / kPerBlock; }
  static Slot slot_of(int idx) { return static_cast<Slot>(idx % kPerBlock); }

  int size() const { return static_cast<int>(v_.size()); }
  int n_blocks() const { return (size() + 1) / kPerBlock; }
  bool empty() const { return v_.empty(); }
  // A chain of n_blocks blocks has exactly size_for(n_blocks) unknowns.
  bool fits(int n_blocks) const { return size() == size_for(n_blocks); }

  double w(int b) const { return v_[index(b, kW)]; }
  double sigma(int b) const { return v_[index(b, kSigma)]; }
  double u(int b) const { return v_[index(b, kU)]; }  // b is not the final block
  double& w(int b) { return v_[index(b, kW)]; }
  double& sigma(int b) { return v_[index(b, kSigma)]; }
  double& u(int b) { return v_[index(b, kU)]; }

  // A new block before block b (whose start signal it takes), with its unknowns.
  void insert_block(int b, double w, double sigma, double u_end) {
    const double head[3] = {w, sigma, u_end};
    v_.insert(v_.begin() + index(b, kW), head, head + 3);
  }
  // Blocks b and b + 1 merged into one with (w, sigma) and the end speed of block b + 1.
  void merge_blocks(int b, double w, double sigma) {
    v_.erase(v_.begin() + index(b, kW), v_.begin() + index(b + 1, kW));
    this->w(b) = w;
    this->sigma(b) = sigma;
  }

  double operator[](int i) const { return v_[i]; }
  double& operator[](int i) { return v_[i]; }
  const std::vector<double>& values() const { return v_; }
  bool operator==(const Unknowns&) const = default;

 private:
  std::vector<double> v_;
};

}  // namespace ttsep::detail
