#include "train/run_identity.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "rl/distributed.h"

namespace tandem {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string trimmed_left(const std::string& s) {
  const std::size_t at = s.find_first_not_of(' ');
  return at == std::string::npos ? std::string() : s.substr(at);
}

}  // namespace

std::string run_identity(const Config& cfg, const std::string& method, const std::string& task) {
  std::string out = "method: " + method + "\ntask: " + task + "\n";
  for (const std::string& line : lines_of(cfg.resolved_yaml))
    if (trimmed_left(line).rfind("num_threads:", 0) != 0) out += line + "\n";
  return out;
}

std::string recipe_identity(const std::string& resolved_yaml, const std::string& method) {
  std::string out = "method: " + method + "\n";
  for (const std::string& line : lines_of(resolved_yaml))
    if (trimmed_left(line).rfind("num_threads:", 0) != 0 && line.rfind("seed:", 0) != 0) out += line + "\n";
  return out;
}

std::string first_difference(const std::string& ours, const std::string& theirs, const std::string& here,
                             const std::string& there) {
  const std::vector<std::string> a = lines_of(ours), b = lines_of(theirs);
  std::string section = "top level";
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "(end)", y = i < b.size() ? b[i] : "(end)";
    if (x != y)
      return fmt::format("line {} ({}): '{}' {}, '{}' {}", i + 1, section, trimmed_left(x), here, trimmed_left(y),
                         there);
    if (!x.empty() && x[0] != ' ' && x.back() == ':') section = x.substr(0, x.size() - 1);
  }
  return "";
}

void check_same_run(Distributed& comm, const std::string& identity) {
  std::string rank0 = identity;
  comm.broadcast_bytes(rank0);
  const std::string diff = first_difference(identity, rank0);
  double differing = diff.empty() ? 0.0 : 1.0;
  comm.all_reduce_sum(&differing, 1);
  if (differing == 0.0) return;
  if (!diff.empty())
    throw UserError(fmt::format(
        "rank {} was started with a different run than rank 0: {}; every rank needs the same --config, --set, "
        "--method and --task (only num_threads may differ)",
        comm.rank(), diff));
  throw UserError(fmt::format("{:.0f} of {} ranks were started with a different run than rank 0 (see their errors)",
                              differing, comm.world_size()));
}

}  // namespace tandem
