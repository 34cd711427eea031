// SPDX-License-Identifier: MIT
#pragma once
// Neumaier's compensated summation: the ledger adds about one increment per
// time step for 1e7 steps and more; plain summation would lose digits that the
// residual of docs/physics.md, The energy ledger must keep.

namespace pdem {

class CompensatedSum {
 public:
  void add(double x) noexcept {
    const double t = sum_ + x;
    if ((sum_ >= 0 ? sum_ : -sum_) >= (x >= 0 ? x : -x)) {
      compensation_ += (sum_ - t) + x;
    } else {
      compensation_ += (x - t) + sum_;
    }
    sum_ = t;
  }
  double value() const noexcept { return sum_ + compensation_; }
  void reset() noexcept { sum_ = compensation_ = 0.0; }

 private:
  double sum_ = 0.0;
  double compensation_ = 0.0;
};

}  // namespace pdem
