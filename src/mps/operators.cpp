#include "mpsflow/mps/operators.hpp"

#include <algorithm>
#include <cstddef>
#include <string>

#include "mpsflow/core/error.hpp"
#include "mpsflow/core/vector_growth.hpp"
#include "mpsflow/mps/kernel.hpp"

namespace mpsflow {

namespace {

using Size = std::size_t;

template <typename T> void ensure_rows(std::vector<T>& v, LocalIndex n_rows)
{
    if (v.size() < static_cast<Size>(n_rows)) v.resize(static_cast<Size>(n_rows));
}

void check_weights(const NeighborList& list, const char* who)
{
    require(list.w.size() == static_cast<Size>(list.n_pairs()) &&
                list.w_lap.size() == static_cast<Size>(list.n_pairs()),
            std::string(who) + ": kernel weights missing (call compute_weights after build)");
}

void check_columns(const NeighborList& list, Size field_size, const std::vector<char>& use,
                   const char* who)
{
    const auto n = static_cast<Size>(list.n_columns());
    require(field_size >= n, std::string(who) + ": field shorter than the list's columns");
    require(use.empty() || use.size() >= n, std::string(who) + ": use[] shorter than the columns");
}

} // namespace

void compute_weights(NeighborList& list, KernelType type, Real r_e, Real r_lap)
{
    const Real slack = list.radius() * (1.0 + 1e-12);
    require(r_e > 0 && r_lap > 0 && r_e <= slack && r_lap <= slack,
            "compute_weights: radii must be positive and not exceed the list's radius");
    const Size n = list.distance.size();
    resize_for_overwrite(list.w, n);
    resize_for_overwrite(list.w_lap, n);
    const Real* r = list.distance.data();
    Real* w = list.w.data();
    Real* w_lap = list.w_lap.data();
    // One dispatch per call; the inline kernels let the loop vectorise.
    switch (type) {
    case KernelType::standard:
        for (Size k = 0; k < n; ++k) {
            w[k] = standard_weight(r[k], r_e);
            w_lap[k] = standard_weight(r[k], r_lap);
        }
        break;
    case KernelType::wendland:
        for (Size k = 0; k < n; ++k) {
            w[k] = wendland_weight(r[k], r_e);
            w_lap[k] = wendland_weight(r[k], r_lap);
        }
        break;
    }
}

void number_density(const NeighborList& list, std::vector<Real>& pnd, std::vector<Real>& pnd_lap)
{
    check_weights(list, "number_density");
    const LocalIndex rows = list.n_rows();
    ensure_rows(pnd, rows);
    ensure_rows(pnd_lap, rows);
    for (LocalIndex i = 0; i < rows; ++i) {
        const auto b = static_cast<Size>(list.offset[static_cast<Size>(i)]);
        const auto e = static_cast<Size>(list.offset[static_cast<Size>(i) + 1]);
        Real n = 0, n_lap = 0;
        for (Size k = b; k < e; ++k) {
            n += list.w[k];
            n_lap += list.w_lap[k];
        }
        pnd[static_cast<Size>(i)] = n;
        pnd_lap[static_cast<Size>(i)] = n_lap;
    }
}

void gradient(const NeighborList& list, const std::vector<VecD>& position,
              const std::vector<Real>& phi, Real n0, std::vector<VecD>& grad,
              const std::vector<char>& use, const std::vector<char>& rows)
{
    check_weights(list, "gradient");
    check_columns(list, phi.size(), use, "gradient");
    check_columns(list, position.size(), {}, "gradient");
    require(rows.empty() || rows.size() >= static_cast<Size>(list.n_rows()),
            "gradient: rows[] shorter than the list's rows");
    require(n0 > 0, "gradient: n0 must be positive");
    const LocalIndex n_rows = list.n_rows();
    ensure_rows(grad, n_rows);
    const bool all = use.empty();
    const Real coef = kDim / n0;
    std::vector<Size> near; // the row's used entries within r_e, in list order
    for (LocalIndex i = 0; i < n_rows; ++i) {
        if (!rows.empty() && !rows[static_cast<Size>(i)]) {
            grad[static_cast<Size>(i)] = VecD{};
            continue;
        }
        const auto b = static_cast<Size>(list.offset[static_cast<Size>(i)]);
        const auto e = static_cast<Size>(list.offset[static_cast<Size>(i) + 1]);
        // phi'_i: minimum over i and its used neighbours within r_e (w_ij > 0).
        Real phi_min = phi[static_cast<Size>(i)];
        near.clear();
        for (Size k = b; k < e; ++k) {
            const auto j = static_cast<Size>(list.index[k]);
            if (list.w[k] > 0 && (all || use[j])) {
                phi_min = std::min(phi_min, phi[j]);
                near.push_back(k);
            }
        }
        const VecD ri = position[static_cast<Size>(i)];
        VecD g{};
        for (const Size k : near) {
            const auto j = static_cast<Size>(list.index[k]);
            const VecD dx = position[j] - ri;
            const Real r2 = norm2(dx);
            // Coincident particles have no direction: their term is dropped.
            if (r2 > 0) g += dx * ((phi[j] - phi_min) * list.w[k] / r2);
        }
        grad[static_cast<Size>(i)] = g * coef;
    }
}

void laplacian(const NeighborList& list, const std::vector<Real>& phi, Real n0_lap, Real lambda,
               std::vector<Real>& lap, const std::vector<char>& use)
{
    check_weights(list, "laplacian");
    check_columns(list, phi.size(), use, "laplacian");
    require(n0_lap > 0 && lambda > 0, "laplacian: n0_lap and lambda must be positive");
    const LocalIndex rows = list.n_rows();
    ensure_rows(lap, rows);
    const bool all = use.empty();
    const Real coef = 2.0 * kDim / (n0_lap * lambda);
    for (LocalIndex i = 0; i < rows; ++i) {
        const auto b = static_cast<Size>(list.offset[static_cast<Size>(i)]);
        const auto e = static_cast<Size>(list.offset[static_cast<Size>(i) + 1]);
        const Real phi_i = phi[static_cast<Size>(i)];
        Real s = 0;
        for (Size k = b; k < e; ++k) {
            const auto j = static_cast<Size>(list.index[k]);
            if (all || use[j]) s += (phi[j] - phi_i) * list.w_lap[k];
        }
        lap[static_cast<Size>(i)] = s * coef;
    }
}

void laplacian(const NeighborList& list, const std::vector<VecD>& u, Real n0_lap, Real lambda,
               std::vector<VecD>& lap, const std::vector<char>& use)
{
    check_weights(list, "laplacian");
    check_columns(list, u.size(), use, "laplacian");
    require(n0_lap > 0 && lambda > 0, "laplacian: n0_lap and lambda must be positive");
    const LocalIndex rows = list.n_rows();
    ensure_rows(lap, rows);
    const bool all = use.empty();
    const Real coef = 2.0 * kDim / (n0_lap * lambda);
    for (LocalIndex i = 0; i < rows; ++i) {
        const auto b = static_cast<Size>(list.offset[static_cast<Size>(i)]);
        const auto e = static_cast<Size>(list.offset[static_cast<Size>(i) + 1]);
        const VecD u_i = u[static_cast<Size>(i)];
        VecD s{};
        for (Size k = b; k < e; ++k) {
            const auto j = static_cast<Size>(list.index[k]);
            if (all || use[j]) s += (u[j] - u_i) * list.w_lap[k];
        }
        lap[static_cast<Size>(i)] = s * coef;
    }
}

} // namespace mpsflow
