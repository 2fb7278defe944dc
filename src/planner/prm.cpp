// The configuration planner of prm.h on OMPL 1.5: a compound state space (R^2 object position, SO(2) object
// yaw, R^2 relative yaws), our collision checks as OMPL's state validity and motion validation, a seeded
// valid-state sampler, and og::PRM opened up (a subclass) to grow a fixed-size roadmap and query it once.
#include "planner/prm.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"

namespace tandem {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

/// The share of planner.plan_timeout_s a roadmap may grow for; goal milestones and shortcuts get the rest.
constexpr double kGrowthShare = 0.8;

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// State layout: subspace 0 = object (x, y), 1 = object yaw, 2 = (psi_obj_base1, psi_obj_base2).
std::shared_ptr<ob::CompoundStateSpace> make_space(const PlannerConfig& cfg, const OrientedRect& region) {
  auto xy = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds b(2);
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (const Vec2& c : region.corners()) {
    lo_x = std::min(lo_x, c.x());
    hi_x = std::max(hi_x, c.x());
    lo_y = std::min(lo_y, c.y());
    hi_y = std::max(hi_y, c.y());
  }
  b.setLow(0, lo_x);
  b.setHigh(0, hi_x);
  b.setLow(1, lo_y);
  b.setHigh(1, hi_y);
  xy->setBounds(b);
  auto psi = std::make_shared<ob::RealVectorStateSpace>(2);
  psi->setBounds(-cfg.psi_max_deg * kDegToRad, cfg.psi_max_deg * kDegToRad);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(xy, 1.0);
  space->addSubspace(std::make_shared<ob::SO2StateSpace>(), cfg.yaw_weight);
  space->addSubspace(psi, cfg.psi_weight);
  space->lock();
  return space;
}

SystemConfiguration to_configuration(const ob::State* s) {
  const auto* c = s->as<ob::CompoundState>();
  const double* xy = c->as<ob::RealVectorStateSpace::StateType>(0)->values;
  const double yaw = c->as<ob::SO2StateSpace::StateType>(1)->value;
  const double* psi = c->as<ob::RealVectorStateSpace::StateType>(2)->values;
  return {SE2{xy[0], xy[1], yaw}, psi[0], psi[1]};
}

void from_configuration(const SystemConfiguration& q, ob::State* s) {
  auto* c = s->as<ob::CompoundState>();
  double* xy = c->as<ob::RealVectorStateSpace::StateType>(0)->values;
  xy[0] = q.object.x;
  xy[1] = q.object.y;
  c->as<ob::SO2StateSpace::StateType>(1)->value = wrap_angle(q.object.yaw);
  double* psi = c->as<ob::RealVectorStateSpace::StateType>(2)->values;
  psi[0] = q.psi_obj_base1;
  psi[1] = q.psi_obj_base2;
}

/// Uniform configurations over the region (a rotated rectangle), yaw and relative yaws, from our own rng.
class RegionSampler : public ob::ValidStateSampler {
 public:
  RegionSampler(const ob::SpaceInformation* si, const OrientedRect& region, double psi_max, std::mt19937_64* rng)
      : ob::ValidStateSampler(si), region_(region), psi_max_(psi_max), rng_(rng) {
    name_ = "tandem_region";
  }
  bool sample(ob::State* state) override {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec2 p = region_.centre + rotate({u(*rng_) * region_.half_x, u(*rng_) * region_.half_y}, region_.yaw);
    from_configuration({SE2{p.x(), p.y(), u(*rng_) * std::numbers::pi}, u(*rng_) * psi_max_, u(*rng_) * psi_max_},
                       state);
    return si_->isValid(state);
  }
  bool sampleNear(ob::State* state, const ob::State* near, double distance) override {
    // PRM's growth step never asks for it; its expansion step (not used here) would.
    si_->copyState(state, near);
    return si_->isValid(state);
  }

 private:
  OrientedRect region_;
  double psi_max_;
  std::mt19937_64* rng_;
};

/// An edge is valid when it is no longer than max_edge and `steps` evenly spaced inner states and its end
/// state are valid (the paper's interpolation steps).
class StepMotionValidator : public ob::MotionValidator {
 public:
  StepMotionValidator(ob::SpaceInformation* si, double max_edge, int steps)
      : ob::MotionValidator(si), max_edge_(max_edge), steps_(steps) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(s1, s2, unused);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (si_->distance(s1, s2) > max_edge_ || !si_->isValid(s2)) {
      ++invalid_;
      return false;
    }
    ob::State* work = si_->allocState();
    bool ok = true;
    for (int k = 1; k <= steps_ && ok; ++k) {
      const double t = static_cast<double>(k) / (steps_ + 1);
      si_->getStateSpace()->interpolate(s1, s2, t, work);
      if (!si_->isValid(work)) {
        ok = false;
        if (last_valid.first) {
          si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k - 1) / (steps_ + 1), last_valid.first);
        }
        last_valid.second = static_cast<double>(k - 1) / (steps_ + 1);
      }
    }
    si_->freeState(work);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  double max_edge_;
  int steps_;
};

/// og::PRM with its roadmap internals reachable: grow to a milestone count, add start and goal milestones,
/// test connectivity and extract a shortest roadmap path.
class OpenPrm : public og::PRM {
 public:
  explicit OpenPrm(const ob::SpaceInformationPtr& si) : og::PRM(si) {}
  /// Grows the roadmap until it holds `count` milestones or `deadline` passes.
  void grow_to(unsigned long count, Clock::time_point deadline) {
    growRoadmap(ob::PlannerTerminationCondition([&] { return milestoneCount() >= count || Clock::now() > deadline; }));
  }
  Vertex add(const ob::State* s) { return addMilestone(si_->cloneState(s)); }
  bool connected(Vertex a, Vertex b) { return sameComponent(a, b); }
  ob::PathPtr path(Vertex a, Vertex b) { return constructSolution(a, b); }
  const ob::State* state(Vertex v) const { return stateProperty_[v]; }
};

/// A set-up PRM on `si` with k nearest neighbours, its problem holding `start` (PRM's setup needs one).
std::unique_ptr<OpenPrm> make_prm(const ob::SpaceInformationPtr& si, const ob::ScopedState<>& start, int k) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  auto prm = std::make_unique<OpenPrm>(si);
  prm->setMaxNearestNeighbors(static_cast<unsigned>(k));
  prm->setProblemDefinition(pdef);
  prm->setup();
  return prm;
}

void silence_ompl() {
  static const bool done = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)done;
}

}  // namespace

const char* plan_status_name(PlanStatus s) {
  switch (s) {
    case PlanStatus::kReachedGoal: return "reached_goal";
    case PlanStatus::kProgress: return "progress";
    case PlanStatus::kNoPath: return "no_path";
  }
  panic("unknown plan status");
}

struct ConfigurationPlanner::Impl {
  PlannerConfig cfg;
  SystemGeometry geometry;
  int n_samples;
  std::mt19937_64 rng;
  Roadmap roadmap;
  std::shared_ptr<ob::CompoundStateSpace> metric_space;  // unbounded copy for distance()
};

ConfigurationPlanner::ConfigurationPlanner(const PlannerConfig& cfg, const SystemGeometry& geometry, int n_samples,
                                           std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  silence_ompl();
  impl_->cfg = cfg;
  impl_->geometry = geometry;
  impl_->n_samples = n_samples > 0 ? n_samples : cfg.n_samples;
  impl_->rng.seed(seed);
  TANDEM_CHECK(impl_->n_samples >= 1, "planner needs at least one sample");
  impl_->metric_space = make_space(cfg, OrientedRect{{0.0, 0.0}, 1.0, 1.0, 0.0});
}

ConfigurationPlanner::~ConfigurationPlanner() = default;

int ConfigurationPlanner::n_samples() const { return impl_->n_samples; }
const Roadmap& ConfigurationPlanner::last_roadmap() const { return impl_->roadmap; }

double ConfigurationPlanner::distance(const SystemConfiguration& a, const SystemConfiguration& b) const {
  const auto& space = impl_->metric_space;
  ob::State* sa = space->allocState();
  ob::State* sb = space->allocState();
  from_configuration(a, sa);
  from_configuration(b, sb);
  const double d = space->distance(sa, sb);
  space->freeState(sa);
  space->freeState(sb);
  return d;
}

namespace {

/// The space information of one plan: states valid inside `req.region` and clear of `req.obstacles`, edges
/// checked at the paper's interpolation steps, configurations sampled over the region from `rng`.
ob::SpaceInformationPtr plan_space(const PlannerConfig& cfg, const SystemGeometry& geometry, const PlanRequest& req,
                                   std::mt19937_64* rng) {
  auto si = std::make_shared<ob::SpaceInformation>(make_space(cfg, req.region));
  const OrientedRect region = req.region;
  const std::vector<Box> obstacles = req.obstacles;
  si->setStateValidityChecker([geometry, region, obstacles](const ob::State* s) {
    const SystemConfiguration q = to_configuration(s);
    return region.contains(q.object.position()) && !system_collides(q, geometry, obstacles);
  });
  si->setMotionValidator(std::make_shared<StepMotionValidator>(si.get(), cfg.max_edge, cfg.interpolation_steps));
  const double psi_max = cfg.psi_max_deg * kDegToRad;
  si->setValidStateSamplerAllocator([region, psi_max, rng](const ob::SpaceInformation* s) -> ob::ValidStateSamplerPtr {
    return std::make_shared<RegionSampler>(s, region, psi_max, rng);
  });
  si->setup();
  return si;
}

/// Goal milestones: configurations at the target (any yaw and relative yaws), when it lies in the region.
std::vector<og::PRM::Vertex> add_goals(OpenPrm& prm, const ob::SpaceInformationPtr& si, const PlannerConfig& cfg,
                                       const PlanRequest& req, std::mt19937_64& rng, Clock::time_point deadline) {
  std::vector<og::PRM::Vertex> goals;
  if (!req.region.contains(req.target)) return goals;
  const double psi_max = cfg.psi_max_deg * kDegToRad;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ob::ScopedState<> g(si->getStateSpace());
  for (int k = 0; k < cfg.goal_samples && (k == 0 || Clock::now() < deadline); ++k) {
    from_configuration(
        {SE2{req.target.x(), req.target.y(), u(rng) * std::numbers::pi}, u(rng) * psi_max, u(rng) * psi_max}, g.get());
    if (si->isValid(g.get())) goals.push_back(prm.add(g.get()));
  }
  return goals;
}

/// The roadmap vertex a plan heads for: the connected goal milestone nearest to the start, else (best effort)
/// the connected vertex nearest to the target when nearer than the start, else the start itself.
struct PlanTarget {
  og::PRM::Vertex vertex;
  bool reached = false;  ///< a goal milestone
};

PlanTarget choose_target(OpenPrm& prm, const ob::SpaceInformationPtr& si, const ob::State* start,
                         og::PRM::Vertex start_v, const std::vector<og::PRM::Vertex>& goals, const PlanRequest& req) {
  PlanTarget t{start_v, false};
  double best = std::numeric_limits<double>::infinity();
  for (const auto g : goals) {
    if (!prm.connected(start_v, g)) continue;
    const double d = si->distance(start, prm.state(g));
    if (d < best) {
      best = d;
      t = {g, true};
    }
  }
  if (t.reached || !req.best_effort) return t;
  best = (req.start.object.position() - req.target).norm();
  for (const auto v : boost::make_iterator_range(boost::vertices(prm.getRoadmap()))) {
    if (v == start_v || !prm.connected(start_v, v)) continue;
    const double d = (to_configuration(prm.state(v)).object.position() - req.target).norm();
    if (d < best) {
      best = d;
      t.vertex = v;
    }
  }
  return t;
}

/// Shortcutting, the usual PRM post-processing: a random pair of via configurations two or more apart is
/// joined straight when every configuration between them at max_step is valid.
void shortcut(std::vector<const ob::State*>& via, const ob::SpaceInformationPtr& si, const PlannerConfig& cfg,
              std::mt19937_64& rng, Clock::time_point deadline) {
  ob::State* work = si->allocState();
  // Every configuration within max_step along the straight line a-b is valid.
  const auto segment_valid = [&](const ob::State* a, const ob::State* b) {
    const int n = std::max(1, static_cast<int>(std::ceil(si->distance(a, b) / cfg.max_step)));
    for (int j = 1; j < n; ++j) {
      si->getStateSpace()->interpolate(a, b, static_cast<double>(j) / n, work);
      if (!si->isValid(work)) return false;
    }
    return true;
  };
  for (int it = 0; it < cfg.shortcut_iterations && via.size() > 2 && Clock::now() < deadline; ++it) {
    std::uniform_int_distribution<std::size_t> pick(0, via.size() - 1);
    std::size_t i = pick(rng), j = pick(rng);
    if (i > j) std::swap(i, j);
    if (j - i < 2 || !segment_valid(via[i], via[j])) continue;
    via.erase(via.begin() + static_cast<std::ptrdiff_t>(i) + 1, via.begin() + static_cast<std::ptrdiff_t>(j));
  }
  si->freeState(work);
}

/// Densify: `start`, then successive configurations within max_step in the planner's metric along `via`.
std::vector<SystemConfiguration> densify(const std::vector<const ob::State*>& via, const ob::SpaceInformationPtr& si,
                                         const PlannerConfig& cfg, const SystemConfiguration& start) {
  std::vector<SystemConfiguration> path{start};
  ob::State* work = si->allocState();
  for (std::size_t k = 1; k < via.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::ceil(si->distance(via[k - 1], via[k]) / cfg.max_step)));
    for (int j = 1; j <= n; ++j) {
      si->getStateSpace()->interpolate(via[k - 1], via[k], static_cast<double>(j) / n, work);
      path.push_back(to_configuration(work));
    }
  }
  si->freeState(work);
  return path;
}

/// The roadmap path from `start_v` to `target_v`, shortcut and densified; empty when there is none.
std::vector<SystemConfiguration> roadmap_path(OpenPrm& prm, const ob::SpaceInformationPtr& si, const PlannerConfig& cfg,
                                              og::PRM::Vertex start_v, og::PRM::Vertex target_v,
                                              const SystemConfiguration& start, std::mt19937_64& rng,
                                              Clock::time_point deadline) {
  if (target_v == start_v) return {};
  const ob::PathPtr path = prm.path(start_v, target_v);
  const auto* geometric = path ? path->as<og::PathGeometric>() : nullptr;
  if (!geometric || geometric->getStateCount() < 1) return {};
  std::vector<const ob::State*> via;
  for (std::size_t k = 0; k < geometric->getStateCount(); ++k) via.push_back(geometric->getState(k));
  shortcut(via, si, cfg, rng, deadline);
  return densify(via, si, cfg, start);
}

PlanStatus plan_status(const Plan& p, bool reached, double start_distance, const PlanRequest& req,
                       const PlannerConfig& cfg) {
  if (reached && !p.path.empty()) return PlanStatus::kReachedGoal;
  if (req.best_effort && !p.path.empty() && p.distance_to_target <= start_distance - cfg.min_progress)
    return p.distance_to_target <= req.goal_radius ? PlanStatus::kReachedGoal : PlanStatus::kProgress;
  return PlanStatus::kNoPath;
}

/// The roadmap for drawing: every vertex's configuration and every edge.
Roadmap roadmap_of(const OpenPrm& prm) {
  Roadmap roadmap;
  const auto& graph = prm.getRoadmap();
  for (const auto v : boost::make_iterator_range(boost::vertices(graph)))
    roadmap.vertices.push_back(to_configuration(prm.state(v)));
  for (const auto e : boost::make_iterator_range(boost::edges(graph)))
    roadmap.edges.emplace_back(static_cast<int>(boost::source(e, graph)), static_cast<int>(boost::target(e, graph)));
  return roadmap;
}

}  // namespace

Plan ConfigurationPlanner::plan(const PlanRequest& req) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  const PlannerConfig& cfg = m.cfg;
  TANDEM_CHECK(req.region.half_x > 0.0 && req.region.half_y > 0.0, "plan region must have positive area");
  const ob::SpaceInformationPtr si = plan_space(cfg, m.geometry, req, &m.rng);

  ob::ScopedState<> start(si->getStateSpace());
  from_configuration(req.start, start.get());
  const std::unique_ptr<OpenPrm> prm_owner = make_prm(si, start, cfg.k_neighbors);
  OpenPrm& prm = *prm_owner;

  Plan out;
  out.start_valid = si->isValid(start.get());
  // One budget for all of a plan's sampling: the roadmap grows for kGrowthShare of it, goal milestones and
  // shortcuts are drawn until it ends (each at least one try, so a plan always has its goal).
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cfg.plan_timeout_s));
  prm.grow_to(static_cast<unsigned long>(m.n_samples),
              t0 + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(kGrowthShare * cfg.plan_timeout_s)));
  const auto start_v = prm.add(start.get());
  const std::vector<og::PRM::Vertex> goals = add_goals(prm, si, cfg, req, m.rng, deadline);
  const PlanTarget target = choose_target(prm, si, start.get(), start_v, goals, req);

  const double start_distance = (req.start.object.position() - req.target).norm();
  out.path = roadmap_path(prm, si, cfg, start_v, target.vertex, req.start, m.rng, deadline);
  out.distance_to_target = out.path.empty() ? start_distance : (out.path.back().object.position() - req.target).norm();
  out.status = plan_status(out, target.reached, start_distance, req, cfg);

  m.roadmap = roadmap_of(prm);  // kept for drawing
  out.milestones = static_cast<int>(prm.milestoneCount());
  out.edges = static_cast<int>(prm.edgeCount());
  out.plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double time_bare_prm(const PlannerConfig& cfg, const OrientedRect& region, int n_samples) {
  silence_ompl();
  const auto t0 = std::chrono::steady_clock::now();
  auto space = make_space(cfg, region);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  ob::ScopedState<> a(space), b(space);
  a.random();
  b.random();
  const std::unique_ptr<OpenPrm> prm = make_prm(si, a, cfg.k_neighbors);
  prm->grow_to(static_cast<unsigned long>(n_samples),
               t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cfg.plan_timeout_s)));
  const auto va = prm->add(a.get()), vb = prm->add(b.get());
  if (prm->connected(va, vb)) prm->path(va, vb);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace tandem
