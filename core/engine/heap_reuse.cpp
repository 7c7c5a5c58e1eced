// SPDX-License-Identifier: MIT
#include "core/engine/heap_reuse.h"

#include <cstddef>
#include <cstdlib> // defines __GLIBC__ (via <features.h>) before it is tested

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace motioncuts {

void reuseFreedHeapMemory()
{
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, int(kKeptBlockBytes));
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

void releaseFreeHeapHoles()
{
#if defined(__GLIBC__)
    // malloc_trim releases the page-aligned inside of every free block, then trims the top
    // down to `pad`: a pad no heap reaches leaves the top alone.
    malloc_trim(std::size_t(-1) / 2);
#endif
}

} // namespace motioncuts
