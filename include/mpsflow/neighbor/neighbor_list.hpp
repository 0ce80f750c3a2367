#pragma once
// Neighbour lists in CSR form, built once per step from a cell grid and shared by every operator.
//
// Rows are built for particles [0, n_rows) (normally the owned ones); columns range over all
// particles [0, n_total) (owned and ghosts). Row i lists every j != i with |r_j - r_i| < radius.
// Per pair the list caches the distance r_ij; the mps module fills the kernel values w (radius
// r_e) and w_lap (radius r_e,lap) into the same slots (zero beyond their radius).
// Cost is linear in the number of particles (cells of side >= radius / 2, 5^d stencil).
#include <cstdint>
#include <vector>

#include "mpsflow/core/default_init_allocator.hpp"
#include "mpsflow/core/types.hpp"
#include "mpsflow/core/vec.hpp"
#include "mpsflow/neighbor/cell_grid.hpp"

namespace mpsflow {

class NeighborList {
  public:
    /// Build rows for [0, n_rows) over all positions. If `sort_by_id` is non-empty, each row's
    /// neighbours are ordered by that id (makes sums independent of local ordering); ties (a
    /// particle seen twice, e.g. a periodic image) are ordered by distance, then local index.
    /// Otherwise the row order is the cell order (deterministic for a given local ordering).
    /// Requires radius > 0, n_rows <= position.size() and, if given,
    /// sort_by_id.size() >= position.size() (InternalError otherwise). Non-finite positions get
    /// no neighbours and are nobody's neighbour. After a build, `w` and `w_lap` are empty until
    /// compute_weights fills them. Reuses its storage: no allocation once warm.
    /// If `no_row` is non-empty (size >= n_rows), rows i with no_row[i] != 0 are left empty:
    /// such a particle is still everybody's neighbour, but lists none itself (the list is then
    /// not symmetric in those columns).
    void build(const std::vector<VecD>& position, LocalIndex n_rows, Real radius,
               const std::vector<GlobalId>& sort_by_id = {},
               const std::vector<char>& no_row = {});

    LocalIndex n_rows() const { return static_cast<LocalIndex>(offset.empty() ? 0 : offset.size() - 1); }
    std::int64_t n_pairs() const { return offset.empty() ? 0 : offset.back(); }
    Real radius() const { return radius_; }
    /// Number of positions of the last build (columns range over [0, n_columns)).
    LocalIndex n_columns() const { return n_columns_; }

    /// Per-pair arrays: vectors whose resize does not zero what it adds (every entry is
    /// written after a resize; core/default_init_allocator.hpp).
    template <class T> using PairArray = std::vector<T, DefaultInitAllocator<T>>;

    std::vector<std::int64_t> offset;   ///< size n_rows + 1
    PairArray<LocalIndex> index;        ///< neighbour j
    PairArray<Real> distance;           ///< r_ij
    PairArray<Real> w;                  ///< kernel on r_e (filled by mps::compute_weights)
    PairArray<Real> w_lap;              ///< kernel on r_e,lap (filled by mps::compute_weights)

  private:
    /// One neighbour of the row being sorted by id (scratch for `sort_by_id`).
    struct RowEntry {
        GlobalId id;
        Real distance;
        LocalIndex j;
    };
    void bin_particles(const std::vector<VecD>& position, Real radius);
    void build_rows(const std::vector<VecD>& position, LocalIndex n_rows, Real radius,
                    const std::vector<char>& no_row);
    void sort_rows(const std::vector<GlobalId>& sort_by_id);

    Real radius_ = 0;
    LocalIndex n_columns_ = 0;
    // Scratch reused between builds (no allocation per step once warm).
    std::vector<int> cell_start_, cell_count_, cell_particles_, particle_cell_;
    std::vector<VecD> cell_position_;   ///< positions in cell order (contiguous stencil scans)
    std::vector<RowEntry> row_scratch_;
    CellGrid grid_{};                   ///< grid of the last build
};

} // namespace mpsflow
