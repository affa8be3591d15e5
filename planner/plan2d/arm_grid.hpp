#pragma once
// The composite C-space of both arms on a regular 4D grid (thesis appendix B): every cell
// labelled free or not (arm-obstacle, arm-arm, joint limits), its connected components found by
// a sweep that seeds a wave in each unlabelled free region (B.2), and the wave's parent pointers
// kept so that any free cell has a path back to its component's seed (B.3).
//
// Storage is compact: one bit per cell for the labels; the free cells of each row along the last
// axis form runs (maximal free intervals), and the wave moves from run to run (neighbouring rows,
// overlapping intervals), so components and parent pointers are kept per run, not per cell. The
// path of a cell to its seed walks along its run to the cell where the wave entered it, steps to
// the parent run, and so on.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/plan2d/planar_scene.hpp"

namespace planner::plan2d {

using ArmCell = std::array<int, 4>;  ///< steps of (A shoulder, A elbow, B shoulder, B elbow)

struct ArmGridStats {
  long long cells = 0, free_cells = 0;
  int components = 0;
  long long largest_component = 0;  ///< free cells in it
  std::size_t runs = 0;
  std::size_t bytes = 0;  ///< memory of the grid, runs, labels and parent pointers
  double label_seconds = 0, component_seconds = 0;
  double seconds() const { return label_seconds + component_seconds; }
};

class ArmGrid {
 public:
  /// progress(fraction, stage) is called on the calling thread now and then.
  using Progress = std::function<void(double fraction, const char* stage)>;

  /// Labels every cell (threads: 0 = all cores) and finds the components.
  ArmGrid(const PlanarScene& scene, const Progress& progress = {}, int threads = 0);

  int steps() const { return n_; }
  double step() const { return h_; }
  /// Joint angles of a cell.
  Eigen::Vector4d angles(const ArmCell& c) const;
  /// The cell nearest to q; false when q lies outside the grid on an axis that does not wrap.
  bool nearest(const Eigen::Vector4d& q, ArmCell& c) const;
  /// The steps of one arm's two axes nearest to (q1, q2) (arm 0 or 1); false when off the grid.
  bool nearestOfArm(int arm, double q1, double q2, int& k1, int& k2) const;
  bool isFree(const ArmCell& c) const;
  /// Component label of a free cell, -1 for a blocked one.
  int component(const ArmCell& c) const;
  /// Component of the cell nearest q (-1: blocked or off the grid).
  int componentOf(const Eigen::Vector4d& q) const;
  long long componentSize(int label) const { return sizes_.at(static_cast<std::size_t>(label)); }

  /// The cells from `c` (free) back to its component's seed, following the parent pointers.
  std::vector<ArmCell> pathToSeed(const ArmCell& c) const;
  /// Cells from a to b (same component): a's way to the seed until it meets b's, then b's way
  /// back; every step changes one coordinate by one.
  std::vector<ArmCell> cellPath(const ArmCell& a, const ArmCell& b) const;

  const ArmGridStats& stats() const { return stats_; }

 private:
  std::size_t rowOf(int a1, int a2, int b1) const { return (std::size_t(a1) * n_ + a2) * n_ + b1; }
  bool bit(std::size_t row, int j) const { return (bits_[row * words_ + j / 64] >> (j % 64)) & 1u; }
  int runOf(std::size_t row, int j) const;
  void label(const PlanarScene& scene, const Progress& progress, int threads);
  void components(const Progress& progress);

  int n_ = 0, words_ = 0;
  double h_ = 0;
  std::array<double, 4> origin_{};
  std::array<bool, 4> wraps_{};
  std::vector<std::uint64_t> bits_;  ///< free cells, rows padded to whole words
  // Runs of free cells along the last axis, row by row.
  std::vector<std::uint32_t> row_begin_;
  std::vector<std::uint16_t> run_lo_, run_hi_;  ///< inclusive
  std::vector<std::uint32_t> run_row_;
  std::vector<std::int32_t> run_label_, run_parent_;
  std::vector<std::uint16_t> run_entry_;  ///< the last-axis step where the wave entered the run
  std::vector<long long> sizes_;
  ArmGridStats stats_;
};

}  // namespace planner::plan2d
