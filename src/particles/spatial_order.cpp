#include "mpsflow/particles/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

namespace {
static_assert(kDim >= 2 && kDim <= 3, "z_order is for 2-D and 3-D");
constexpr int kBits = 64 / kDim; // bits per coordinate
// One below the largest coordinate, so that no finite position gets the key of non-finite ones.
constexpr std::int64_t kMaxCell = (std::int64_t{1} << kBits) - 2;
} // namespace

std::uint64_t morton_key(const std::array<std::int64_t, kDim>& cell)
{
    std::uint64_t key = 0;
    for (int d = 0; d < kDim; ++d) {
        const auto c = static_cast<std::uint64_t>(std::clamp<std::int64_t>(cell[d], 0, kMaxCell));
        for (int b = 0; b < kBits; ++b)
            key |= ((c >> b) & 1u) << (b * kDim + d);
    }
    return key;
}

std::vector<LocalIndex> z_order(const std::vector<VecD>& position, LocalIndex n, Real cell)
{
    require(n >= 0 && static_cast<std::size_t>(n) <= position.size(),
            "z_order: " + std::to_string(n) + " particles of " + std::to_string(position.size()));
    require(cell > 0 && std::isfinite(cell), "z_order: cell size must be > 0");
    VecD lo{};
    for (int d = 0; d < kDim; ++d) lo[d] = std::numeric_limits<Real>::infinity();
    auto finite = [&](const VecD& x) {
        for (int d = 0; d < kDim; ++d)
            if (!std::isfinite(x[d])) return false;
        return true;
    };
    for (LocalIndex i = 0; i < n; ++i) {
        const VecD& x = position[static_cast<std::size_t>(i)];
        if (!finite(x)) continue;
        for (int d = 0; d < kDim; ++d) lo[d] = std::min(lo[d], x[d]);
    }
    std::vector<std::pair<std::uint64_t, LocalIndex>> keyed(static_cast<std::size_t>(n));
    const Real limit = static_cast<Real>(kMaxCell);
    for (LocalIndex i = 0; i < n; ++i) {
        const VecD& x = position[static_cast<std::size_t>(i)];
        std::uint64_t key = std::numeric_limits<std::uint64_t>::max();
        if (finite(x)) {
            std::array<std::int64_t, kDim> c{};
            for (int d = 0; d < kDim; ++d)
                c[d] = static_cast<std::int64_t>(std::min(std::floor((x[d] - lo[d]) / cell), limit));
            key = morton_key(c);
        }
        keyed[static_cast<std::size_t>(i)] = {key, i};
    }
    std::sort(keyed.begin(), keyed.end()); // ties by index: stable
    std::vector<LocalIndex> order(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
    return order;
}

} // namespace mpsflow
