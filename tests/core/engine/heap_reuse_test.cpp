// SPDX-License-Identifier: MIT
#include "core/engine/heap_reuse.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace motioncuts {
namespace {

#if defined(__GLIBC__)
TEST(HeapReuse, AFreedBlockOfAFewMegabytesStaysInTheHeap)
{
    // glibc's default maps a block of this size on its own (and unmaps it when freed), so every
    // run would fault its pages in again; after reuseFreedHeapMemory it comes from the heap.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    GTEST_SKIP() << "a sanitizer's allocator replaces glibc's: mallopt and mallinfo2 say nothing about it";
#endif
    constexpr std::size_t kBytes = std::size_t(24) << 20;
    reuseFreedHeapMemory();
    const std::size_t mappedBefore = mallinfo2().hblkhd;
    void* block = std::malloc(kBytes);
    ASSERT_NE(block, nullptr);
    std::memset(block, 1, kBytes);
    asm volatile("" : : "r"(block) : "memory"); // the compiler may not drop the block as unused
    EXPECT_EQ(mallinfo2().hblkhd, mappedBefore) << "the block was mapped on its own";
    std::free(block);
    // Freed, it is kept for the next run rather than returned to the kernel.
    EXPECT_GE(mallinfo2().fordblks, kBytes);
}
#endif

} // namespace
} // namespace motioncuts
