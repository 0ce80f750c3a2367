#pragma once
// A manufactured PPE problem on a jittered nx x ny lattice (spacing 1) for the ppe MPI tests.
//
// Particle g = ix * ny + iy sits at (ix, iy) plus a deterministic jitter. The top row is
// Dirichlet (P = 0), a scattered set of particles is excluded, every other particle is an
// unknown. Rank r owns the columns [column_begin[r], column_begin[r + 1]) and holds as ghosts
// the columns within the halo width on either side. Roles are numbered with number_rows()
// and forwarded to ghosts through an MPI_Allgatherv of (id, role). The neighbour CSR is built
// over owned + ghost particles, the reference right-hand side b = A P* directly from the
// global particle set with the formula of pressure_solver.hpp, independently of the CSR.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

namespace mpsflow::test {

struct LatticeSpec {
    int nx = 30;
    int ny = 30;
    Real radius = 3.1;          ///< r_e,lap (and the neighbour-list radius)
    Real pattern_radius = 0;    ///< if > 0, w_lap is zero beyond it (pattern shrinks)
    int pattern_columns = 0;    ///< if > 0, pattern_radius holds only for pairs in columns
                                ///< ix < pattern_columns (one rank's rows change)
    Real jitter = 0.1;          ///< position perturbation amplitude
    Real coefficient = 0.37;    ///< c
    Real k = 0;                 ///< diag_extra for every owned particle
    int exclude_modulus = 23;   ///< particle excluded when (7 ix + 13 iy) % m == 0; 0 = none
    std::vector<int> column_begin; ///< per rank + 1; empty = even split
};

/// The largest v over the ranks of MPI_COMM_WORLD.
inline Real global_max(Real v)
{
    Real out = 0;
    MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

/// Standard MPS kernel r_e / r - 1 (zero beyond r_e).
inline Real kernel(Real r, Real r_e) { return r < r_e ? r_e / r - 1.0 : 0.0; }

inline Real exact_pressure(const VecD& x)
{
    return 1.0 + 0.5 * std::sin(0.3 * x[0] + 0.1) * std::cos(0.2 * x[1]) + 0.01 * x[0] * x[1];
}

class LatticeProblem {
  public:
    LatticeProblem(MPI_Comm comm, LatticeSpec spec) : spec_(std::move(spec))
    {
        MPI_Comm_rank(comm, &rank_);
        MPI_Comm_size(comm, &n_ranks_);
        if (spec_.column_begin.empty())
            for (int r = 0; r <= n_ranks_; ++r)
                spec_.column_begin.push_back(static_cast<int>(
                    static_cast<long>(spec_.nx) * r / n_ranks_));
        make_global();
        make_local();
        number_and_forward(comm);
        build_list();
        make_rhs();
    }

    const LatticeSpec& spec() const { return spec_; }
    /// w_lap of the pair of lattice particles g, h at distance r.
    Real weight(std::int64_t g, std::int64_t h, Real r) const
    {
        const bool cut = spec_.pattern_columns <= 0 ||
                         (g / spec_.ny < spec_.pattern_columns && h / spec_.ny < spec_.pattern_columns);
        if (spec_.pattern_radius > 0 && r >= spec_.pattern_radius && cut) return 0.0;
        return kernel(r, spec_.radius);
    }

    int nx() const { return spec_.nx; }
    int ny() const { return spec_.ny; }
    std::int64_t n_global_particles() const { return std::int64_t{spec_.nx} * spec_.ny; }

    // Global data (every rank holds all of it).
    std::vector<VecD> global_position;
    std::vector<std::int64_t> global_category; ///< 0 unknown, kDirichlet, kExcluded
    std::vector<std::int64_t> global_role;     ///< after numbering

    // Local data: owned particles first, then ghosts.
    std::vector<std::int64_t> id;
    LocalIndex n_owned = 0;
    NeighborList list;
    std::vector<std::int64_t> roles;
    std::int64_t n_rows_local = 0;
    std::vector<Real> exact;       ///< P* per owned particle (0 where not an unknown)
    std::vector<Real> rhs;         ///< b = A P* per owned particle
    std::vector<Real> diag_extra;  ///< k per owned particle

    /// Max over the owned unknowns of |P - P*| (this rank only).
    Real max_error(const std::vector<Real>& pressure) const
    {
        Real e = 0;
        for (LocalIndex i = 0; i < n_owned; ++i)
            if (roles[static_cast<std::size_t>(i)] >= 0)
                e = std::max(e, std::abs(pressure[static_cast<std::size_t>(i)] -
                                         exact[static_cast<std::size_t>(i)]));
        return e;
    }

    /// Stored entries of A over all ranks, counted from the global particle set.
    double expected_nonzeros() const
    {
        double count = 0;
        for (std::int64_t g = 0; g < n_global_particles(); ++g) {
            if (global_category[static_cast<std::size_t>(g)] != 0) continue;
            count += 1;
            for_each_neighbour(g, [&](std::int64_t h, Real r) {
                if (global_category[static_cast<std::size_t>(h)] == 0 && weight(g, h, r) != 0)
                    count += 1;
            });
        }
        return count;
    }

  private:
    int halo_columns() const
    {
        return static_cast<int>(std::ceil(spec_.radius + 2 * spec_.jitter));
    }

    /// f(h, r_gh) for every particle h != g within the radius (global, lattice window).
    template <class F> void for_each_neighbour(std::int64_t g, F&& f) const
    {
        const int ix = static_cast<int>(g / spec_.ny), iy = static_cast<int>(g % spec_.ny);
        const int w = halo_columns();
        for (int jx = std::max(0, ix - w); jx <= std::min(spec_.nx - 1, ix + w); ++jx)
            for (int jy = std::max(0, iy - w); jy <= std::min(spec_.ny - 1, iy + w); ++jy) {
                const std::int64_t h = std::int64_t{jx} * spec_.ny + jy;
                if (h == g) continue;
                const Real r = norm(global_position[static_cast<std::size_t>(h)] -
                                    global_position[static_cast<std::size_t>(g)]);
                if (r < spec_.radius) f(h, r);
            }
    }

    void make_global()
    {
        const std::int64_t n = n_global_particles();
        global_position.resize(static_cast<std::size_t>(n));
        global_category.resize(static_cast<std::size_t>(n));
        for (int ix = 0; ix < spec_.nx; ++ix)
            for (int iy = 0; iy < spec_.ny; ++iy) {
                const std::int64_t g = std::int64_t{ix} * spec_.ny + iy;
                const Real a = std::sin(12.9898 * static_cast<Real>(g) + 1.0);
                const Real b = std::cos(78.233 * static_cast<Real>(g) + 2.0);
                global_position[static_cast<std::size_t>(g)] =
                    VecD{{ix + spec_.jitter * a, iy + spec_.jitter * b}};
                std::int64_t category = 0;
                const int m = spec_.exclude_modulus;
                if (iy == spec_.ny - 1) category = kDirichlet;
                else if (m > 0 && (7 * ix + 13 * iy) % m == 0) category = kExcluded;
                global_category[static_cast<std::size_t>(g)] = category;
            }
    }

    void make_local()
    {
        const int c0 = spec_.column_begin[static_cast<std::size_t>(rank_)];
        const int c1 = spec_.column_begin[static_cast<std::size_t>(rank_) + 1];
        const auto lattice_id = [&](int ix, int iy) { return std::int64_t{ix} * spec_.ny + iy; };
        for (int ix = c0; ix < c1; ++ix)
            for (int iy = 0; iy < spec_.ny; ++iy) id.push_back(lattice_id(ix, iy));
        n_owned = static_cast<LocalIndex>(id.size());
        if (c1 > c0) { // ghosts: right side first, then left, to mix up the order
            const int w = halo_columns();
            for (int ix = c1; ix < std::min(spec_.nx, c1 + w); ++ix)
                for (int iy = spec_.ny - 1; iy >= 0; --iy) id.push_back(lattice_id(ix, iy));
            for (int ix = std::max(0, c0 - w); ix < c0; ++ix)
                for (int iy = 0; iy < spec_.ny; ++iy) id.push_back(lattice_id(ix, iy));
        }
    }

    void number_and_forward(MPI_Comm comm)
    {
        const auto n = static_cast<std::size_t>(n_owned);
        std::vector<char> active(n);
        roles.assign(id.size(), kDirichlet);
        for (std::size_t i = 0; i < n; ++i) {
            const std::int64_t category = global_category[static_cast<std::size_t>(id[i])];
            active[i] = category == 0;
            roles[i] = category == 0 ? kDirichlet : category;
        }
        n_rows_local = number_rows(comm, active, roles);

        // Forward roles to ghosts via the global map (a stand-in for Halo::forward).
        std::vector<std::int64_t> mine;
        for (std::size_t i = 0; i < n; ++i) {
            mine.push_back(id[i]);
            mine.push_back(roles[i]);
        }
        int count = static_cast<int>(mine.size());
        const auto n_ranks = static_cast<std::size_t>(n_ranks_);
        std::vector<int> counts(n_ranks), displs(n_ranks + 1, 0);
        MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
        for (std::size_t r = 0; r < n_ranks; ++r) displs[r + 1] = displs[r] + counts[r];
        std::vector<std::int64_t> all(static_cast<std::size_t>(displs.back()));
        MPI_Allgatherv(mine.data(), count, MPI_INT64_T, all.data(), counts.data(), displs.data(),
                       MPI_INT64_T, comm);
        global_role.assign(static_cast<std::size_t>(n_global_particles()), kExcluded - 1);
        for (std::size_t k = 0; k + 1 < all.size(); k += 2)
            global_role[static_cast<std::size_t>(all[k])] = all[k + 1];
        for (std::size_t i = static_cast<std::size_t>(n_owned); i < id.size(); ++i)
            roles[i] = global_role[static_cast<std::size_t>(id[i])];
    }

    void build_list()
    {
        // Local lookup: lattice index -> local index.
        std::vector<LocalIndex> local_of(static_cast<std::size_t>(n_global_particles()), -1);
        for (std::size_t i = 0; i < id.size(); ++i)
            local_of[static_cast<std::size_t>(id[i])] = static_cast<LocalIndex>(i);
        list.offset.assign(1, 0);
        list.index.clear();
        list.distance.clear();
        list.w.clear();
        list.w_lap.clear();
        for (LocalIndex i = 0; i < n_owned; ++i) {
            const std::int64_t g = id[static_cast<std::size_t>(i)];
            for_each_neighbour(g, [&](std::int64_t h, Real r) {
                const LocalIndex j = local_of[static_cast<std::size_t>(h)];
                if (j < 0) return; // cannot happen when the halo is wide enough
                list.index.push_back(j);
                list.distance.push_back(r);
                list.w.push_back(kernel(r, 2.1));
                list.w_lap.push_back(weight(g, h, r));
            });
            list.offset.push_back(static_cast<std::int64_t>(list.index.size()));
        }
    }

    void make_rhs()
    {
        const Real c = spec_.coefficient;
        exact.assign(static_cast<std::size_t>(n_owned), 0.0);
        rhs.assign(static_cast<std::size_t>(n_owned), 0.0);
        diag_extra.assign(static_cast<std::size_t>(n_owned), spec_.k);
        auto p_star = [&](std::int64_t g) {
            return global_category[static_cast<std::size_t>(g)] == 0
                       ? exact_pressure(global_position[static_cast<std::size_t>(g)])
                       : 0.0;
        };
        for (LocalIndex i = 0; i < n_owned; ++i) {
            const std::int64_t g = id[static_cast<std::size_t>(i)];
            if (global_category[static_cast<std::size_t>(g)] != 0) continue;
            const Real pi = p_star(g);
            Real sum = 0;
            for_each_neighbour(g, [&](std::int64_t h, Real r) {
                if (global_category[static_cast<std::size_t>(h)] == kExcluded) return;
                sum += weight(g, h, r) * (pi - p_star(h));
            });
            exact[static_cast<std::size_t>(i)] = pi;
            rhs[static_cast<std::size_t>(i)] = c * sum + spec_.k * pi;
        }
    }

    LatticeSpec spec_;
    int rank_ = 0;
    int n_ranks_ = 1;
};

} // namespace mpsflow::test
