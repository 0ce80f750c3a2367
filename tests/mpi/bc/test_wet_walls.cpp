// mark_wet_walls on 1 and 2 ranks (bc/wet_walls.hpp): a wall particle whose only fluid
// neighbour belongs to the other rank is wet, because the neighbour list of its owner runs over
// the ghosts; after a halo forward of the flags every ghost copy agrees with its owner.
//
// Geometry as tests/mpi/time/test_grounding.cpp: l0 = 1, grid [0, 24) x [0, 6) in 3-wide cells,
// slabs (at np 2 rank 0 owns x < 12). List radius 3, r_e,lap 2.1.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <vector>

#include "mpsflow/bc/wet_walls.hpp"
#include "mpsflow/mps/operators.hpp"
#include "mpsflow/parallel/decomposition.hpp"
#include "mpsflow/parallel/halo.hpp"

namespace mpsflow {
namespace {

constexpr Real kListRadius = 3.0;
constexpr Real kRLap = 2.1;

struct Node {
    Real x, y;
    Kind kind;
    GlobalId id;
};

CellGrid grid() { return CellGrid::covering(VecD{{0.0, 0.0}}, VecD{{24.0, 6.0}}, kListRadius); }

int size_of()
{
    int s = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &s);
    return s;
}

TEST(WetWallsParallel, FluidOnTheOtherRankWetsAWallAndGhostsAgree)
{
    // Walls along y = 1 from x = 8 to 16; fluid at (13, 1.5) (rank 1 at np 2) and (2, 2).
    // Wet (distance < 2.1 from (13, 1.5)): x = 11.5 ... 14.5 -> 11.5 (1.58), 12, 12.5, 13, 13.5,
    // 14, 14.5 (1.58); x = 11 is at 2.06 (wet), 10.5 at 2.55 (dry), 15 at 2.06 (wet), 15.5 dry.
    std::vector<Node> nodes;
    GlobalId id = 1;
    for (Real x = 8; x <= 16 + 1e-9; x += 0.5) nodes.push_back({x, 1.0, Kind::wall, id++});
    nodes.push_back({13.0, 1.5, Kind::fluid, id++});
    nodes.push_back({2.0, 2.0, Kind::fluid, id++});
    std::vector<GlobalId> expected;
    for (const Node& n : nodes)
        if (n.kind == Kind::wall && n.x >= 11 - 1e-9 && n.x <= 15 + 1e-9) expected.push_back(n.id);

    const SlabDecomposition decomposition(grid(), size_of());
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (size_of() == 2) {
        ASSERT_EQ(decomposition.owner_of(VecD{{11.0, 1.0}}), 0);
        ASSERT_EQ(decomposition.owner_of(VecD{{13.0, 1.5}}), 1);
    }
    Particles p;
    for (const Node& n : nodes) {
        if (decomposition.owner_of(VecD{{n.x, n.y}}) != rank) continue;
        ParticleRecord r;
        r.position = VecD{{n.x, n.y}};
        r.id = n.id;
        r.kind = n.kind;
        p.push_owned(r);
    }
    Halo halo(MPI_COMM_WORLD);
    halo.build(p, decomposition);
    NeighborList list;
    list.build(p.position, p.n_local(), kListRadius, p.id);
    compute_weights(list, KernelType::standard, kRLap, kRLap);
    mark_wet_walls(list, p);
    halo.forward(p.flags);

    std::vector<GlobalId> mine;
    for (LocalIndex i = 0; i < p.n_local(); ++i)
        if (p.flags[i] & flag::wet) mine.push_back(p.id[i]);
    const int n = static_cast<int>(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(size_of())), displs(counts.size());
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
        displs[r] = total;
        total += counts[r];
    }
    std::vector<GlobalId> all(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), n, MPI_INT64_T, all.data(), counts.data(), displs.data(),
                   MPI_INT64_T, MPI_COMM_WORLD);
    std::sort(all.begin(), all.end());
    EXPECT_EQ(all, expected);
    for (LocalIndex g = p.n_local(); g < p.n_total(); ++g) {
        const bool ghost_wet = p.flags[g] & flag::wet;
        const bool owner_wet = std::binary_search(expected.begin(), expected.end(), p.id[g]);
        EXPECT_EQ(ghost_wet, owner_wet) << "ghost id " << p.id[g];
    }
}

} // namespace
} // namespace mpsflow
