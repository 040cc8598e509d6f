#pragma once
// A piecewise-constant density on the unit square [0, 1)^2 tabulated over nx x ny cells
// (a marginal over rows, a conditional within each row), sampled by inverting the two
// cumulative tables. Used where a light's angular distribution is known only by values
// (the sky's luminance): the sampled point's density is returned with it, so the caller
// weights by value / density and stays unbiased wherever the table is positive.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace stokeslux {

class Distribution2D {
 public:
  Distribution2D() = default;
  // values: ny rows of nx non-negative cell values (row-major, y the row). A table whose
  // sum is zero is uniform.
  Distribution2D(std::vector<double> values, int nx, int ny) : nx_(nx), ny_(ny) {
    row_cdf_.assign(ny + 1, 0.0);
    cell_cdf_.assign(static_cast<std::size_t>(ny) * (nx + 1), 0.0);
    double total = 0;
    for (double v : values)
      total += std::max(v, 0.0);
    if (!(total > 0)) std::fill(values.begin(), values.end(), 1.0);
    density_.resize(values.size());
    for (int y = 0; y < ny; ++y) {
      double* c = &cell_cdf_[static_cast<std::size_t>(y) * (nx + 1)];
      for (int x = 0; x < nx; ++x)
        c[x + 1] = c[x] + std::max(values[static_cast<std::size_t>(y) * nx + x], 0.0);
      row_cdf_[y + 1] = row_cdf_[y] + c[nx];
    }
    const double sum = row_cdf_[ny];
    for (std::size_t i = 0; i < values.size(); ++i)
      density_[i] = std::max(values[i], 0.0) / sum * nx * ny;
  }

  // A point of the square with density pdf (per unit area of the square).
  void sample(double u1, double u2, double& x, double& y, double& pdf) const {
    const int row = find(row_cdf_.data(), ny_, u2 * row_cdf_[ny_]);
    const double* c = &cell_cdf_[static_cast<std::size_t>(row) * (nx_ + 1)];
    const double row_width = row_cdf_[row + 1] - row_cdf_[row];
    const double fy = row_width > 0 ? (u2 * row_cdf_[ny_] - row_cdf_[row]) / row_width : 0.5;
    const int col = find(c, nx_, u1 * c[nx_]);
    const double cell = c[col + 1] - c[col];
    const double fx = cell > 0 ? (u1 * c[nx_] - c[col]) / cell : 0.5;
    x = (col + std::clamp(fx, 0.0, 1.0)) / nx_;
    y = (row + std::clamp(fy, 0.0, 1.0)) / ny_;
    x = std::min(x, 1 - 1e-12);
    y = std::min(y, 1 - 1e-12);
    pdf = density_[static_cast<std::size_t>(row) * nx_ + col];
  }
  double pdf(double x, double y) const {
    const int col = std::clamp(static_cast<int>(x * nx_), 0, nx_ - 1);
    const int row = std::clamp(static_cast<int>(y * ny_), 0, ny_ - 1);
    return density_[static_cast<std::size_t>(row) * nx_ + col];
  }
  bool empty() const { return density_.empty(); }

 private:
  // The index i in [0, n) with cdf[i] <= v < cdf[i + 1]; rounding past the end falls back
  // to the last cell that is not empty.
  static int find(const double* cdf, int n, double v) {
    const int i = static_cast<int>(std::upper_bound(cdf, cdf + n + 1, v) - cdf) - 1;
    int k = std::clamp(i, 0, n - 1);
    while (k > 0 && cdf[k + 1] == cdf[k])
      --k;
    return k;
  }
  int nx_ = 0, ny_ = 0;
  std::vector<double> row_cdf_, cell_cdf_, density_;
};

}  // namespace stokeslux
