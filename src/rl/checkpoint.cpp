// Checkpoint I/O of rl/checkpoint.h: the archive's keys, the header record's compatibility checks and the
// corruption checks of everything else. A checkpoint file is the libtorch archive (a zip, serialized in memory)
// followed by core/digest.h's trailer, the archive's SHA-256: any changed, lost or added byte fails the load.
#include "rl/checkpoint.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string_view>

#include "core/digest.h"
#include "core/error.h"
#include "core/io.h"

namespace tandem {
namespace {

using c10::IValue;

const char* const kCheckpointFormat = "tandem-ppo-v1";

std::string dims_text(const std::vector<int64_t>& d) {
  std::ostringstream s;
  s << '[';
  for (std::size_t i = 0; i < d.size(); ++i) s << (i ? "," : "") << d[i];
  s << ']';
  return s.str();
}

/// "centralized", or the agent count and the per-agent sizes of a decentralized actor, for load errors.
std::string agents_text(const std::vector<AgentSlice>& agents) {
  if (agents.empty()) return "centralized";
  return "decentralized: " + std::to_string(agents.size()) + " agents of " +
         std::to_string(agents[0].obs_indices.size()) + " observations and " +
         std::to_string(agents[0].action_indices.size()) + " actions";
}

/// Whether `bytes` end in a zip's end-of-central-directory record without a comment, as a libtorch archive does.
bool ends_as_zip(std::string_view bytes) {
  constexpr std::size_t kEocdSize = 22;
  return bytes.size() >= kEocdSize && bytes.substr(bytes.size() - kEocdSize, 4) == std::string_view("PK\x05\x06", 4) &&
         bytes.substr(bytes.size() - 2) == std::string_view("\0\0", 2);
}

/// The archive in the file bytes `bytes`, its digest checked; with `undigested_ok`, also that of a file written
/// before digests (a complete archive without a trailer). Anything else is a UserError naming `where`.
std::string_view checked_archive(std::string_view bytes, const std::string& where, bool undigested_ok) {
  if (const auto payload = verified_payload(bytes, where)) return *payload;
  if (!ends_as_zip(bytes))
    throw UserError(where + " is truncated or not a tandem checkpoint: no payload digest at its end");
  if (undigested_ok) return bytes;
  throw UserError(where + " was written before payload digests: re-save it (resave_checkpoint in rl/checkpoint.h)");
}

/// The bytes of the checkpoint file at `path`; a missing file, one that is not a regular file or one too large
/// is a UserError naming `where`.
std::string read_checkpoint_file(const std::string& path, const std::string& where) {
  if (const std::string problem = user_file_problem(path, kCheckpointFile); !problem.empty())
    throw UserError("cannot read " + where + ": " + problem);
  return read_user_file(path, kCheckpointFile);
}

/// `f()`, with libtorch's (and the standard library's) exceptions turned into UserErrors naming `where`.
template <class F>
auto torch_errors_as_user_errors(const std::string& where, F&& f) {
  try {
    return f();
  } catch (const UserError&) {
    throw;
  } catch (const c10::Error& e) {
    throw UserError(where + " is unreadable or corrupt: " + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw UserError(where + " is unreadable or corrupt: " + e.what());
  }
}

/// An input archive with reads that return what they read (a missing key or a wrong type is a c10::Error).
struct Reader {
  torch::serialize::InputArchive ar;
  IValue value(const std::string& key) {
    IValue v;
    ar.read(key, v);
    return v;
  }
  torch::Tensor tensor(const std::string& key) {
    torch::Tensor t;
    ar.read(key, t);
    return t;
  }
};

void write_header(torch::serialize::OutputArchive& ar, const CheckpointHeader& h) {
  ar.write("spec.obs_dim", IValue(h.obs_dim));
  ar.write("spec.action_dim", IValue(h.action_dim));
  ar.write("spec.layout_id", IValue(h.layout_id));
  ar.write("spec.action_low", vector_tensor(h.action_low, torch::kFloat));
  ar.write("spec.action_high", vector_tensor(h.action_high, torch::kFloat));
  ar.write("spec.num_agents", IValue(static_cast<int64_t>(h.agents.size())));
  if (!h.agents.empty()) {
    ar.write("spec.agents.obs_indices", agents_tensor(h.agents, &AgentSlice::obs_indices));
    ar.write("spec.agents.action_indices", agents_tensor(h.agents, &AgentSlice::action_indices));
  }
  ar.write("config.actor_hidden_dims", vector_tensor(h.actor_hidden_dims, torch::kLong));
  ar.write("config.critic_hidden_dims", vector_tensor(h.critic_hidden_dims, torch::kLong));
  ar.write("config.activation", IValue(h.activation));
  ar.write("config.normalize_observations", IValue(h.normalize_observations));
  ar.write("config.action_distribution", IValue(h.action_distribution));
  ar.write("config.value_normalization", IValue(h.value_normalization));
  ar.write("value_norm.beta", IValue(h.value_norm_beta));
  ar.write("value_norm.running_mean", IValue(h.value_norm_running_mean));
  ar.write("value_norm.running_mean_sq", IValue(h.value_norm_running_mean_sq));
  ar.write("value_norm.debiasing_term", IValue(h.value_norm_debiasing_term));
}

/// The stored header record (one layout: every key save_checkpoint writes is required).
CheckpointHeader read_header(Reader& in, const std::string& where) {
  CheckpointHeader h;
  h.layout_id = in.value("spec.layout_id").toStringRef();
  h.obs_dim = in.value("spec.obs_dim").toInt();
  h.action_dim = in.value("spec.action_dim").toInt();
  h.actor_hidden_dims = tensor_vector<int64_t>(in.tensor("config.actor_hidden_dims"));
  h.critic_hidden_dims = tensor_vector<int64_t>(in.tensor("config.critic_hidden_dims"));
  h.activation = in.value("config.activation").toStringRef();
  h.normalize_observations = in.value("config.normalize_observations").toBool();
  const int64_t k = in.value("spec.num_agents").toInt();
  if (k < 0) throw UserError(where + " is corrupt: spec.num_agents " + std::to_string(k));
  if (k > 0) {
    const torch::Tensor obs_idx = in.tensor("spec.agents.obs_indices").to(torch::kLong);
    const torch::Tensor act_idx = in.tensor("spec.agents.action_indices").to(torch::kLong);
    if (obs_idx.dim() != 2 || act_idx.dim() != 2 || obs_idx.size(0) != k || act_idx.size(0) != k)
      throw UserError(where + " is corrupt: agent index lists of the wrong shape");
    for (int64_t i = 0; i < k; ++i) {
      AgentSlice s;
      for (int64_t x : tensor_vector<int64_t>(obs_idx[i])) s.obs_indices.push_back(static_cast<int>(x));
      for (int64_t x : tensor_vector<int64_t>(act_idx[i])) s.action_indices.push_back(static_cast<int>(x));
      h.agents.push_back(std::move(s));
    }
  }
  h.action_low = tensor_vector<float>(in.tensor("spec.action_low"));
  h.action_high = tensor_vector<float>(in.tensor("spec.action_high"));
  h.action_distribution = in.value("config.action_distribution").toStringRef();
  h.value_normalization = in.value("config.value_normalization").toBool();
  h.value_norm_beta = in.value("value_norm.beta").toDouble();
  h.value_norm_running_mean = in.value("value_norm.running_mean").toDouble();
  h.value_norm_running_mean_sq = in.value("value_norm.running_mean_sq").toDouble();
  h.value_norm_debiasing_term = in.value("value_norm.debiasing_term").toDouble();
  return h;
}

/// A UserError naming every difference between the stored record and the loading policy's that keeps the
/// checkpoint from fitting it (layout, sizes, nets, actor structure, then the action range).
void check_fits(const CheckpointHeader& stored, const CheckpointHeader& ours, const std::string& where) {
  std::vector<std::string> differs;
  const auto compare = [&](const std::string& what, const std::string& s, const std::string& o) {
    if (s != o) differs.push_back(what + " " + s + " (this policy: " + o + ")");
  };
  const auto bool_text = [](bool b) { return b ? "true" : "false"; };
  compare("layout_id", stored.layout_id, ours.layout_id);
  compare("obs_dim", std::to_string(stored.obs_dim), std::to_string(ours.obs_dim));
  compare("action_dim", std::to_string(stored.action_dim), std::to_string(ours.action_dim));
  compare("actor_hidden_dims", dims_text(stored.actor_hidden_dims), dims_text(ours.actor_hidden_dims));
  compare("critic_hidden_dims", dims_text(stored.critic_hidden_dims), dims_text(ours.critic_hidden_dims));
  compare("activation", stored.activation, ours.activation);
  compare("normalize_observations", bool_text(stored.normalize_observations), bool_text(ours.normalize_observations));
  compare("actor", agents_text(stored.agents), agents_text(ours.agents));
  if (agents_text(stored.agents) == agents_text(ours.agents))
    for (std::size_t k = 0; k < stored.agents.size(); ++k) {
      if (stored.agents[k].obs_indices != ours.agents[k].obs_indices)
        differs.push_back("agent " + std::to_string(k + 1) + " obs_indices (other observation entries)");
      if (stored.agents[k].action_indices != ours.agents[k].action_indices)
        differs.push_back("agent " + std::to_string(k + 1) + " action_indices (other joint-action entries)");
    }
  if (differs.empty() && (stored.action_low != ours.action_low || stored.action_high != ours.action_high))
    differs.push_back("action range");
  if (!differs.empty()) {
    std::string msg = where + " does not fit this policy:";
    for (const auto& d : differs) msg += " " + d + ";";
    throw UserError(msg);
  }
}

/// The adopted settings of the stored record, checked: the action distribution, and value normalization with
/// its statistics (fresh ones with `beta` when off).
void adopt_settings(const CheckpointHeader& h, double beta, const std::string& where, LoadedCheckpoint& c) {
  const std::optional<ActionDistribution> distribution = parse_action_distribution(h.action_distribution);
  if (!distribution) throw UserError(where + " is corrupt: action_distribution '" + h.action_distribution + "'");
  c.action_distribution = *distribution;
  c.value_normalization = h.value_normalization;
  c.value_norm = ValueNormalizer(beta);
  if (h.value_normalization) {
    if (!(h.value_norm_beta > 0.0 && h.value_norm_beta < 1.0 && std::isfinite(h.value_norm_running_mean) &&
          std::isfinite(h.value_norm_running_mean_sq) && h.value_norm_debiasing_term >= 0.0 &&
          h.value_norm_debiasing_term <= 1.0))
      throw UserError(where + " is corrupt: bad value normalization statistics");
    c.value_norm.set_state(h.value_norm_beta, h.value_norm_running_mean, h.value_norm_running_mean_sq,
                           h.value_norm_debiasing_term);
  }
}

/// Reads the learner's state (networks, normaliser, learning rate, iteration) into `c`, checked.
void read_state(Reader& in, const CheckpointNets& nets, int64_t obs_dim, const std::string& where,
                LoadedCheckpoint& c) {
  const auto stage = [&](const std::string& key, const torch::Tensor& dst) {
    torch::Tensor t = in.tensor(key);
    if (t.sizes() != dst.sizes() || t.scalar_type() != dst.scalar_type() || !torch::isfinite(t).all().item<bool>())
      throw UserError(where + " is corrupt: '" + key + "' has the wrong shape or non-finite values");
    c.copies.emplace_back(dst, t);
  };
  for (const auto& p : nets.actor->named_parameters()) stage("actor." + p.key(), p.value());
  for (const auto& p : nets.critic->named_parameters()) stage("critic." + p.key(), p.value());
  stage("log_std", nets.log_std);
  c.obs_mean = tensor_vector<double>(in.tensor("normalizer.mean").to(torch::kDouble));
  c.obs_var = tensor_vector<double>(in.tensor("normalizer.var").to(torch::kDouble));
  c.obs_count = in.value("normalizer.count").toDouble();
  const auto& mean = c.obs_mean;
  const auto& var = c.obs_var;
  const bool stats_ok = static_cast<int64_t>(mean.size()) == obs_dim && static_cast<int64_t>(var.size()) == obs_dim &&
                        std::isfinite(c.obs_count) && c.obs_count >= 0.0 &&
                        std::all_of(mean.begin(), mean.end(), [](double x) { return std::isfinite(x); }) &&
                        std::all_of(var.begin(), var.end(), [](double x) { return std::isfinite(x) && x >= 0.0; });
  if (!stats_ok) throw UserError(where + " is corrupt: bad normaliser statistics");
  c.learning_rate = in.value("learning_rate").toDouble();
  if (!(c.learning_rate > 0.0 && std::isfinite(c.learning_rate)))
    throw UserError(where + " is corrupt: bad learning rate");
  c.iteration = static_cast<int>(in.value("iteration").toInt());
}

}  // namespace

CheckpointHeader checkpoint_header(const PpoConfig& cfg, const PolicySpec& spec, const ValueNormalizer& value_norm) {
  CheckpointHeader h;
  h.layout_id = spec.layout_id;
  h.obs_dim = spec.obs_dim;
  h.action_dim = spec.action_dim;
  h.action_low = spec.action_low;
  h.action_high = spec.action_high;
  h.agents = spec.agents;
  h.actor_hidden_dims = to_int64(cfg.actor_hidden_dims);
  h.critic_hidden_dims = to_int64(cfg.critic_hidden_dims);
  h.activation = to_string(cfg.activation);
  h.normalize_observations = cfg.normalize_observations;
  h.action_distribution = to_string(cfg.action_distribution);
  h.value_normalization = cfg.value_normalization;
  h.value_norm_beta = value_norm.beta();
  h.value_norm_running_mean = value_norm.running_mean();
  h.value_norm_running_mean_sq = value_norm.running_mean_sq();
  h.value_norm_debiasing_term = value_norm.debiasing_term();
  return h;
}

void save_checkpoint(const std::string& path, const CheckpointHeader& header, int iteration, double learning_rate,
                     const CheckpointNets& nets, const RunningNormalizer& normalizer,
                     const torch::optim::Adam& optimizer, const at::Generator& gen) {
  torch::serialize::OutputArchive ar;
  ar.write("format", IValue(std::string(kCheckpointFormat)));
  ar.write("iteration", IValue(static_cast<int64_t>(iteration)));
  ar.write("learning_rate", IValue(learning_rate));
  write_header(ar, header);
  for (const auto& p : nets.actor->named_parameters()) ar.write("actor." + p.key(), p.value().detach());
  for (const auto& p : nets.critic->named_parameters()) ar.write("critic." + p.key(), p.value().detach());
  ar.write("log_std", nets.log_std.detach());
  ar.write("normalizer.mean", vector_tensor(normalizer.mean(), torch::kDouble));
  ar.write("normalizer.var", vector_tensor(normalizer.var(), torch::kDouble));
  ar.write("normalizer.count", IValue(normalizer.count()));
  torch::serialize::OutputArchive optimizer_ar;
  optimizer.save(optimizer_ar);
  ar.write("optimizer", optimizer_ar);
  ar.write("rng_state", gen.get_state());

  std::ostringstream archive(std::ios::out | std::ios::binary);
  try {
    ar.save_to(archive);
  } catch (const c10::Error& e) {
    throw UserError("cannot write checkpoint '" + path + "': " + e.what_without_backtrace());
  }
  write_file_atomic(path, with_digest_trailer(std::move(archive).str()));
}

LoadedCheckpoint read_checkpoint(const std::string& path, const CheckpointHeader& ours, const CheckpointNets& nets,
                                 const std::vector<torch::Tensor>& parameters, double value_norm_beta) {
  const std::string where = "checkpoint '" + path + "'";
  const std::string bytes = read_checkpoint_file(path, where);
  const std::string_view archive = checked_archive(bytes, where, false);
  return torch_errors_as_user_errors(where, [&] {
    Reader in;
    in.ar.load_from(archive.data(), archive.size());
    if (in.value("format").toStringRef() != kCheckpointFormat)
      throw UserError(where + " is not a " + kCheckpointFormat + " checkpoint");
    const CheckpointHeader stored = read_header(in, where);
    check_fits(stored, ours, where);
    // Read everything before touching the policy, so that a failed load leaves it as it was.
    LoadedCheckpoint c;
    read_state(in, nets, ours.obs_dim, where, c);
    adopt_settings(stored, value_norm_beta, where, c);
    c.optimizer = std::make_unique<torch::optim::Adam>(parameters, torch::optim::AdamOptions(c.learning_rate));
    torch::serialize::InputArchive optimizer_ar;
    in.ar.read("optimizer", optimizer_ar);
    c.optimizer->load(optimizer_ar);
    c.gen = at::detail::createCPUGenerator();
    c.gen.set_state(in.tensor("rng_state"));
    return c;
  });
}

void resave_checkpoint(const std::string& in, const std::string& out) {
  const std::string where = "checkpoint '" + in + "'";
  const std::string bytes = read_checkpoint_file(in, where);
  const std::string_view archive = checked_archive(bytes, where, true);
  torch_errors_as_user_errors(where, [&] {
    Reader r;
    r.ar.load_from(archive.data(), archive.size());
    if (r.value("format").toStringRef() != kCheckpointFormat)
      throw UserError(where + " is not a " + kCheckpointFormat + " checkpoint");
    read_header(r, where);
  });
  write_file_atomic(out, with_digest_trailer(std::string(archive)));
}

}  // namespace tandem
