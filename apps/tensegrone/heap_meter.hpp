#pragma once
// Peak heap per plan when plans run on several threads (docs/campaigns.md): the process's peak RSS
// then covers K plans at once, so each thread counts the bytes it holds through operator new.

namespace tensegrone::cli::heap_meter {

/// Restarts this thread's high-water mark at the bytes it holds now.
void restart();

/// This thread's highest heap use since restart(), above what it held then, in MiB. Counts
/// operator new (every container of the planner); Eigen's few dynamic vectors use malloc directly
/// and are left out.
double peakMiB();

}  // namespace tensegrone::cli::heap_meter
