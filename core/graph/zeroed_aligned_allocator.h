// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace motioncuts {

/// Allocator for big numeric arrays of trivial T: memory comes from calloc (already zero, so
/// fresh pages are zeroed by the kernel when first touched, not written twice), or from malloc
/// for a caller that writes every element first, aligned to 64 bytes (a cache line, the widest
/// SIMD packet), and default construction writes nothing.
///
/// Why: W at 120 fps is 84 MB. Zero-filling it on allocation touched every page up front and
/// streamed 84 MB through the cache before the values were written (86_01, sigma change at 120
/// fps: ~85 -> ~67 ms); and SIMD loops peel a row's unaligned head by its address, so rows must
/// sit at the same offsets in every allocation for results to be reproducible.
template <typename T>
class ZeroedAlignedAllocator {
public:
    using value_type = T;
    static constexpr std::size_t kAlignment = 64;

    ZeroedAlignedAllocator() = default;
    /// `zeroed` false: malloc instead of calloc, for a caller that writes every element
    /// before reading it (calloc must clear a reused heap block, a pass over all of it).
    explicit ZeroedAlignedAllocator(bool zeroed) noexcept : m_zeroed(zeroed) {}
    template <typename U>
    ZeroedAlignedAllocator(const ZeroedAlignedAllocator<U>& other) noexcept : m_zeroed(other.zeroed()) {}

    bool zeroed() const noexcept { return m_zeroed; }

    T* allocate(std::size_t count)
    {
        if (count > (SIZE_MAX - kAlignment - sizeof(void*)) / sizeof(T))
            throw std::bad_array_new_length();
        const std::size_t bytes = count * sizeof(T) + kAlignment + sizeof(void*);
        void* raw = m_zeroed ? std::calloc(1, bytes) : std::malloc(bytes);
        if (!raw)
            throw std::bad_alloc();
        // The raw pointer is kept just below the aligned block, for deallocate.
        const auto start = reinterpret_cast<std::uintptr_t>(raw) + sizeof(void*);
        const auto aligned = (start + kAlignment - 1) & ~std::uintptr_t(kAlignment - 1);
        reinterpret_cast<void**>(aligned)[-1] = raw;
        return reinterpret_cast<T*>(aligned);
    }
    void deallocate(T* p, std::size_t) noexcept
    {
        if (p)
            std::free(reinterpret_cast<void**>(p)[-1]);
    }

    /// Value-initialisation (vector::resize) leaves calloc's zeros (or malloc's bytes) as they are.
    template <typename U>
    void construct(U* p) noexcept
    {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
    }

    // Any instance frees what any other allocated (both use free): they compare equal.
    template <typename U>
    bool operator==(const ZeroedAlignedAllocator<U>&) const noexcept { return true; }

private:
    bool m_zeroed = true;
};

} // namespace motioncuts
