#pragma once
// A uniform grid of cells over a box, each cell holding a list of indices found once, the
// first time a query lands in it, and kept: the candidate mirror planes of a point-like
// light for every point of the cell (MirrorTree). Lists are filled lazily because the
// queries come from surface points, which touch a small part of the cells, and shared
// between threads: a cell is published by one atomic exchange, a thread that loses the
// race drops its own copy. A list is a pure function of its cell, so which thread fills
// it changes nothing. The memory is bounded: cells up front (one pointer each), entries
// from a budget shared by every cell; a cell that would exceed it is not kept, and the
// caller computes its list again each time (same list, same results, slower).

#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/vec3.h"

namespace stokeslux {

class CandidateGrid {
 public:
  // Cells of equal cubes covering [lo, hi], at most max_cells of them.
  CandidateGrid(const Vec3& lo, const Vec3& hi, std::size_t max_cells, std::atomic<long>* budget);
  ~CandidateGrid();
  CandidateGrid(const CandidateGrid&) = delete;
  CandidateGrid& operator=(const CandidateGrid&) = delete;

  // The cell holding x, -1 outside the box.
  long cell_of(const Vec3& x) const;
  Vec3 cell_center(long cell) const;
  // Every point of a cell lies within this distance of its centre.
  double cell_reach() const { return reach_; }

  // The cell's list: the kept one, or fill(list) run now (and kept while the budget lasts).
  // `scratch` holds the list when it is not kept; the pointer returned is valid until the
  // next call with the same scratch.
  template <class Fill>
  const std::vector<int>& list(long cell, Fill&& fill, std::vector<int>& scratch) const;

 private:
  const std::vector<int>* keep(long cell, std::vector<int>& filled) const;

  Vec3 lo_;
  double size_ = 1, reach_ = 0;
  long nx_ = 1, ny_ = 1, nz_ = 1;
  std::unique_ptr<std::atomic<const std::vector<int>*>[]> cells_;
  std::atomic<long>* budget_;
};

template <class Fill>
const std::vector<int>& CandidateGrid::list(long cell, Fill&& fill,
                                            std::vector<int>& scratch) const {
  if (const std::vector<int>* kept = cells_[cell].load(std::memory_order_acquire)) return *kept;
  scratch.clear();
  fill(scratch);
  const std::vector<int>* kept = keep(cell, scratch);
  return kept ? *kept : scratch;
}

}  // namespace stokeslux
