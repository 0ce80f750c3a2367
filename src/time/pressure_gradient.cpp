#include "mpsflow/time/pressure_gradient.hpp"

#include <algorithm>

#include "mpsflow/core/error.hpp"
#include "mpsflow/mps/operators.hpp"

namespace mpsflow {

namespace {

using Size = std::size_t;

/// P'_i of eq. 3: the minimum over i and its neighbours within r_e.
Real neighbourhood_minimum(const NeighborList& list, const std::vector<Real>& P, LocalIndex i)
{
    Real m = P[static_cast<Size>(i)];
    for (auto k = list.offset[static_cast<Size>(i)]; k < list.offset[static_cast<Size>(i) + 1]; ++k)
        if (list.w[static_cast<Size>(k)] > 0)
            m = std::min(m, P[static_cast<Size>(list.index[static_cast<Size>(k)])]);
    return m;
}

/// Pair coefficient of the conservative form.
Real pair_coefficient(Real pi, Real pj)
{
    return pi + pj - 2.0 * std::min({0.0, pi, pj});
}

void conservative_gradient(const NeighborList& list, const Particles& p, Real n0,
                           std::vector<VecD>& grad)
{
    const Real coef = kDim / n0;
    for (LocalIndex i = 0; i < list.n_rows(); ++i) {
        if (p.kind[static_cast<Size>(i)] != Kind::fluid) {
            grad[static_cast<Size>(i)] = VecD{};
            continue;
        }
        const VecD xi = p.position[static_cast<Size>(i)];
        const Real pi = p.pressure[static_cast<Size>(i)];
        VecD g{};
        for (auto k = list.offset[static_cast<Size>(i)]; k < list.offset[static_cast<Size>(i) + 1];
             ++k) {
            const Real w = list.w[static_cast<Size>(k)];
            if (!(w > 0))
                continue;
            const auto j = static_cast<Size>(list.index[static_cast<Size>(k)]);
            const VecD dx = p.position[j] - xi;
            const Real r2 = norm2(dx);
            if (r2 > 0)
                g += dx * (pair_coefficient(pi, p.pressure[j]) * w / r2);
        }
        grad[static_cast<Size>(i)] = g * coef;
    }
}

void add_columns(const GradientParams& gp, const NeighborList& list, const Particles& p,
                 std::vector<VecD>& grad)
{
    const Real coef = kDim / gp.n0;
    for (LocalIndex i = 0; i < list.n_rows(); ++i) {
        if (p.kind[static_cast<Size>(i)] != Kind::fluid)
            continue;
        const VecD xi = p.position[static_cast<Size>(i)];
        const Real pi = p.pressure[static_cast<Size>(i)];
        const Real p_min =
            gp.form == GradientScheme::original ? neighbourhood_minimum(list, p.pressure, i) : 0.0;
        VecD g{};
        for (auto k = list.offset[static_cast<Size>(i)]; k < list.offset[static_cast<Size>(i) + 1];
             ++k) {
            const auto j = static_cast<Size>(list.index[static_cast<Size>(k)]);
            if (p.kind[j] != Kind::wall || !(list.w[static_cast<Size>(k)] > 0))
                continue;
            const Real pj = p.pressure[j];
            const Real factor =
                gp.form == GradientScheme::original ? pj - p_min : pair_coefficient(pi, pj);
            g += factor *
                 column_gradient_weights(gp.wall, xi, p.position[j], p.normal[j], p.curvature[j]);
        }
        grad[static_cast<Size>(i)] += g * coef;
    }
}

} // namespace

void pressure_gradient(const GradientParams& gp, const NeighborList& list, const Particles& p,
                       std::vector<VecD>& grad)
{
    require(gp.n0 > 0, "pressure_gradient: n0 must be positive");
    if (gp.form == GradientScheme::original) {
        std::vector<char> fluid(static_cast<Size>(list.n_rows()));
        for (LocalIndex i = 0; i < list.n_rows(); ++i)
            fluid[static_cast<Size>(i)] = p.kind[static_cast<Size>(i)] == Kind::fluid;
        gradient(list, p.position, p.pressure, gp.n0, grad, {}, fluid);
    } else {
        require(p.pressure.size() >= static_cast<Size>(list.n_columns()) &&
                    p.position.size() >= static_cast<Size>(list.n_columns()),
                "pressure_gradient: fields shorter than the list's columns");
        if (grad.size() < static_cast<Size>(list.n_rows()))
            grad.resize(static_cast<Size>(list.n_rows()));
        conservative_gradient(list, p, gp.n0, grad);
    }
    if (gp.columns)
        add_columns(gp, list, p, grad);
}

} // namespace mpsflow
