// The ONNX graph of export/onnx_export.h, built node by node with the protobuf classes of Debian's libonnx-dev:
//   obs -> [Gather of agent k's indices] -> Sub mean -> Div denom -> Clip +-obs_clip -> (Gemm, activation)* -> Gemm
//       -> Tanh -> Add 1 -> Mul 0.5 -> Mul (high - low) -> Add low -> [Concat, Gather to the joint order]
//       -> Max clamp_low -> Min clamp_high -> actions
// in the order MlpPolicy::act evaluates its float expressions, so that the runtime's actions differ from tandem's
// by float rounding of tanh, exp and the dot products only. Identical initializers (a decentralized actor's
// shared layers) are stored once.
#include "export/onnx_export.h"

#include <fmt/format.h>
#include <onnx/checker.h>
#include <onnx/onnx_pb.h>
#include <onnx/shape_inference/implementation.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "core/error.h"
#include "core/io.h"

namespace tandem {
namespace {

bool finite(const Eigen::MatrixXf& m) { return m.allFinite(); }

std::string actor_problem(const MlpPolicy& a, std::size_t k) {
  const std::string bad = a.inconsistency();
  if (!bad.empty()) return fmt::format("actor {} is inconsistent: {}", k, bad);
  for (std::size_t i = 0; i < a.weights.size(); ++i)
    if (!finite(a.weights[i]) || !a.biases[i].allFinite()) return fmt::format("actor {} layer {} is not finite", k, i);
  if (!a.obs_mean.allFinite() || !a.obs_denom.allFinite() || !std::isfinite(a.obs_clip) || !(a.obs_clip > 0.0f))
    return fmt::format("actor {}'s normaliser is not finite", k);
  if (!a.action_low.allFinite() || !a.action_high.allFinite())
    return fmt::format("actor {}'s action range is not finite", k);
  return "";
}

/// Builds the graph: named values, deduplicated initializers, nodes.
class GraphBuilder {
 public:
  explicit GraphBuilder(onnx::GraphProto* g) : g_(g) {}

  /// A float initializer of `dims` holding `values` (row-major), stored once per distinct content.
  std::string floats(const std::string& hint, const std::vector<int64_t>& dims, const std::vector<float>& values) {
    std::string bytes(values.size() * sizeof(float), '\0');
    if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
    return initializer(hint, dims, onnx::TensorProto::FLOAT, std::move(bytes));
  }
  std::string scalar(const std::string& hint, float v) { return floats(hint, {}, {v}); }
  std::string vector(const std::string& hint, const Eigen::VectorXf& v) {
    return floats(hint, {static_cast<int64_t>(v.size())}, std::vector<float>(v.data(), v.data() + v.size()));
  }
  /// A [rows, cols] initializer of `m`, row-major (Eigen stores column-major).
  std::string matrix(const std::string& hint, const Eigen::MatrixXf& m) {
    std::vector<float> v(static_cast<std::size_t>(m.size()));
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) v[static_cast<std::size_t>(r * m.cols() + c)] = m(r, c);
    return floats(hint, {static_cast<int64_t>(m.rows()), static_cast<int64_t>(m.cols())}, v);
  }
  std::string indices(const std::string& hint, const std::vector<int>& idx) {
    std::vector<int64_t> v(idx.begin(), idx.end());
    std::string bytes(v.size() * sizeof(int64_t), '\0');
    if (!v.empty()) std::memcpy(bytes.data(), v.data(), bytes.size());
    return initializer(hint, {static_cast<int64_t>(v.size())}, onnx::TensorProto::INT64, std::move(bytes));
  }

  /// A node of `op` on `inputs`; returns its output's name (`out` when given, else a fresh one).
  std::string node(const std::string& op, const std::vector<std::string>& inputs, const std::string& hint,
                   const std::string& out = "") {
    onnx::NodeProto* n = g_->add_node();
    n->set_op_type(op);
    n->set_name(unique(hint));
    for (const std::string& i : inputs) n->add_input(i);
    const std::string o = out.empty() ? n->name() + ":0" : out;
    n->add_output(o);
    last_ = n;
    return o;
  }
  void attr_int(const std::string& name, int64_t v) {
    onnx::AttributeProto* a = last_->add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INT);
    a->set_i(v);
  }
  void attr_float(const std::string& name, float v) {
    onnx::AttributeProto* a = last_->add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::FLOAT);
    a->set_f(v);
  }

 private:
  std::string unique(const std::string& hint) {
    const int n = used_[hint]++;
    return n == 0 ? hint : fmt::format("{}_{}", hint, n);
  }
  std::string initializer(const std::string& hint, const std::vector<int64_t>& dims, int type, std::string bytes) {
    std::string key = std::to_string(type) + ":";
    for (int64_t d : dims) key += std::to_string(d) + ",";
    key += ":" + bytes;
    if (auto it = by_content_.find(key); it != by_content_.end()) return it->second;
    onnx::TensorProto* t = g_->add_initializer();
    t->set_name(unique(hint));
    t->set_data_type(type);
    for (int64_t d : dims) t->add_dims(d);
    t->set_raw_data(std::move(bytes));
    by_content_.emplace(std::move(key), t->name());
    return t->name();
  }

  onnx::GraphProto* g_;
  onnx::NodeProto* last_ = nullptr;
  std::map<std::string, int> used_;
  std::map<std::string, std::string> by_content_;
};

/// The nodes of one actor on `x` ([batch, actor.obs_dim()]); returns its actions' name.
std::string actor_nodes(GraphBuilder& b, const MlpPolicy& a, const std::string& prefix, std::string x) {
  x = b.node("Sub", {x, b.vector(prefix + "obs_mean", a.obs_mean)}, prefix + "normalize/sub");
  x = b.node("Div", {x, b.vector(prefix + "obs_denom", a.obs_denom)}, prefix + "normalize/div");
  x = b.node("Clip", {x, b.scalar("obs_clip_low", -a.obs_clip), b.scalar("obs_clip_high", a.obs_clip)},
             prefix + "normalize/clip");
  for (std::size_t k = 0; k < a.weights.size(); ++k) {
    const std::string layer = fmt::format("{}layer{}", prefix, k);
    x = b.node("Gemm", {x, b.matrix(layer + "/weight", a.weights[k]), b.vector(layer + "/bias", a.biases[k])},
               layer + "/gemm");
    b.attr_int("transB", 1);
    if (k + 1 == a.weights.size()) break;
    switch (a.activation) {
      case MlpPolicy::Activation::kElu:
        x = b.node("Elu", {x}, layer + "/elu");
        b.attr_float("alpha", 1.0f);
        break;
      case MlpPolicy::Activation::kRelu: x = b.node("Relu", {x}, layer + "/relu"); break;
      case MlpPolicy::Activation::kTanh: x = b.node("Tanh", {x}, layer + "/tanh"); break;
    }
  }
  // a = low + 0.5 (tanh(y) + 1) (high - low), evaluated as MlpPolicy::act does.
  const Eigen::VectorXf range = a.action_high - a.action_low;
  x = b.node("Tanh", {x}, prefix + "squash/tanh");
  x = b.node("Add", {x, b.scalar("one", 1.0f)}, prefix + "squash/add_one");
  x = b.node("Mul", {x, b.scalar("half", 0.5f)}, prefix + "squash/half");
  x = b.node("Mul", {x, b.vector(prefix + "action_range", range)}, prefix + "squash/range");
  return b.node("Add", {x, b.vector(prefix + "action_low", a.action_low)}, prefix + "squash/low");
}

void set_float_tensor_type(onnx::ValueInfoProto* v, const std::string& name, const std::string& batch, int64_t dim) {
  v->set_name(name);
  onnx::TypeProto_Tensor* t = v->mutable_type()->mutable_tensor_type();
  t->set_elem_type(onnx::TensorProto::FLOAT);
  t->mutable_shape()->add_dim()->set_dim_param(batch);
  t->mutable_shape()->add_dim()->set_dim_value(dim);
}

onnx::ModelProto build_model(const OnnxPolicy& p) {
  onnx::ModelProto m;
  m.set_ir_version(kOnnxIrVersion);
  m.set_producer_name("tandem");
  m.set_model_version(1);
  m.set_doc_string(p.doc);
  onnx::OperatorSetIdProto* opset = m.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOnnxOpset);
  for (const auto& [k, v] : p.metadata) {
    onnx::StringStringEntryProto* e = m.add_metadata_props();
    e->set_key(k);
    e->set_value(v);
  }
  onnx::GraphProto* g = m.mutable_graph();
  g->set_name(p.name.empty() ? "tandem_policy" : p.name);
  set_float_tensor_type(g->add_input(), kOnnxInput, "batch", p.obs_dim);
  set_float_tensor_type(g->add_output(), kOnnxOutput, "batch", p.action_dim);

  GraphBuilder b(g);
  std::string a;
  if (p.agents.empty()) {
    a = actor_nodes(b, p.actors[0], "", kOnnxInput);
  } else {
    std::vector<std::string> parts;
    std::vector<int> joint_from(static_cast<std::size_t>(p.action_dim));
    int col = 0;
    for (std::size_t k = 0; k < p.agents.size(); ++k) {
      const std::string prefix = fmt::format("agent{}/", k + 1);
      const std::string local =
          b.node("Gather", {kOnnxInput, b.indices(prefix + "obs_indices", p.agents[k].obs_indices)}, prefix + "gather");
      b.attr_int("axis", 1);
      parts.push_back(actor_nodes(b, p.actors[k], prefix, local));
      for (int j : p.agents[k].action_indices) joint_from[static_cast<std::size_t>(j)] = col++;
    }
    a = b.node("Concat", parts, "joint/concat");
    b.attr_int("axis", 1);
    bool identity = true;
    for (int j = 0; j < p.action_dim; ++j) identity = identity && joint_from[static_cast<std::size_t>(j)] == j;
    if (!identity) {
      a = b.node("Gather", {a, b.indices("joint/order", joint_from)}, "joint/order");
      b.attr_int("axis", 1);
    }
  }
  const auto bounds = [&](const std::vector<float>& v) {
    return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXf>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  a = b.node("Max", {a, b.vector("clamp_low", bounds(p.clamp_low))}, "clamp/max");
  b.node("Min", {a, b.vector("clamp_high", bounds(p.clamp_high))}, "clamp/min", kOnnxOutput);
  return m;
}

}  // namespace

std::string onnx_policy_problem(const OnnxPolicy& p) {
  if (p.obs_dim < 1 || p.action_dim < 1)
    return fmt::format("needs observations and actions, has {} and {}", p.obs_dim, p.action_dim);
  if (p.actors.empty()) return "has no actor";
  for (std::size_t k = 0; k < p.actors.size(); ++k)
    if (std::string bad = actor_problem(p.actors[k], k); !bad.empty()) return bad;
  if (p.agents.empty()) {
    if (p.actors.size() != 1) return fmt::format("a centralized policy has one actor, not {}", p.actors.size());
    const MlpPolicy& a = p.actors[0];
    if (a.obs_dim() != p.obs_dim || a.action_dim() != p.action_dim)
      return fmt::format("the actor maps {} -> {}, the policy {} -> {}", a.obs_dim(), a.action_dim(), p.obs_dim,
                         p.action_dim);
  } else {
    if (p.actors.size() != p.agents.size())
      return fmt::format("{} agents but {} actors", p.agents.size(), p.actors.size());
    std::vector<int> covered(static_cast<std::size_t>(p.action_dim), 0);
    for (std::size_t k = 0; k < p.agents.size(); ++k) {
      const AgentSlice& s = p.agents[k];
      const MlpPolicy& a = p.actors[k];
      if (a.obs_dim() != static_cast<int>(s.obs_indices.size()) ||
          a.action_dim() != static_cast<int>(s.action_indices.size()))
        return fmt::format("agent {}'s actor maps {} -> {}, its slice {} -> {}", k, a.obs_dim(), a.action_dim(),
                           s.obs_indices.size(), s.action_indices.size());
      for (int i : s.obs_indices)
        if (i < 0 || i >= p.obs_dim) return fmt::format("agent {} observes index {} of {}", k, i, p.obs_dim);
      for (int j : s.action_indices) {
        if (j < 0 || j >= p.action_dim) return fmt::format("agent {} writes action {} of {}", k, j, p.action_dim);
        ++covered[static_cast<std::size_t>(j)];
      }
    }
    for (int j = 0; j < p.action_dim; ++j)
      if (covered[static_cast<std::size_t>(j)] != 1)
        return fmt::format("joint action {} is written by {} agents, not one", j, covered[static_cast<std::size_t>(j)]);
  }
  if (static_cast<int>(p.clamp_low.size()) != p.action_dim || static_cast<int>(p.clamp_high.size()) != p.action_dim)
    return fmt::format("the clamp has {} and {} bounds for {} actions", p.clamp_low.size(), p.clamp_high.size(),
                       p.action_dim);
  for (int j = 0; j < p.action_dim; ++j) {
    const float lo = p.clamp_low[static_cast<std::size_t>(j)], hi = p.clamp_high[static_cast<std::size_t>(j)];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
      return fmt::format("action {}'s clamp [{}, {}] is not a finite range", j, lo, hi);
  }
  std::set<std::string> keys;
  for (const auto& [k, v] : p.metadata) {
    if (k.empty()) return "a metadata key is empty";
    if (!keys.insert(k).second) return fmt::format("metadata key '{}' appears twice", k);
  }
  return "";
}

std::string onnx_model_bytes(const OnnxPolicy& p) {
  if (const std::string bad = onnx_policy_problem(p); !bad.empty())
    throw UserError("cannot export the policy to ONNX: it " + bad);
  onnx::ModelProto m = build_model(p);
  try {
    onnx::checker::check_model(m);
    onnx::shape_inference::InferShapes(m, onnx::OpSchemaRegistry::Instance(),
                                       onnx::ShapeInferenceOptions(/*check_type=*/true, /*strict=*/1));
  } catch (const std::exception& e) {
    // The builder's bug, not the user's: the graph of a consistent policy always checks.
    TANDEM_CHECK(false, std::string("the exported ONNX graph does not check: ") + e.what());
  }
  std::string bytes;
  TANDEM_CHECK(m.SerializeToString(&bytes), "serializing the ONNX ModelProto failed");
  return bytes;
}

void save_onnx_policy(const OnnxPolicy& p, const std::string& path) { write_file_atomic(path, onnx_model_bytes(p)); }

OnnxModelSummary summarize_onnx_model(const std::string& bytes) {
  onnx::ModelProto m;
  if (!m.ParseFromString(bytes)) throw UserError("not an ONNX model: the bytes do not parse as a ModelProto");
  OnnxModelSummary s;
  const onnx::GraphProto& g = m.graph();
  const auto dims = [](const onnx::ValueInfoProto& v, std::string* batch) -> long {
    const auto& shape = v.type().tensor_type().shape();
    if (shape.dim_size() != 2) return -1;
    if (batch) *batch = shape.dim(0).dim_param();
    return static_cast<long>(shape.dim(1).dim_value());
  };
  if (g.input_size() > 0) {
    s.input = g.input(0).name();
    s.obs_dim = dims(g.input(0), &s.batch_dim);
  }
  if (g.output_size() > 0) {
    s.output = g.output(0).name();
    s.action_dim = dims(g.output(0), nullptr);
  }
  for (const auto& o : m.opset_import())
    if (o.domain().empty()) s.opset = static_cast<int>(o.version());
  s.ir_version = static_cast<long>(m.ir_version());
  s.nodes = static_cast<std::size_t>(g.node_size());
  s.initializers = static_cast<std::size_t>(g.initializer_size());
  for (const auto& e : m.metadata_props()) s.metadata.emplace_back(e.key(), e.value());
  return s;
}

}  // namespace tandem
