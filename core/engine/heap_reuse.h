// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>

namespace motioncuts {

/// Blocks up to this size stay in the heap for reuse (reuseFreedHeapMemory). A one-shot run
/// frees a W larger than this before building the refinement's graph (at an hour of capture
/// each is 0.6 GB); a smaller one is kept, since copying the rows the refined cuts' Ncut
/// needs would cost more than it saves (at 120 fps on a 38 s clip that is all of W's 84 MB).
inline constexpr std::size_t kKeptBlockBytes = std::size_t(256) << 20;

/// Call once at the start of a process that runs many segmentations (the editor, `batch`,
/// `library`, the evaluations). Each run allocates W, the refinement's W and the label
/// matrices anew (a few MB each at 30 fps, 84 MB at 120 fps on a 38 s clip); by default glibc
/// serves such blocks with fresh maps, or trims them away when freed, so every run pays the
/// kernel zeroing their pages again (in a VM, microseconds per 4 KB page). This keeps blocks
/// up to 256 MB in the heap and retains up to 512 MB of free heap for reuse; larger blocks
/// (an hour's W) are still mapped and returned. Measured on the 2-vCPU EPYC VM: `batch` over
/// the 159 shared clips 0.49x the wall time (sys 1.24 -> 0.29 s), `evaluate-splices` 0.44x,
/// in the editor on 86_01 a sigma change reaches the screen in 103-106 ms instead of 156-163
/// ms; at 120 fps (`bench`, 4,579 frames, sigma 600) a W from cached w in 4.5 ms instead of
/// 133 ms (the 64 MB limit this had before), for 645 MB of peak memory instead of 501 MB.
/// One-shot `segment` runs and `batch` are unchanged by the larger limit. A no-op without
/// glibc.
void reuseFreedHeapMemory();

/// Returns the pages of free blocks inside the heap to the system, keeping its free top (and
/// the huge pages there) for the next allocations. For a one-shot run before it builds a W
/// larger than kKeptBlockBytes: the feature stage's freed blocks (0.26 GB at an hour of
/// capture) lie below small blocks still held, so W cannot grow into them and, never trimmed,
/// they would stay resident beside it. A no-op without glibc.
void releaseFreeHeapHoles();

} // namespace motioncuts
