#pragma once
// Growing the large per-step arrays (matrix rows, kernel weights) without doubling them.
//
// std::vector::resize beyond the capacity allocates max(2 size, n): an array that grows by a
// few entries from one step to the next ends up with up to twice the memory it needs, and
// while it is copied the old and the new buffer are both alive (up to three times). For arrays
// the caller overwrites completely, resize_for_overwrite frees the old buffer first and keeps
// 1/16 of headroom, so a slowly growing array reallocates rarely and holds at most 1.07 times
// its size (issue 6, memory per particle; docs/performance.md).
#include <cstddef>
#include <vector>

namespace mpsflow {

/// v.size() becomes n; its contents are unspecified afterwards (the caller writes them all).
template <class T, class A> void resize_for_overwrite(std::vector<T, A>& v, std::size_t n)
{
    if (n > v.capacity()) {
        std::vector<T, A>().swap(v); // the old buffer goes before the new one comes
        v.reserve(n + n / 16);
    }
    v.resize(n);
}

} // namespace mpsflow
