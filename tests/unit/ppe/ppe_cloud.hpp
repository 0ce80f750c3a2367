#pragma once
// Particle clouds for the build_ppe_rows / build_ppe_blocks tests: a jittered lattice with
// unknown, Dirichlet and excluded particles, and a slab of it owned by "this rank" with
// ghost columns on both sides of its rows.
#include <random>
#include <vector>

#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/ppe/ppe_rows.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

namespace mpsflow::test {

constexpr Real kRadius = 3.1;
constexpr Real kC = 0.37;

inline Real weight(Real r) { return r < kRadius && r > 0 ? kRadius / r - 1.0 : 0.0; }

/// A jittered nx x ny lattice; roles: every 7th particle excluded, every 5th Dirichlet, the
/// others unknowns numbered from `first_row` in particle order.
struct Cloud {
    std::vector<VecD> position;
    std::vector<std::int64_t> roles;
    std::int64_t n_unknowns = 0;
    NeighborList list;

    Cloud(int nx, int ny, std::int64_t first_row, unsigned seed)
    {
        std::mt19937 gen(seed);
        std::uniform_real_distribution<Real> jitter(-0.2, 0.2);
        for (int ix = 0; ix < nx; ++ix)
            for (int iy = 0; iy < ny; ++iy) {
                const auto k = position.size();
                position.push_back(VecD{ix + jitter(gen), iy + jitter(gen)});
                roles.push_back(k % 7 == 3 ? kExcluded : k % 5 == 1 ? kDirichlet : 0);
            }
        for (auto& role : roles)
            if (role == 0) role = first_row + n_unknowns++;
        list.build(position, static_cast<LocalIndex>(position.size()), kRadius);
        weigh();
    }
    void weigh()
    {
        list.w_lap.resize(list.distance.size());
        for (std::size_t p = 0; p < list.distance.size(); ++p)
            list.w_lap[p] = weight(list.distance[p]);
    }
};

/// The cloud with columns [lo, hi] of the lattice owned (particles first, ghosts after) and
/// the unknowns numbered ghosts left of the slab, the owned block, ghosts right, so that the
/// rows [first, first + n_rows) of n_global have ghost columns below and above.
struct Slab {
    Cloud cloud;
    LocalIndex n_owned = 0;
    std::int64_t first = 0, n_rows = 0, n_global = 0;

    Slab(int nx, int ny, int lo, int hi, unsigned seed) : cloud(nx, ny, 0, seed)
    {
        std::vector<std::size_t> order;
        for (int pass = 0; pass < 2; ++pass)
            for (std::size_t k = 0; k < cloud.position.size(); ++k) {
                const int ix = static_cast<int>(k) / ny;
                if ((ix >= lo && ix <= hi) == (pass == 0)) order.push_back(k);
            }
        std::vector<VecD> position;
        std::vector<std::int64_t> roles;
        for (std::size_t k : order) {
            position.push_back(cloud.position[k]);
            roles.push_back(cloud.roles[k] >= 0 ? 0 : cloud.roles[k]);
        }
        n_owned = static_cast<LocalIndex>((hi - lo + 1) * ny);
        std::int64_t next = 0;
        for (int side = 0; side < 3; ++side) {
            if (side == 1) first = next;
            for (std::size_t k = 0; k < order.size(); ++k) {
                const int ix = static_cast<int>(order[k]) / ny;
                const int s = ix < lo ? 0 : ix <= hi ? 1 : 2;
                if (s == side && roles[k] >= 0) roles[k] = next++;
            }
        }
        n_global = next;
        for (LocalIndex i = 0; i < n_owned; ++i) n_rows += roles[static_cast<std::size_t>(i)] >= 0;
        cloud.position = position;
        cloud.roles = roles;
        cloud.list.build(cloud.position, n_owned, kRadius);
        cloud.weigh();
    }
};

/// The pattern of blocks `b` of `rows`, as a reference for build_ppe_blocks or the input of
/// sparsify_blocks; off_global null: the off-diagonal columns are global.
template <class Index>
PpePattern<Index> pattern_of(const PpeRows& rows, const PpeBlocks<Index>& b,
                             const Index* off_global)
{
    PpePattern<Index> p;
    p.first_row = rows.first_row;
    p.n_rows = rows.n_rows;
    p.n_global = rows.n_global;
    p.diag_offset = b.diag_offset.data();
    p.diag_column = b.diag_column.data();
    p.off_offset = b.off_offset.data();
    p.off_column = b.off_column.data();
    p.off_global = off_global;
    return p;
}

} // namespace mpsflow::test
