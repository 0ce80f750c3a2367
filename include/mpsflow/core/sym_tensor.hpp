#pragma once
// A symmetric 2 x 2 tensor: the moment matrices of the gradient correction
// (time/gradient_correction.hpp).
#include <algorithm>
#include <cmath>

#include "mpsflow/core/vec.hpp"

namespace mpsflow {

struct SymTensor2 {
    Real xx = 0, xy = 0, yy = 0;

    SymTensor2& operator+=(const SymTensor2& o)
    {
        xx += o.xx;
        xy += o.xy;
        yy += o.yy;
        return *this;
    }
    SymTensor2& operator*=(Real s)
    {
        xx *= s;
        xy *= s;
        yy *= s;
        return *this;
    }
    /// Adds s e e^T, e = d / |d| (nothing for d = 0).
    void add_direction(const Vec2& d, Real s)
    {
        const Real r2 = norm2(d);
        if (!(r2 > 0)) return;
        const Real f = s / r2;
        xx += f * d[0] * d[0];
        xy += f * d[0] * d[1];
        yy += f * d[1] * d[1];
    }
    Real determinant() const { return xx * yy - xy * xy; }
    /// The smaller eigenvalue.
    Real min_eigenvalue() const
    {
        const Real half_trace = 0.5 * (xx + yy);
        const Real half_gap = std::sqrt(std::max(0.0, 0.25 * (xx - yy) * (xx - yy) + xy * xy));
        return half_trace - half_gap;
    }
    /// M^-1 v; the caller makes sure the determinant is not 0.
    Vec2 solve(const Vec2& v) const
    {
        const Real det = determinant();
        return Vec2{{(yy * v[0] - xy * v[1]) / det, (-xy * v[0] + xx * v[1]) / det}};
    }
};

} // namespace mpsflow
