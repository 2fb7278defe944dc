#pragma once
// Process-wide set-up of the learner's numerics: torch's thread count, a single-threaded OpenBLAS and fixed glibc
// malloc thresholds. Plain C++ header; the set-up itself uses torch (rl/runtime.cpp).

namespace tandem {

/// Sets, for the whole process, torch's intra-op thread count to `num_threads`, OpenBLAS to one thread (so that
/// its pool and torch's do not oversubscribe the cores) and fixed glibc malloc thresholds (so that tensor memory
/// is not page-faulted anew on every call). Ppo's constructor calls it with cfg.num_threads.
void configure_torch_runtime(int num_threads);

}  // namespace tandem
