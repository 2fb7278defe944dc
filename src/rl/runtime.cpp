// The process-wide set-up of rl/runtime.h.
#include "rl/runtime.h"

#include <ATen/Parallel.h>
#include <dlfcn.h>
#include <malloc.h>

namespace tandem {
namespace {

/// Debian's libtorch runs its element-wise ops on its OpenMP pool and its GEMMs in OpenBLAS, whose pthreads
/// pool defaults to one thread per core: the two pools together oversubscribe the cores (measured on 2 cores:
/// 512 x 24 updates 1.6-2x slower and erratic). OpenBLAS is made single-threaded, process-wide, so the
/// torch pool (cfg.num_threads) is the only one. Looked up at run time: absent with another BLAS.
void make_blas_single_threaded() {
  using SetThreads = void (*)(int);
  static const auto set_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set_threads) set_threads(1);
}

/// torch allocates every intermediate tensor with malloc. Under glibc's dynamic thresholds, tensors of
/// 0.25-4 MB are mmapped, or trimmed off the top of the heap when freed, and so page-faulted anew on every
/// call (measured on 2 cores: one 512 x 24 update on one thread 2.2 s -> 0.85 s, the actor forward at batch
/// 512 2.9 -> 1.1 ms with fixed thresholds). Fixed thresholds keep that memory on the heap. Process-wide.
void keep_tensor_memory_on_heap() {
  constexpr int kMmapThreshold = 32 << 20;   // glibc's largest allowed M_MMAP_THRESHOLD on 64-bit
  constexpr int kTrimThreshold = 256 << 20;  // free heap top kept before returning memory to the system
  static const bool done = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) && mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
  (void)done;
}

}  // namespace

void configure_torch_runtime(int num_threads) {
  at::set_num_threads(num_threads);
  make_blas_single_threaded();
  keep_tensor_memory_on_heap();
}

}  // namespace tandem
