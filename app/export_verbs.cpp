#include "export_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/digest.h"
#include "core/error.h"
#include "core/io.h"
#include "env/observation.h"
#include "export/onnx_export.h"
#include "sim/quadruped.h"
#include "train/trainer.h"

namespace tandem::cli {
namespace {

using json = nlohmann::json;

std::string json_line(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

/// A policy to export: its actors (one, or one per agent) and what they are for.
struct Exportable {
  std::string kind;  ///< ppo, mappo or locomotion
  std::string layout_id;
  int obs_dim = 0, action_dim = 0;
  std::vector<MlpPolicy> actors;
  std::vector<AgentSlice> agents;              ///< empty: centralized
  std::vector<float> action_low, action_high;  ///< the range the env clamps the actions to
  std::string activation;
  std::vector<long> hidden;
};

const char* activation_name(MlpPolicy::Activation a) {
  switch (a) {
    case MlpPolicy::Activation::kElu: return "elu";
    case MlpPolicy::Activation::kRelu: return "relu";
    case MlpPolicy::Activation::kTanh: return "tanh";
  }
  return "?";
}

void describe_actor(Exportable& e) {
  const MlpPolicy& a = e.actors.front();
  e.activation = activation_name(a.activation);
  for (std::size_t k = 0; k + 1 < a.weights.size(); ++k) e.hidden.push_back(static_cast<long>(a.weights[k].rows()));
}

/// `path` as a checkpoint of `spec` under `pc`, or the UserError that refused it.
std::unique_ptr<Ppo> try_load(PpoConfig pc, const PolicySpec& spec, const std::string& path, std::string& error) {
  pc.num_threads = 1;
  auto ppo = std::make_unique<Ppo>(pc, spec, 1, 0);
  try {
    ppo->load(path);
  } catch (const UserError& e) {
    error = e.what();
    return nullptr;
  }
  return ppo;
}

Exportable from_ppo(const Ppo& ppo, const std::string& kind) {
  Exportable e;
  const PolicySpec& spec = ppo.spec();
  e.kind = kind;
  e.layout_id = spec.layout_id;
  e.obs_dim = spec.obs_dim;
  e.action_dim = spec.action_dim;
  e.action_low = spec.action_low;
  e.action_high = spec.action_high;
  if (spec.agents.empty()) {
    e.actors.push_back(ppo.export_actor());
  } else {
    e.actors = ppo.export_agent_actors();
    e.agents = spec.agents;
  }
  describe_actor(e);
  return e;
}

/// The policy at `path`: a frozen .mlp, or a .pt checkpoint of the config's centralized PPO policy, of its MAPPO
/// policy or of the locomotion policy, whichever its stored layout is.
Exportable load_exportable(const Config& cfg, const std::string& path) {
  if (std::filesystem::path(path).extension() == ".mlp") {
    Exportable e;
    e.actors.push_back(MlpPolicy::load(path));
    const MlpPolicy& p = e.actors.front();
    e.layout_id = p.layout_id;
    e.obs_dim = p.obs_dim();
    e.action_dim = p.action_dim();
    e.action_low.assign(p.action_low.data(), p.action_low.data() + p.action_low.size());
    e.action_high.assign(p.action_high.data(), p.action_high.data() + p.action_high.size());
    const std::string loco_id = LocomotionLayout::id(cfg.quadruped.height_scan);
    if (p.layout_id == loco_id) {
      e.kind = "locomotion";
    } else if (p.layout_id == carry_layout_id(cfg, "ppo")) {
      e.kind = "ppo";
      e.action_low.assign(e.action_dim, static_cast<float>(cfg.action.v_min));
      e.action_high.assign(e.action_dim, static_cast<float>(cfg.action.v_max));
    } else {
      throw UserError(
          fmt::format("frozen policy '{}' is for layout '{}', neither the locomotion layout '{}' nor this "
                      "config's carrying layout '{}' (pass the config it was trained with, --config)",
                      path, p.layout_id, loco_id, carry_layout_id(cfg, "ppo")));
    }
    if (e.obs_dim != (e.kind == "locomotion" ? LocomotionLayout::obs_dim(cfg.quadruped.height_scan)
                                             : carry_policy_spec(cfg, "ppo").obs_dim) ||
        e.action_dim != (e.kind == "locomotion" ? LocomotionLayout::kActionDim : ObsLayout::kActionDim))
      throw UserError(fmt::format("frozen policy '{}' maps {} -> {}, not the sizes of its layout '{}'", path, e.obs_dim,
                                  e.action_dim, p.layout_id));
    describe_actor(e);
    return e;
  }
  std::string e_ppo, e_mappo, e_loco;
  if (auto p = try_load(carry_ppo_config(cfg, "ppo"), carry_policy_spec(cfg, "ppo"), path, e_ppo))
    return from_ppo(*p, "ppo");
  if (auto p = try_load(carry_ppo_config(cfg, "mappo"), carry_policy_spec(cfg, "mappo"), path, e_mappo))
    return from_ppo(*p, "mappo");
  if (auto p = try_load(cfg.locomotion_task.ppo, locomotion_policy_spec(cfg.quadruped.height_scan), path, e_loco))
    return from_ppo(*p, "locomotion");
  if (e_ppo == e_mappo && e_ppo == e_loco) throw UserError(e_ppo);  // not a checkpoint at all
  while (!e_ppo.empty() && (e_ppo.back() == ';' || e_ppo.back() == ' ')) e_ppo.pop_back();
  throw UserError(
      fmt::format("'{}' is none of the policies this config exports (its centralized PPO policy, its MAPPO "
                  "policy, the locomotion policy); as the centralized one: {}",
                  path, e_ppo));
}

std::vector<std::string> locomotion_observation_names(const HeightScanConfig& scan) {
  std::vector<std::string> n;
  for (const char* a : {"vx", "vy", "wz"}) n.push_back(fmt::format("command.{}", a));
  for (const char* what : {"lin_vel", "ang_vel", "gravity"})
    for (const char* a : {"x", "y", "z"}) n.push_back(fmt::format("{}.{}", what, a));
  for (const char* what : {"q_minus_nominal", "qd"})
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (const char* j : {"HAA", "HFE", "KFE"}) n.push_back(fmt::format("{}.{}_{}", what, leg_name(leg), j));
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const char* j : {"HAA", "HFE", "KFE"})
      n.push_back(fmt::format("last_action.residual.{}_{}", leg_name(leg), j));
  for (int leg = 0; leg < kNumLegs; ++leg) n.push_back(fmt::format("last_action.frequency.{}", leg_name(leg)));
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const char* f : {"cos", "sin"}) n.push_back(fmt::format("phase.{}.{}", leg_name(leg), f));
  for (int k = 0; k < scan.points(); ++k) n.push_back(fmt::format("height_scan.{}_{}", k / scan.ny, k % scan.ny));
  return n;
}

std::vector<std::string> locomotion_action_names() {
  std::vector<std::string> n;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const char* j : {"HAA", "HFE", "KFE"}) n.push_back(fmt::format("residual.{}_{}", leg_name(leg), j));
  for (int leg = 0; leg < kNumLegs; ++leg) n.push_back(fmt::format("frequency.{}", leg_name(leg)));
  return n;
}

std::vector<std::string> carry_action_names() {
  std::vector<std::string> n;
  for (int b = 1; b <= 2; ++b)
    for (const char* a : {"vx", "vy", "wz"}) n.push_back(fmt::format("base{}.{}", b, a));
  return n;
}

std::string number(double v) { return fmt::format("{}", v); }
/// `v` as a JSON array of the floats' shortest decimal forms (0.8, not 0.800000011920929).
std::string float_list(const std::vector<float>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? "," : "", v[i]);
  return s + "]";
}

/// The graph of `e` with the metadata a deployment needs (docs/onnx.md lists the keys).
OnnxPolicy onnx_policy(const Config& cfg, const Exportable& e, const std::string& policy_path) {
  OnnxPolicy g;
  g.obs_dim = e.obs_dim;
  g.action_dim = e.action_dim;
  g.actors = e.actors;
  g.agents = e.agents;
  g.clamp_low = e.action_low;
  g.clamp_high = e.action_high;
  const bool locomotion = e.kind == "locomotion";
  g.name = "tandem_" + e.kind;
  g.doc = locomotion ? "tandem's locomotion policy: one robot's observation -> its 12 joint residuals and 4 gait "
                       "frequency offsets in [-1, 1], as GaitController::apply_action takes them"
                     : "tandem's high-level carrying policy: the pair's observation -> the six object-frame base "
                       "velocities, clamped to [v_min, v_max] as the env and the deploy pipeline send them";
  auto& m = g.metadata;
  const auto add = [&m](const std::string& k, const std::string& v) { m.emplace_back("tandem." + k, v); };
  add("format", "tandem-onnx-policy-v1");
  add("policy", e.kind);
  add("layout_id", e.layout_id);
  add("actor", e.agents.empty()
                   ? "centralized"
                   : "decentralized: one shared MLP per agent on its obs_indices, the agent's one-hot folded into its "
                     "first bias, outputs written to its action_indices");
  add("activation", e.activation);
  add("hidden_dims", json_line(json(e.hidden)));
  add("obs_dim", std::to_string(e.obs_dim));
  add("obs_names", json_line(json(locomotion ? locomotion_observation_names(cfg.quadruped.height_scan)
                                             : ObsLayout::from_config(cfg.observation).names())));
  add("action_dim", std::to_string(e.action_dim));
  add("action_names", json_line(json(locomotion ? locomotion_action_names() : carry_action_names())));
  add("action_low", float_list(e.action_low));
  add("action_high", float_list(e.action_high));
  if (!e.agents.empty()) {
    json agents = json::array();
    for (const AgentSlice& s : e.agents)
      agents.push_back({{"obs_indices", s.obs_indices}, {"action_indices", s.action_indices}});
    add("agents", json_line(agents));
  }
  if (locomotion) {
    add("action_frame",
        "12 joint-position residuals (x gait.residual_scale rad) on the TG's targets, then 4 leg "
        "frequency offsets (x gait.frequency_scale Hz), legs LF, RF, LH, RH");
    add("gait.residual_scale_rad", number(cfg.gait.residual_scale));
    add("gait.frequency_scale_hz", number(cfg.gait.frequency_scale));
    add("decision_rate_hz", number(1.0 / cfg.gait.policy_dt));
  } else {
    const ObsLayout l = ObsLayout::from_config(cfg.observation);
    add("action_frame", "object frame: base 1 (vx, vy, wz), then base 2 [m/s, rad/s]");
    add("decision_rate_hz", number(cfg.sim.hl_rate_hz));
    add("bar_length_m", number(cfg.system.L));
    add("height_map.first_index", std::to_string(ObsLayout::kHeightMap));
    add("height_map.H_m", number(cfg.observation.H));
    add("height_map.W_m", number(cfg.observation.W));
    add("height_map.h_res_m", number(l.h_res));
    add("height_map.nx", std::to_string(l.nx));
    add("height_map.ny", std::to_string(l.ny));
    add("height_map.index",
        "first_index + i * ny + j at object-frame x = (i - (nx-1)/2) h_res, y = (j - (ny-1)/2) h_res");
    add("height_map.motion", l.motion ? "true" : "false");
    if (l.motion) {
      add("height_map.motion_first_index", std::to_string(l.motion_offset()));
      add("height_map.motion_delay_s", number(cfg.observation.motion_delay_s));
    }
  }
  add("config", cfg.source);
  add("config_sha256", to_hex(sha256(cfg.resolved_yaml)));
  add("checkpoint", std::filesystem::path(policy_path).filename().string());
  add("checkpoint_sha256", to_hex(sha256(read_file(policy_path))));
  add("opset", std::to_string(kOnnxOpset));
  return g;
}

const char* kind_text(const std::string& kind) {
  return kind == "ppo" ? "centralized PPO" : kind == "mappo" ? "decentralized MAPPO" : "locomotion";
}

int run_export(const std::string& config_path, const std::string& policy, std::string format, const std::string& out) {
  if (format.empty()) format = std::filesystem::path(out).extension() == ".onnx" ? "onnx" : "mlp";
  const Config cfg = load_cli_config(config_path);
  const Exportable e = load_exportable(cfg, policy);
  if (format == "mlp") {
    if (!e.agents.empty())
      throw UserError(
          fmt::format("'{}' is a decentralized (MAPPO) policy, whose per-agent actors one .mlp cannot "
                      "hold: export it with --format onnx",
                      policy));
    e.actors.front().save(out);
    const MlpPolicy& p = e.actors.front();
    std::printf("wrote %s: %d observations -> %d actions, %zu layers, layout '%s'\n", out.c_str(), p.obs_dim(),
                p.action_dim(), p.weights.size(), p.layout_id.c_str());
    return 0;
  }
  const OnnxPolicy g = onnx_policy(cfg, e, policy);
  const std::string bytes = onnx_model_bytes(g);
  write_file_atomic(out, bytes);
  const OnnxModelSummary s = summarize_onnx_model(bytes);
  std::printf(
      "wrote %s (ONNX, opset %d, %zu nodes): %s policy, '%s' [%s, %ld] -> '%s' [%s, %ld], %zu metadata keys, "
      "layout '%s'\n",
      out.c_str(), s.opset, s.nodes, kind_text(e.kind), s.input.c_str(), s.batch_dim.c_str(), s.obs_dim,
      s.output.c_str(), s.batch_dim.c_str(), s.action_dim, s.metadata.size(), e.layout_id.c_str());
  return 0;
}

}  // namespace

void add_export_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* cmd = app.add_subcommand(
      "export",
      "write a trained policy as a frozen .mlp (core/MlpPolicy) or as an ONNX graph for ONNX Runtime (docs/onnx.md)");
  cmd->footer(
      "Formats: mlp  tandem's frozen actor (the deploy pipeline, the ROS node; centralized PPO and locomotion).\n"
      "         onnx one graph, input 'obs' [batch, obs_dim] float (raw observations), output 'actions'\n"
      "              [batch, action_dim]: normaliser, clip, MLP, scaled tanh and the env's clamp folded in, so\n"
      "              actions = graph(obs) is what tandem's deterministic policy sends. IR 8, opset 17. MAPPO:\n"
      "              one graph on the joint observation (a Gather of each agent's indices, the shared actor,\n"
      "              the actions concatenated in the env's order).\n"
      "The policy (.pt) is told apart by the layout stored in it: this config's centralized PPO policy, its MAPPO\n"
      "policy, or the locomotion policy; a .mlp exports as the policy of its layout.\n"
      "ONNX metadata_props (all 'tandem.'-prefixed; lists are JSON): format, policy (ppo|mappo|locomotion),\n"
      "layout_id, actor, activation, hidden_dims, obs_dim, obs_names, action_dim, action_names, action_low,\n"
      "action_high (the clamp), agents (MAPPO: obs_indices, action_indices), action_frame, decision_rate_hz;\n"
      "carrying policies also bar_length_m and height_map.{first_index, H_m, W_m, h_res_m, nx, ny, index, motion,\n"
      "motion_first_index, motion_delay_s}; the locomotion policy gait.residual_scale_rad and\n"
      "gait.frequency_scale_hz; config, config_sha256 (of the resolved config), checkpoint, checkpoint_sha256 (of\n"
      "the policy file, as sha256sum prints it), opset.");
  struct Flags {
    std::string policy, format, out;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--policy", f->policy,
                  "checkpoint (.pt: centralized PPO, MAPPO or locomotion) or frozen actor (.mlp)")
      ->transform(input_file())
      ->required();
  cmd->add_option("--format", f->format, "mlp or onnx (default: onnx when --out ends in .onnx, else mlp)")
      ->check(CLI::IsMember({"mlp", "onnx"}));
  cmd->add_option("--out", f->out, "output file (.mlp or .onnx)")->required();
  verbs.add(cmd, [&inv, f] { return run_export(inv.config, f->policy, f->format, f->out); });
}

}  // namespace tandem::cli
