#include "mpsflow/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

namespace {

/// Bounding box of the finite positions (a point at the origin if there are none).
void bounding_box(const std::vector<VecD>& position, VecD& lo, VecD& hi)
{
    for (int d = 0; d < kDim; ++d) {
        lo[d] = std::numeric_limits<Real>::max();
        hi[d] = std::numeric_limits<Real>::lowest();
    }
    bool any = false;
    for (const VecD& p : position) {
        bool finite = true;
        for (int d = 0; d < kDim; ++d) finite = finite && std::isfinite(p[d]);
        if (!finite) continue;
        any = true;
        for (int d = 0; d < kDim; ++d) {
            lo[d] = std::min(lo[d], p[d]);
            hi[d] = std::max(hi[d], p[d]);
        }
    }
    if (!any) lo = hi = VecD{};
}

/// Cells per radius: cells of side radius / kReach, searched kReach cells either side. Smaller
/// cells than the radius cut the candidates scanned per row from (3 r)^2 to (2.5 r)^2 in 2-D
/// (about 30 % fewer distance tests), at the price of 5 instead of 3 stencil lines.
constexpr int kReach = 2;
constexpr int kStencilWidth = 2 * kReach + 1;

/// Cell side: radius / kReach, unless that would give far more cells than particles (a
/// stray particle far away); then larger cells, which keeps the search exact and the memory
/// bounded.
Real cell_side(const VecD& lo, const VecD& hi, Real radius, std::size_t n_total)
{
    const Real side = radius / kReach;
    const Real max_cells = 4.0 * static_cast<Real>(n_total) + 64.0;
    Real cells = 1;
    for (int d = 0; d < kDim; ++d) cells *= std::max((hi[d] - lo[d]) / side, 1.0) + 1.0;
    if (cells <= max_cells) return side;
    return side * std::pow(cells / max_cells, 1.0 / kDim) * (1.0 + 1e-9);
}

/// Lines of the stencil that are contiguous in the cell order: kStencilWidth^(d-1).
constexpr int kStencilLines = [] {
    int n = 1;
    for (int d = 1; d < kDim; ++d) n *= kStencilWidth;
    return n;
}();
using StencilRanges = std::array<std::pair<int, int>, kStencilLines>;

/// Ranges [begin, end) of cell-ordered particle slots in the stencil around `cell` (kReach
/// cells either side per axis). Cells are linear in x first, so the cells along x of each
/// stencil line form one range.
/// Returns the number of ranges; adds their total length to n_candidates.
int stencil_ranges(const CellGrid& grid, const std::vector<int>& cell_start, int cell,
                   StencilRanges& ranges, std::size_t& n_candidates)
{
    const auto& dims = grid.dims;
    std::array<int, kDim> c{};
    for (int d = 0; d < kDim; ++d) {
        c[static_cast<std::size_t>(d)] = cell % dims[static_cast<std::size_t>(d)];
        cell /= dims[static_cast<std::size_t>(d)];
    }
    const int x_lo = std::max(c[0] - kReach, 0);
    const int x_hi = std::min(c[0] + kReach, dims[0] - 1);
    int n_ranges = 0;
    for (int line = 0; line < kStencilLines; ++line) {
        // Offsets -kReach..kReach along axes 1..d-1, encoded in base kStencilWidth.
        int base = 0, stride = dims[0], code = line;
        bool inside = true;
        for (int d = 1; d < kDim; ++d) {
            const auto k = static_cast<std::size_t>(d);
            const int cd = c[k] + code % kStencilWidth - kReach;
            code /= kStencilWidth;
            inside = inside && cd >= 0 && cd < dims[k];
            base += cd * stride;
            stride *= dims[k];
        }
        if (!inside) continue;
        const int begin = cell_start[static_cast<std::size_t>(base + x_lo)];
        const int end = cell_start[static_cast<std::size_t>(base + x_hi + 1)];
        ranges[static_cast<std::size_t>(n_ranges++)] = {begin, end};
        n_candidates += static_cast<std::size_t>(end - begin);
    }
    return n_ranges;
}

} // namespace

void NeighborList::build(const std::vector<VecD>& position, LocalIndex n_rows, Real radius,
                         const std::vector<GlobalId>& sort_by_id, const std::vector<char>& no_row)
{
    require(radius > 0 && std::isfinite(radius), "NeighborList::build: radius must be positive");
    require(n_rows >= 0 && static_cast<std::size_t>(n_rows) <= position.size(),
            "NeighborList::build: n_rows exceeds the number of positions");
    require(position.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max() / 2),
            "NeighborList::build: too many particles for 32-bit local indices");
    require(sort_by_id.empty() || sort_by_id.size() >= position.size(),
            "NeighborList::build: sort_by_id shorter than positions");
    require(no_row.empty() || no_row.size() >= static_cast<std::size_t>(n_rows),
            "NeighborList::build: no_row shorter than the rows");
    radius_ = radius;
    n_columns_ = static_cast<LocalIndex>(position.size());
    bin_particles(position, radius);
    build_rows(position, n_rows, radius, no_row);
    if (!sort_by_id.empty()) sort_rows(sort_by_id);
    w.clear();
    w_lap.clear();
}

// Counting sort of all particles into the cells of a grid over their bounding box.
void NeighborList::bin_particles(const std::vector<VecD>& position, Real radius)
{
    VecD lo, hi;
    bounding_box(position, lo, hi);
    grid_ = CellGrid::covering(lo, hi, cell_side(lo, hi, radius, position.size()));
    const auto n_cells = static_cast<std::size_t>(grid_.n_cells());
    const std::size_t n_total = position.size();

    particle_cell_.resize(n_total);
    cell_count_.assign(n_cells, 0);
    for (std::size_t p = 0; p < n_total; ++p) {
        const int c = grid_.cell_of(position[p]);
        particle_cell_[p] = c;
        ++cell_count_[static_cast<std::size_t>(c)];
    }
    cell_start_.resize(n_cells + 1);
    int sum = 0;
    for (std::size_t c = 0; c < n_cells; ++c) {
        cell_start_[c] = sum;
        sum += cell_count_[c];
    }
    cell_start_[n_cells] = sum;
    // Reuse cell_count_ as the fill cursor; particles stay in index order within a cell.
    std::copy(cell_start_.begin(), cell_start_.end() - 1, cell_count_.begin());
    cell_particles_.resize(n_total);
    cell_position_.resize(n_total);
    for (std::size_t p = 0; p < n_total; ++p) {
        const auto slot = static_cast<std::size_t>(cell_count_[static_cast<std::size_t>(particle_cell_[p])]++);
        cell_particles_[slot] = static_cast<int>(p);
        cell_position_[slot] = position[p];
    }
}

// One CSR row per particle in [0, n_rows): scan the stencil of its cell. Every candidate is
// written at the cursor and the cursor advances only if it is accepted (branch-free: acceptance
// is unpredictable); square roots are taken in one pass at the end.
void NeighborList::build_rows(const std::vector<VecD>& position, LocalIndex n_rows, Real radius,
                              const std::vector<char>& no_row)
{
    const Real r2_max = radius * radius;
    offset.resize(static_cast<std::size_t>(n_rows) + 1);
    offset[0] = 0;
    std::size_t cursor = 0;
    StencilRanges ranges{};
    for (LocalIndex i = 0; i < n_rows; ++i) {
        if (!no_row.empty() && no_row[static_cast<std::size_t>(i)]) {
            offset[static_cast<std::size_t>(i) + 1] = static_cast<std::int64_t>(cursor);
            continue;
        }
        std::size_t n_candidates = 0;
        const int n_ranges = stencil_ranges(grid_, cell_start_, particle_cell_[static_cast<std::size_t>(i)],
                                            ranges, n_candidates);
        if (cursor + n_candidates > index.size()) {
            // Grows geometrically; within the retained capacity this does not allocate.
            const std::size_t size = std::max(cursor + n_candidates, index.size() + index.size() / 2);
            index.resize(size);
            distance.resize(size);
        }
        const VecD pi = position[static_cast<std::size_t>(i)];
        LocalIndex* out_j = index.data();
        Real* out_r2 = distance.data();
        for (int q = 0; q < n_ranges; ++q) {
            const auto [begin, end] = ranges[static_cast<std::size_t>(q)];
            for (int s = begin; s < end; ++s) {
                const Real r2 = norm2(cell_position_[static_cast<std::size_t>(s)] - pi);
                const int j = cell_particles_[static_cast<std::size_t>(s)];
                out_j[cursor] = j;
                out_r2[cursor] = r2;
                cursor += static_cast<std::size_t>((r2 < r2_max) & (j != i));
            }
        }
        offset[static_cast<std::size_t>(i) + 1] = static_cast<std::int64_t>(cursor);
    }
    index.resize(cursor);
    distance.resize(cursor);
    for (Real& r : distance) r = std::sqrt(r);
}

void NeighborList::sort_rows(const std::vector<GlobalId>& sort_by_id)
{
    const LocalIndex rows = n_rows();
    for (LocalIndex i = 0; i < rows; ++i) {
        const auto b = static_cast<std::size_t>(offset[static_cast<std::size_t>(i)]);
        const auto e = static_cast<std::size_t>(offset[static_cast<std::size_t>(i) + 1]);
        row_scratch_.clear();
        for (std::size_t k = b; k < e; ++k)
            row_scratch_.push_back({sort_by_id[static_cast<std::size_t>(index[k])], distance[k], index[k]});
        std::sort(row_scratch_.begin(), row_scratch_.end(), [](const RowEntry& x, const RowEntry& y) {
            if (x.id != y.id) return x.id < y.id;
            if (x.distance != y.distance) return x.distance < y.distance;
            return x.j < y.j;
        });
        for (std::size_t k = b; k < e; ++k) {
            index[k] = row_scratch_[k - b].j;
            distance[k] = row_scratch_[k - b].distance;
        }
    }
}

} // namespace mpsflow
