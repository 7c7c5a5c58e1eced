// SPDX-License-Identifier: MIT
#include "core/engine/heap_reuse.h"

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

} // namespace motioncuts
