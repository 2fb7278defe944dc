#include "launch_verbs.h"

#include <fmt/format.h>

#include <fcntl.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/error.h"
#include "train/trainer.h"

namespace tandem::cli {
namespace {

namespace fs = std::filesystem;

// The children of this launcher, for the signal handler that forwards SIGINT and SIGTERM to them.
constexpr int kMaxChildren = 1024;
pid_t g_children[kMaxChildren];
std::atomic<int> g_num_children{0};

void forward_signal(int sig) {
  for (int i = 0; i < g_num_children.load(); ++i)
    if (g_children[i] > 0) kill(g_children[i], sig);
}

/// A TCP port free on this machine now (the kernel's pick for port 0).
int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw UserError("launch: cannot open a socket to find a free port");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof(a);
  const bool ok = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0;
  close(fd);
  if (!ok) throw UserError("launch: cannot find a free port (pass --master-port)");
  return ntohs(a.sin_port);
}

/// tandem's own command line for `args` under this invocation's --config and --set (and `extra_sets`). Its
/// argv[0] is the program as the user typed it, so that a child's meta.json records a command one can run again;
/// spawn executes this very binary (/proc/self/exe) whatever argv[0] says.
std::vector<std::string> tandem_argv(const Invocation& inv, const std::vector<std::string>& extra_sets,
                                     const std::vector<std::string>& args) {
  std::vector<std::string> argv = {inv.program, "--config", inv.config};
  for (const std::string& kv : config_overrides()) argv.insert(argv.end(), {"--set", kv});
  for (const std::string& kv : extra_sets) argv.insert(argv.end(), {"--set", kv});
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

/// Starts this binary with `argv` (argv[0] only names it) and `env` (NAME=VALUE) added to this process's
/// environment; returns its pid.
pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env, const std::string& log = "") {
  const pid_t pid = fork();
  if (pid < 0) throw UserError(fmt::format("cannot fork a child process: {}", std::strerror(errno)));
  if (pid == 0) {
    if (!log.empty()) {  // stdout and stderr to `log`
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0) {
        std::perror(("tandem: " + log).c_str());
        _exit(2);
      }
      close(fd);
    }
    for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> c;
    for (const std::string& a : argv) c.push_back(const_cast<char*>(a.c_str()));
    c.push_back(nullptr);
    execv("/proc/self/exe", c.data());  // this binary, with argv[0] as typed
    std::perror("tandem: exec");
    _exit(127);
  }
  return pid;
}

/// Stops the children `pids` (SIGTERM, then SIGKILL after a second) and reaps them.
void stop_children(const std::vector<pid_t>& pids) {
  for (const pid_t p : pids) kill(p, SIGTERM);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<pid_t> left = pids;
  while (!left.empty()) {
    std::erase_if(left, [](pid_t p) { return waitpid(p, nullptr, WNOHANG) != 0; });
    if (left.empty()) break;
    if (since(t0) > 1.0) {
      for (const pid_t p : left) kill(p, SIGKILL);
      for (const pid_t p : left) waitpid(p, nullptr, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  g_num_children.store(0);
}

/// The cores this process may run on (its CPU affinity; hardware_concurrency when that is unknown).
int usable_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

/// A child's exit status as a shell reports it (128 + signal when killed).
int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

struct LaunchFlags {
  int nproc = 1, nnodes = 1, node_rank = 0, master_port = 0;
  std::string master_addr = "127.0.0.1";
  double grace_s = 60.0;
  std::vector<std::string> args;
};

int run_launch(const Invocation& inv, const LaunchFlags& f) {
  if (f.args.empty()) throw UserError("launch: name the verb to run after --, e.g. launch --nproc 2 -- train --out X");
  if (f.node_rank >= f.nnodes)
    throw UserError(fmt::format("launch: --node-rank {} is not below --nnodes {}", f.node_rank, f.nnodes));
  if (f.nnodes > 1 && f.master_port == 0) throw UserError("launch: --nnodes > 1 needs --master-port");
  if (f.nproc > usable_cores())
    throw UserError(
        fmt::format("launch: --nproc {} is more ranks than the {} cores of this machine (each rank steps "
                    "its own envs; more ranks than cores only share them)",
                    f.nproc, usable_cores()));
  const int port = f.master_port > 0 ? f.master_port : free_port();
  std::vector<std::string> args = f.args;
  if (args.front() == "train" && std::find(args.begin(), args.end(), "--distributed") == args.end())
    args.push_back("--distributed");
  const std::vector<std::string> argv = tandem_argv(inv, {}, args);
  const int world = f.nproc * f.nnodes;
  std::signal(SIGINT, forward_signal);
  std::signal(SIGTERM, forward_signal);
  std::vector<pid_t> pids;
  for (int local = 0; local < f.nproc; ++local) {
    const int rank = f.node_rank * f.nproc + local;
    pid_t pid = -1;
    try {
      pid = spawn(
          argv, {fmt::format("RANK={}", rank), fmt::format("LOCAL_RANK={}", local), fmt::format("WORLD_SIZE={}", world),
                 "MASTER_ADDR=" + f.master_addr, fmt::format("MASTER_PORT={}", port)});
    } catch (const UserError& e) {
      stop_children(pids);  // a run short of a rank cannot train: the started ranks would wait for it
      throw UserError(fmt::format("launch: rank {} did not start ({}); stopped the {} ranks already started", rank,
                                  e.what(), pids.size()));
    }
    pids.push_back(pid);
    g_children[local] = pid;
    g_num_children.store(local + 1);
  }
  std::printf("launch: %d ranks (%d of world %d here), master %s:%d\n", f.nproc, f.nproc, world, f.master_addr.c_str(),
              port);
  std::fflush(stdout);
  // Waits for every rank; after the first failure the others get grace_s to stop on their own (their
  // collectives fail within train.distributed_timeout_s), then SIGKILL.
  int first_failure = 0, running = f.nproc;
  std::chrono::steady_clock::time_point failed_at;
  while (running > 0) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const auto it = std::find(pids.begin(), pids.end(), pid);
      if (it == pids.end()) continue;
      const int local = static_cast<int>(it - pids.begin());
      g_children[local] = 0;
      --running;
      const int code = exit_code(status);
      if (code != 0) {
        std::fprintf(stderr, "launch: rank %d exited with %d\n", f.node_rank * f.nproc + local, code);
        if (first_failure == 0) {
          first_failure = code;
          failed_at = std::chrono::steady_clock::now();
        }
      }
      continue;
    }
    if (first_failure != 0 && since(failed_at) > f.grace_s) {
      std::fprintf(stderr, "launch: killing the ranks still running %.0f s after the first failure\n", f.grace_s);
      forward_signal(SIGKILL);
      failed_at = std::chrono::steady_clock::now() + std::chrono::hours(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return first_failure;
}

struct SweepFlags {
  std::string seeds, out;
  int parallel = 1;
  std::vector<std::string> args;
};

/// The most seeds one sweep trains.
constexpr std::size_t kMaxSweepSeeds = 1000;

/// The seeds of --seeds "1,2,3": at least one, each a whole number in [0, 2^31 - 1] written in decimal, none twice
/// (two runs of one seed are the same run); a bad item is a UserError naming it.
std::vector<long> parse_seeds(const std::string& text) {
  if (text.empty()) throw UserError("sweep: --seeds is empty: give at least one seed, e.g. --seeds 1,2,3");
  std::vector<long> seeds;
  for (std::size_t from = 0;;) {
    const std::size_t comma = text.find(',', from);
    const std::string item = text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    const bool digits = !item.empty() && item.size() <= 10 && item.find_first_not_of("0123456789") == std::string::npos;
    const long s = digits ? std::strtol(item.c_str(), nullptr, 10) : -1;
    if (!digits || s > 2147483647L || (item.size() > 1 && item[0] == '0'))
      throw UserError(fmt::format("sweep: --seeds '{}': '{}' is not a seed in [0, 2^31 - 1]", text, item));
    if (std::find(seeds.begin(), seeds.end(), s) != seeds.end())
      throw UserError(
          fmt::format("sweep: --seeds '{}': seed {} is listed twice (it would train the same run twice)", text, s));
    seeds.push_back(s);
    if (seeds.size() > kMaxSweepSeeds)
      throw UserError(fmt::format("sweep: --seeds '{}...': more than {} seeds", text.substr(0, 40), kMaxSweepSeeds));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return seeds;
}

/// The run directory of `seed` in a sweep into `out`.
std::string seed_dir(const std::string& out, long seed) {
  return (fs::path(out) / fmt::format("seed_{}", seed)).string();
}

/// Trains one run per seed, at most f.parallel at once (each then logs to OUT/seed_N.log); after a failure no new
/// seed starts, the running ones finish, and the first failure's exit code is returned.
int run_sweep(const Invocation& inv, const SweepFlags& f) {
  if (f.args.empty() || f.args.front() != "train")
    throw UserError("sweep: give the training command after --, e.g. sweep --seeds 1,2 --out runs/s -- train");
  if (std::find(f.args.begin(), f.args.end(), "--out") != f.args.end())
    throw UserError("sweep: --out goes before -- (each seed trains into OUT/seed_N)");
  const std::vector<long> seeds = parse_seeds(f.seeds);
  for (const std::string& kv : config_overrides())
    if (kv.rfind("seed=", 0) == 0)
      throw UserError(fmt::format("sweep: --set {} conflicts with --seeds (each run sets seed=N)", kv));
  // Every seed's run directory is checked before the first seed starts, so a refusal leaves nothing trained.
  TrainOptions check;
  check.resume = std::find(f.args.begin(), f.args.end(), "--resume") != f.args.end();
  check.force = std::find(f.args.begin(), f.args.end(), "--force") != f.args.end();
  for (const long seed : seeds) {
    check.out_dir = seed_dir(f.out, seed);
    check_run_dir(check);
  }
  const int slots = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(f.parallel), seeds.size()));
  if (slots > 1) make_dir(f.out);
  std::signal(SIGINT, forward_signal);
  std::signal(SIGTERM, forward_signal);
  std::vector<long> slot_seed(static_cast<std::size_t>(slots), -1);
  g_num_children.store(slots);
  std::size_t next = 0;
  int running = 0, first_failure = 0;
  while (true) {
    for (int k = 0; k < slots && first_failure == 0 && next < seeds.size(); ++k) {
      if (slot_seed[k] >= 0) continue;
      const long seed = seeds[next++];
      const std::string dir = seed_dir(f.out, seed);
      const std::string log = slots > 1 ? dir + ".log" : "";
      std::vector<std::string> args = f.args;
      args.insert(args.end(), {"--out", dir});
      std::printf("sweep: seed %ld -> %s%s\n", seed, dir.c_str(), log.empty() ? "" : (" (log " + log + ")").c_str());
      std::fflush(stdout);
      try {
        g_children[k] = spawn(tandem_argv(inv, {fmt::format("seed={}", seed)}, args), {}, log);
      } catch (const UserError& e) {
        std::fprintf(stderr, "sweep: seed %ld did not start: %s; stopping the sweep%s\n", seed, e.what(),
                     running > 0 ? " (the runs still going finish)" : "");
        first_failure = 2;
        continue;
      }
      slot_seed[k] = seed;
      ++running;
    }
    if (running == 0) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) continue;  // interrupted by a forwarded signal
    const int k = static_cast<int>(std::find(g_children, g_children + slots, pid) - g_children);
    if (k == slots) continue;
    g_children[k] = 0;
    --running;
    const long seed = std::exchange(slot_seed[k], -1);
    if (exit_code(status) != 0 && first_failure == 0) {
      std::fprintf(stderr, "sweep: seed %ld failed with exit code %d; stopping the sweep%s\n", seed, exit_code(status),
                   running > 0 ? " (the runs still going finish)" : "");
      first_failure = exit_code(status);
    }
  }
  g_num_children.store(0);
  if (first_failure != 0) return first_failure;
  std::string dirs;
  for (const long seed : seeds) dirs += " " + seed_dir(f.out, seed);
  std::printf("sweep: %zu runs in %s; mean ± std over them: tandem report --runs%s\n", seeds.size(), f.out.c_str(),
              dirs.c_str());
  return 0;
}

}  // namespace

void add_launch_verbs(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* launch = app.add_subcommand(
      "launch", "start the ranks of a data-parallel run on this machine: launch --nproc N -- train --out X ...");
  auto lf = std::make_shared<LaunchFlags>();
  launch->add_option("--nproc", lf->nproc, "ranks on this machine")->check(in_range(1, kMaxChildren));
  launch->add_option("--nnodes", lf->nnodes, "machines in the run (each runs one launch)")->check(in_range(1, 4096));
  launch->add_option("--node-rank", lf->node_rank, "this machine's index; its ranks are node_rank x nproc + i")
      ->check(in_range(0, 4095));
  launch->add_option("--master-addr", lf->master_addr, "address of rank 0's machine (MASTER_ADDR)");
  launch->add_option("--master-port", lf->master_port, "rank 0's TCP port (MASTER_PORT; 0: a free one, one machine)")
      ->check(in_range(0, 65535));
  launch->add_option("--grace", lf->grace_s, "seconds the ranks get to stop after one failed, then SIGKILL")
      ->check(in_range(0, 3600));
  launch->add_option("args", lf->args, "the verb and its flags, after --")->expected(-1);
  verbs.add(launch, [&inv, lf] { return run_launch(inv, *lf); });

  auto* sweep = app.add_subcommand("sweep",
                                   "train one run per seed, one after another or --parallel N at once: sweep --seeds "
                                   "1,2,3 --out runs/S -- train ...");
  auto sf = std::make_shared<SweepFlags>();
  sweep->add_option("--seeds", sf->seeds, "comma-separated seeds, each a run OUT/seed_N (--set seed=N)")->required();
  sweep->add_option("--out", sf->out, "directory of the runs")->required();
  sweep
      ->add_option("--parallel", sf->parallel,
                   "seeds trained at once, each logging to OUT/seed_N.log (give each --set num_threads=1 "
                   "--set ppo.num_threads=1 on a machine of that many cores)")
      ->check(in_range(1, kMaxChildren));
  sweep->add_option("args", sf->args, "the train verb and its flags, after --")->expected(-1);
  verbs.add(sweep, [&inv, sf] { return run_sweep(inv, *sf); });
}

}  // namespace tandem::cli
