#pragma once
// Data-parallel training over libtorch's c10d process group on Gloo (CPU, TCP): the rendezvous (a TCPStore at
// MASTER_ADDR:MASTER_PORT, or a FileStore for tests) and the handful of collectives PPO needs. Torch-free header;
// every c10d include stays in rl/distributed.cpp. Built without TANDEM_DISTRIBUTED (CMake option), connect()
// is a UserError.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tandem {

/// A collective failed or timed out: a peer died, the network broke, or the rendezvous did not complete.
class DistributedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where and how the ranks of one run meet.
struct DistributedOptions {
  int rank = 0;
  int world_size = 1;
  std::string master_addr;  ///< host of rank 0's TCPStore (ignored with file_store)
  int master_port = 0;      ///< its port
  std::string file_store;   ///< non-empty: rendezvous through this file (ranks on one machine, tests)
  double timeout_s = 0.0;   ///< limit of the rendezvous and of every collective
};

/// RANK, WORLD_SIZE, MASTER_ADDR and MASTER_PORT from the environment (as torch.distributed reads them), with
/// `timeout_s`; a missing or malformed variable is a UserError naming it.
DistributedOptions distributed_options_from_env(double timeout_s);

/// One rank's membership of a process group. Every collective blocks until all ranks took part; a failure or
/// a timeout is a DistributedError naming the operation.
class Distributed {
 public:
  /// Joins the group (blocks until all world_size ranks have joined, at most timeout_s).
  static std::unique_ptr<Distributed> connect(const DistributedOptions& opt);
  /// Whether this build has the Gloo process group (CMake option TANDEM_DISTRIBUTED).
  static bool available();
  virtual ~Distributed() = default;

  virtual int rank() const = 0;
  virtual int world_size() const = 0;
  /// Overwrites `x` on every rank with rank 0's values.
  virtual void broadcast(float* x, std::size_t n) = 0;
  /// Rank 0's bytes on every rank (the size travels first).
  virtual void broadcast_bytes(std::string& bytes) = 0;
  /// x <- (sum over ranks of x) / world_size, elementwise.
  virtual void all_reduce_mean(float* x, std::size_t n) = 0;
  /// x <- sum over ranks of x, elementwise, in double precision.
  virtual void all_reduce_sum(double* x, std::size_t n) = 0;
  /// Returns when every rank has reached it.
  virtual void barrier() = 0;

  /// all_reduce_sum of a vector, for convenience.
  void all_reduce_sum(std::vector<double>& x) { all_reduce_sum(x.data(), x.size()); }
};

}  // namespace tandem
