#pragma once
// An allocator whose value-less construct() default-initialises: std::vector<T, it>::resize(n)
// then leaves new trivially constructible elements unwritten instead of zeroing them. For the
// per-step arrays that are overwritten completely after they grow (the neighbour list's
// entries and kernel weights): zeroing them first moved their whole size through memory once
// more per step (a 1.4 % `memset` in the profile of docs/performance.md).
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace mpsflow {

template <class T, class Base = std::allocator<T>> class DefaultInitAllocator : public Base {
  public:
    template <class U> struct rebind {
        using other =
            DefaultInitAllocator<U, typename std::allocator_traits<Base>::template rebind_alloc<U>>;
    };
    using Base::Base;

    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>)
    {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args> void construct(U* p, Args&&... args)
    {
        std::allocator_traits<Base>::construct(static_cast<Base&>(*this), p,
                                               std::forward<Args>(args)...);
    }
};

} // namespace mpsflow
