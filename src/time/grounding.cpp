#include "mpsflow/time/grounding.hpp"

#include <mpi.h>
#include <algorithm>
#include <limits>
#include <numeric>

#include "mpsflow/core/log.hpp"

namespace mpsflow {

namespace {

class UnionFind {
  public:
    explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    std::size_t find(std::size_t i)
    {
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    }
    /// Joins the group of b to the group whose root is `root`; returns the joined root.
    std::size_t join_root(std::size_t root, std::size_t b)
    {
        b = find(b);
        if (b == root) return root;
        const std::size_t low = std::min(root, b);
        parent_[std::max(root, b)] = low;
        return low;
    }

  private:
    std::vector<std::size_t> parent_;
};

} // namespace

std::vector<LocalIndex> find_pins(const NeighborList& list, const Halo& halo, LocalIndex n_local,
                                  const std::vector<std::uint8_t>& active,
                                  const std::vector<std::uint8_t>& dirichlet,
                                  const std::vector<GlobalId>& id)
{
    const auto n = static_cast<std::size_t>(n_local);
    UnionFind groups(n);
    std::vector<std::uint8_t> grounded_root(n, 0);
    // The list is symmetric among owned particles: each owned pair is joined once, from the
    // row of its lower index.
    // i's root is found once per row and carried along its joins.
    for (LocalIndex i = 0; i < n_local; ++i) {
        if (!active[i]) continue;
        std::size_t root = groups.find(static_cast<std::size_t>(i));
        for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
            const LocalIndex j = list.index[k];
            if (j > i && j < n_local && active[j] && list.w_lap[k] > 0)
                root = groups.join_root(root, static_cast<std::size_t>(j));
        }
    }
    // A row whose group is already grounded need not look for a Dirichlet neighbour.
    for (LocalIndex i = 0; i < n_local; ++i) {
        if (!active[i]) continue;
        const std::size_t root = groups.find(static_cast<std::size_t>(i));
        if (grounded_root[root]) continue;
        for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
            if (list.w_lap[k] > 0 && dirichlet[list.index[k]]) {
                grounded_root[root] = 1;
                break;
            }
        }
    }
    // Join across ranks: a group is grounded if a ghost neighbour's group is.
    std::vector<std::uint8_t> grounded(active.size(), 0);
    const int max_rounds = 4 * world_size() + 16;
    for (int round = 0; round < max_rounds; ++round) {
        for (LocalIndex i = 0; i < n_local; ++i)
            grounded[i] = active[i] ? grounded_root[groups.find(i)] : 0;
        if (world_size() == 1) break;
        std::vector<std::uint8_t> field = grounded;
        halo.forward(field);
        int changed = 0;
        for (LocalIndex i = 0; i < n_local; ++i) {
            if (!active[i] || grounded_root[groups.find(i)]) continue;
            for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
                const LocalIndex j = list.index[k];
                if (j >= n_local && list.w_lap[k] > 0 && active[j] && field[j]) {
                    grounded_root[groups.find(i)] = 1;
                    changed = 1;
                    break;
                }
            }
        }
        int any = 0;
        MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, halo.comm());
        if (!any) break;
        if (round == max_rounds - 1) log_warning("grounding: group propagation did not settle");
    }
    // One pin per ungrounded group, across ranks: the member with the group's smallest id.
    // Each rank-local piece starts from its own smallest id; pieces joined through ghosts
    // exchange their minimum until no rank changes its answer.
    constexpr GlobalId none = std::numeric_limits<GlobalId>::max();
    std::vector<GlobalId> group_min(n, none);
    for (LocalIndex i = 0; i < n_local; ++i) {
        if (!active[i]) continue;
        const std::size_t root = groups.find(i);
        if (!grounded_root[root]) group_min[root] = std::min(group_min[root], id[i]);
    }
    std::vector<std::int64_t> value(active.size(), none);
    for (int round = 0; round < max_rounds && world_size() > 1; ++round) {
        for (LocalIndex i = 0; i < n_local; ++i)
            value[i] = active[i] ? group_min[groups.find(i)] : none;
        halo.forward(value);
        int changed = 0;
        for (LocalIndex i = 0; i < n_local; ++i) {
            if (!active[i]) continue;
            GlobalId& m = group_min[groups.find(i)];
            if (m == none) continue;
            for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
                const LocalIndex j = list.index[k];
                if (j >= n_local && list.w_lap[k] > 0 && active[j] && value[j] < m) {
                    m = value[j];
                    changed = 1;
                }
            }
        }
        int any = 0;
        MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, halo.comm());
        if (!any) break;
    }
    std::vector<LocalIndex> pins;
    for (LocalIndex i = 0; i < n_local; ++i)
        if (active[i] && group_min[groups.find(i)] == id[i]) pins.push_back(i);
    return pins;
}

} // namespace mpsflow
