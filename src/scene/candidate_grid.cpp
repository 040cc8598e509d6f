#include "scene/candidate_grid.h"

#include <algorithm>
#include <cmath>

namespace stokeslux {

CandidateGrid::CandidateGrid(const Vec3& lo, const Vec3& hi, std::size_t max_cells,
                             std::atomic<long>* budget)
    : lo_(lo), budget_(budget) {
  const Vec3 e = hi - lo;
  const double extent = std::max({e.x, e.y, e.z, 1e-9});
  // Cubes of the side that puts about max_cells in the box (a flat box counted a
  // thousandth of its extent thick), widened until rounding each axis up fits.
  const double thin = extent * 1e-3;
  size_ = std::cbrt(std::max(e.x, thin) * std::max(e.y, thin) * std::max(e.z, thin) /
                    static_cast<double>(max_cells));
  const auto count = [&](double length) {
    return std::max(1L, static_cast<long>(std::ceil(length / size_)));
  };
  for (;;) {
    nx_ = count(e.x);
    ny_ = count(e.y);
    nz_ = count(e.z);
    if (static_cast<double>(nx_) * static_cast<double>(ny_) * static_cast<double>(nz_) <=
        static_cast<double>(max_cells))
      break;
    size_ *= 1.01;  // rounding up added a layer: widen the cubes a little
  }
  reach_ = 0.5 * std::sqrt(3.0) * size_ * (1 + 1e-9);
  const std::size_t n = static_cast<std::size_t>(nx_ * ny_ * nz_);
  cells_ = std::make_unique<std::atomic<const std::vector<int>*>[]>(n);
  for (std::size_t i = 0; i < n; ++i)
    cells_[i].store(nullptr, std::memory_order_relaxed);
}

CandidateGrid::~CandidateGrid() {
  const std::size_t n = static_cast<std::size_t>(nx_ * ny_ * nz_);
  for (std::size_t i = 0; i < n; ++i)
    delete cells_[i].load(std::memory_order_relaxed);
}

long CandidateGrid::cell_of(const Vec3& x) const {
  const double fx = (x.x - lo_.x) / size_, fy = (x.y - lo_.y) / size_, fz = (x.z - lo_.z) / size_;
  // Written so that NaN falls outside too.
  if (!(fx >= 0 && fy >= 0 && fz >= 0)) return -1;
  if (!(fx < static_cast<double>(nx_) && fy < static_cast<double>(ny_) &&
        fz < static_cast<double>(nz_)))
    return -1;
  const long i = static_cast<long>(fx), j = static_cast<long>(fy), k = static_cast<long>(fz);
  return (k * ny_ + j) * nx_ + i;
}

Vec3 CandidateGrid::cell_center(long cell) const {
  const long i = cell % nx_, j = (cell / nx_) % ny_, k = cell / (nx_ * ny_);
  return lo_ + size_ * Vec3{static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5,
                            static_cast<double>(k) + 0.5};
}

const std::vector<int>* CandidateGrid::keep(long cell, std::vector<int>& filled) const {
  const long need = static_cast<long>(filled.size()) + 1;
  if (budget_->fetch_sub(need, std::memory_order_relaxed) < need) {
    budget_->fetch_add(need, std::memory_order_relaxed);
    return nullptr;
  }
  auto* mine = new std::vector<int>(filled);
  const std::vector<int>* expected = nullptr;
  if (cells_[cell].compare_exchange_strong(expected, mine, std::memory_order_acq_rel)) return mine;
  // Another thread kept the same list first.
  delete mine;
  budget_->fetch_add(need, std::memory_order_relaxed);
  return expected;
}

}  // namespace stokeslux
