#include "mpsflow/bc/wall_columns.hpp"

#include <algorithm>
#include <cmath>

#include "mpsflow/geometry/dummy_rows.hpp"
#include "mpsflow/mps/kernel.hpp"

namespace mpsflow {

Real column_weight(Real curvature, Real l0, int k)
{
    if (std::abs(curvature) * l0 >= kCornerAngle - 1e-9)
        return 1.0;
    return std::clamp(1.0 + curvature * k * l0, 0.0, 2.0);
}

MissingPnd column_pnd(const WallColumns& c, const VecD& x, const VecD& wall_position,
                      const VecD& wall_normal, Real wall_curvature)
{
    MissingPnd m;
    for (int k = 1; k <= c.rows; ++k) {
        const VecD d = wall_position - (k * c.l0) * wall_normal;
        const Real r = norm(d - x);
        if (r >= c.r_lap && r >= c.r_e)
            continue;
        const Real weight = column_weight(wall_curvature, c.l0, k);
        m.e += weight * kernel_weight(c.kernel, r, c.r_e);
        m.lap += weight * kernel_weight(c.kernel, r, c.r_lap);
    }
    return m;
}

VecD column_gradient_weights(const WallColumns& c, const VecD& x, const VecD& wall_position,
                             const VecD& wall_normal, Real wall_curvature)
{
    VecD g{};
    for (int k = 1; k <= c.rows; ++k) {
        const VecD dx = wall_position - (k * c.l0) * wall_normal - x;
        const Real r2 = norm2(dx);
        if (!(r2 > 0) || r2 >= c.r_e * c.r_e)
            continue;
        const Real w = kernel_weight(c.kernel, std::sqrt(r2), c.r_e);
        g += dx * (column_weight(wall_curvature, c.l0, k) * w / r2);
    }
    return g;
}

SymTensor2 column_moment(const WallColumns& c, const VecD& x, const VecD& wall_position,
                         const VecD& wall_normal, Real wall_curvature)
{
    SymTensor2 m;
    for (int k = 1; k <= c.rows; ++k) {
        const VecD dx = wall_position - (k * c.l0) * wall_normal - x;
        const Real r2 = norm2(dx);
        if (!(r2 > 0) || r2 >= c.r_e * c.r_e)
            continue;
        m.add_direction(dx, column_weight(wall_curvature, c.l0, k) *
                                kernel_weight(c.kernel, std::sqrt(r2), c.r_e));
    }
    return m;
}

MissingPnd straight_wall_missing_pnd(const WallColumns& c, Real s, Real a)
{
    const VecD x{{a * c.l0, s * c.l0}};
    const VecD normal{{0.0, 1.0}};
    const int reach = static_cast<int>(std::ceil(std::max(c.r_e, c.r_lap) / c.l0)) + 1;
    MissingPnd m;
    const int m0 = static_cast<int>(std::floor(a));
    for (int q = m0 - reach; q <= m0 + reach + 1; ++q) {
        const MissingPnd col = column_pnd(c, x, VecD{{q * c.l0, 0.0}}, normal, 0.0);
        m.e += col.e;
        m.lap += col.lap;
    }
    return m;
}

void missing_wall_pnd(const WallColumns& c, const NeighborList& list, const Particles& p,
                      std::vector<Real>& missing_e, std::vector<Real>& missing_lap)
{
    const LocalIndex n = p.n_local();
    missing_e.assign(static_cast<std::size_t>(n), 0.0);
    missing_lap.assign(static_cast<std::size_t>(n), 0.0);
    for (LocalIndex i = 0; i < n; ++i) {
        const Kind ki = p.kind[i];
        if (ki != Kind::fluid && ki != Kind::wall)
            continue;
        const VecD xi = p.position[i];
        MissingPnd sum;
        if (ki == Kind::wall)
            sum = column_pnd(c, xi, xi, p.normal[i], p.curvature[i]);
        for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
            const LocalIndex j = list.index[k];
            if (p.kind[j] != Kind::wall)
                continue;
            const MissingPnd col = column_pnd(c, xi, p.position[j], p.normal[j], p.curvature[j]);
            sum.e += col.e;
            sum.lap += col.lap;
        }
        missing_e[static_cast<std::size_t>(i)] = sum.e;
        missing_lap[static_cast<std::size_t>(i)] = sum.lap;
    }
}

} // namespace mpsflow
