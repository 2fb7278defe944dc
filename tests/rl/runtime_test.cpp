#include "rl/runtime.h"

#include <gtest/gtest.h>

#include <ATen/Parallel.h>
#include <dlfcn.h>

namespace tandem {
namespace {

TEST(Runtime, SetsTorchThreadsAndASingleThreadedOpenBlas) {
  configure_torch_runtime(1);
  EXPECT_EQ(at::get_num_threads(), 1);
  configure_torch_runtime(1);  // idempotent
  EXPECT_EQ(at::get_num_threads(), 1);
  using GetThreads = int (*)();
  const auto get_threads = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  if (!get_threads) GTEST_SKIP() << "not OpenBLAS";
  EXPECT_EQ(get_threads(), 1);
}

}  // namespace
}  // namespace tandem
