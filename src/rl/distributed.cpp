// Distributed of rl/distributed.h on c10d's ProcessGroupGloo (libtorch 1.13, Debian; headers need libgloo-dev
// and USE_C10D_GLOO, set for this file alone in CMakeLists.txt).
#include "rl/distributed.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "core/error.h"

#ifdef USE_C10D_GLOO
#include <ATen/ATen.h>
#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#endif

namespace tandem {
namespace {

int env_int(const char* name, int lo, int hi) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0')
    throw UserError(fmt::format("--distributed: environment variable {} is not set", name));
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  if (*end != '\0' || x < lo || x > hi)
    throw UserError(fmt::format("--distributed: {}='{}' is not an integer in [{}, {}]", name, v, lo, hi));
  return static_cast<int>(x);
}

#ifdef USE_C10D_GLOO

class GlooGroup final : public Distributed {
 public:
  explicit GlooGroup(const DistributedOptions& o)
      : rank_(o.rank), world_(o.world_size), timeout_(static_cast<long>(o.timeout_s * 1000.0)) {
    c10::intrusive_ptr<c10d::Store> store;
    std::string host = o.master_addr;
    if (!o.file_store.empty()) {
      store = c10::make_intrusive<c10d::FileStore>(o.file_store, world_);
      host = "127.0.0.1";
    } else {
      c10d::TCPStoreOptions so;
      so.port = static_cast<std::uint16_t>(o.master_port);
      so.isServer = rank_ == 0;
      so.numWorkers = world_;
      so.timeout = timeout_;
      store = c10::make_intrusive<c10d::TCPStore>(o.master_addr, so);
    }
    store->setTimeout(timeout_);
    auto opts = c10d::ProcessGroupGloo::Options::create(timeout_);
    // The interface that reaches the master (on one machine: loopback).
    opts->devices.push_back(host == "localhost" || host == "127.0.0.1"
                                ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                : c10d::ProcessGroupGloo::createDefaultDevice());
    group_ = c10::make_intrusive<c10d::ProcessGroupGloo>(store, rank_, world_, opts);
  }
  int rank() const override { return rank_; }
  int world_size() const override { return world_; }
  void broadcast(float* x, std::size_t n) override {
    std::vector<at::Tensor> t{at::from_blob(x, {static_cast<int64_t>(n)}, at::kFloat)};
    wait(group_->broadcast(t), "broadcast");
  }
  void broadcast_bytes(std::string& bytes) override {
    std::vector<at::Tensor> size{at::full({1}, static_cast<int64_t>(bytes.size()), at::kLong)};
    wait(group_->broadcast(size), "broadcast");
    bytes.resize(static_cast<std::size_t>(size[0].item<int64_t>()));
    if (bytes.empty()) return;
    std::vector<at::Tensor> t{at::from_blob(bytes.data(), {static_cast<int64_t>(bytes.size())}, at::kByte)};
    wait(group_->broadcast(t), "broadcast");
  }
  void all_reduce_mean(float* x, std::size_t n) override {
    std::vector<at::Tensor> t{at::from_blob(x, {static_cast<int64_t>(n)}, at::kFloat)};
    wait(group_->allreduce(t), "all-reduce");
    t[0].div_(static_cast<float>(world_));
  }
  void all_reduce_sum(double* x, std::size_t n) override {
    std::vector<at::Tensor> t{at::from_blob(x, {static_cast<int64_t>(n)}, at::kDouble)};
    wait(group_->allreduce(t), "all-reduce");
  }
  void barrier() override { wait(group_->barrier(), "barrier"); }

 private:
  void wait(const c10::intrusive_ptr<c10d::Work>& work, const char* what) {
    try {
      work->wait(timeout_);
    } catch (const std::exception& e) {
      throw DistributedError(fmt::format("rank {} of {}: {} failed (a peer died, or timed out after {:.0f} s): {}",
                                         rank_, world_, what, timeout_.count() / 1000.0, first_line(e.what())));
    }
  }
  static std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

  int rank_, world_;
  std::chrono::milliseconds timeout_;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group_;
};

#endif

}  // namespace

DistributedOptions distributed_options_from_env(double timeout_s) {
  DistributedOptions o;
  o.world_size = env_int("WORLD_SIZE", 1, 65536);
  o.rank = env_int("RANK", 0, o.world_size - 1);
  const char* addr = std::getenv("MASTER_ADDR");
  if (addr == nullptr || *addr == '\0') throw UserError("--distributed: environment variable MASTER_ADDR is not set");
  o.master_addr = addr;
  o.master_port = env_int("MASTER_PORT", 1, 65535);
  o.timeout_s = timeout_s;
  return o;
}

bool Distributed::available() {
#ifdef USE_C10D_GLOO
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Distributed> Distributed::connect(const DistributedOptions& opt) {
  if (opt.world_size < 1 || opt.rank < 0 || opt.rank >= opt.world_size)
    throw UserError(fmt::format("distributed: rank {} is outside world size {}", opt.rank, opt.world_size));
  if (!(opt.timeout_s > 0.0)) throw UserError("distributed: the timeout must be positive");
#ifdef USE_C10D_GLOO
  try {
    return std::make_unique<GlooGroup>(opt);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    throw DistributedError(
        fmt::format("rank {} of {}: cannot join the process group at {}: {}", opt.rank, opt.world_size,
                    opt.file_store.empty() ? fmt::format("{}:{}", opt.master_addr, opt.master_port) : opt.file_store,
                    what.substr(0, what.find('\n'))));
  }
#else
  throw UserError("distributed training: this tandem was built with -DTANDEM_DISTRIBUTED=OFF");
#endif
}

}  // namespace tandem
