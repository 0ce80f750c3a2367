#include "mpsflow/time/gradient_correction.hpp"

#include "mpsflow/core/error.hpp"

namespace mpsflow {

namespace {

bool wall_within_re(const NeighborList& list, const Particles& p, LocalIndex i)
{
    const auto row = static_cast<std::size_t>(i);
    for (auto k = list.offset[row]; k < list.offset[row + 1]; ++k)
        if (list.w[static_cast<std::size_t>(k)] > 0 &&
            p.kind[static_cast<std::size_t>(list.index[static_cast<std::size_t>(k)])] == Kind::wall)
            return true;
    return false;
}

} // namespace

SymTensor2 moment_matrix(const GradientCorrection& c, const NeighborList& list,
                         const Particles& p, LocalIndex i)
{
    const auto row = static_cast<std::size_t>(i);
    const VecD xi = p.position[row];
    SymTensor2 m;
    for (auto k = list.offset[row]; k < list.offset[row + 1]; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        const Real w = list.w[kk];
        if (!(w > 0))
            continue;
        const auto j = static_cast<std::size_t>(list.index[kk]);
        m.add_direction(p.position[j] - xi, w);
        if (c.columns && p.kind[j] == Kind::wall)
            m += column_moment(c.wall, xi, p.position[j], p.normal[j], p.curvature[j]);
    }
    m *= kDim / c.n0;
    return m;
}

long correct_gradient(const GradientCorrection& c, const NeighborList& list, const Particles& p,
                      std::vector<VecD>& grad)
{
    require(c.n0 > 0, "correct_gradient: n0 must be positive");
    require(grad.size() >= static_cast<std::size_t>(list.n_rows()),
            "correct_gradient: gradient shorter than the list's rows");
    long corrected = 0;
    for (LocalIndex i = 0; i < list.n_rows(); ++i) {
        const auto row = static_cast<std::size_t>(i);
        if (p.kind[row] != Kind::fluid || (p.flags[row] & flag::surface))
            continue;
        if (c.walls_only && !wall_within_re(list, p, i))
            continue;
        const SymTensor2 m = moment_matrix(c, list, p, i);
        if (!(m.min_eigenvalue() >= c.floor) || !(m.determinant() > 0))
            continue;
        grad[row] = m.solve(grad[row]);
        ++corrected;
    }
    return corrected;
}

} // namespace mpsflow
