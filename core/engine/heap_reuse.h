// SPDX-License-Identifier: MIT
#pragma once

namespace motioncuts {

/// Call once at the start of a process that runs many segmentations (the editor, `batch`,
/// `library`, the evaluations). Each run allocates W, the refinement's W and the label
/// matrices anew (a few MB each at 30 fps); by default glibc serves such blocks with fresh
/// maps, or trims them away when freed, so every run pays the kernel zeroing their pages
/// again (in a VM, microseconds per 4 KB page). This keeps blocks up to 64 MB in the heap
/// and retains up to 256 MB of free heap for reuse; larger blocks (an hour's W) are still
/// mapped and returned. Measured on the 2-vCPU EPYC VM: `batch` over the 159 shared clips
/// 0.49x the wall time (sys 1.24 -> 0.29 s), `evaluate-splices` 0.44x, and in the editor on
/// 86_01 a sigma change reaches the screen in 103-106 ms instead of 156-163 ms. A no-op
/// without glibc.
void reuseFreedHeapMemory();

} // namespace motioncuts
