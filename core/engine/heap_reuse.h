// SPDX-License-Identifier: MIT
#pragma once

namespace motioncuts {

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

/// Hands the heap's free pages back to the system (glibc's malloc_trim; a no-op without glibc).
/// For a run that builds W in w's place (one-shot or a long clip), before w is allocated: the
/// file's text and the feature stage's temporaries leave holes in the heap that W, one block
/// (0.6 GB at an hour of capture), does not fit in, and a heap kept for reuse or for huge pages
/// is not trimmed, so the holes would stay resident beside W: at the hour 1.1 GB of peak
/// memory with `--no-refine` instead of 0.86 GB.
void returnFreedHeapMemory();

} // namespace motioncuts
