#include "sim/world.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <cstring>

#include "core/error.h"

namespace tandem {

namespace {

// Contact bitmasks of the reduced-order system: its geoms collide with obstacles (kEnvironmentContype,
// sim/quadruped.h) and each other; obstacles never with each other.
constexpr int kSystemContype = 1, kSystemConaffinity = 3;
// Parking place of an unused obstacle slot: far below and away from anything.
constexpr double kParkDistance = 1.0e4;
constexpr double kParkDepth = -10.0;
// Preallocated sizes of mjData. MuJoCo 2.2's automatic stack (~830k mjtNum, 6.7 MB) would make 1,024 envs
// cost several GiB; the Newton solver of this 7-dof world needs a few nefc x nv blocks, far below this.
// njmax also sizes the njmax x njmax efc_AR block. 40 pyramidal contacts (4 rows each) exceed what three
// bodies touching a few boxes make; overflow is counted by World::capacity_warnings(), not fatal.
constexpr int kMaxContacts = 40;
constexpr int kMaxConstraintRows = 160;
constexpr int kStackSize = 60000;

std::atomic<long> g_mujoco_warnings{0};

// MuJoCo's default handlers append warnings to MUJOCO_LOG.TXT in the working directory and exit() on
// errors. Warnings are counted instead (the env detects and resets the blow-ups they announce); errors are
// our bugs (e.g. a too-small stack) and abort with the message.
void count_warning(const char*) { g_mujoco_warnings.fetch_add(1, std::memory_order_relaxed); }
void abort_on_error(const char* msg) { panic(std::string("MuJoCo error: ") + msg); }
void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = count_warning;
    mju_user_error = abort_on_error;
  });
}

struct MjVfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

// The MJCF up to the floor: the model's name, Euler steps of `dt`, mjData's sizes, the checker material and the
// light.
std::string mjcf_header(const std::string& model, double dt, int njmax, int nconmax, int nstack) {
  std::string x = fmt::format("<mujoco model=\"{}\">\n", model);
  x += "  <compiler angle=\"radian\"/>\n";
  x += fmt::format("  <option timestep=\"{}\" integrator=\"Euler\" cone=\"pyramidal\" gravity=\"0 0 -9.81\"/>\n", dt);
  x += fmt::format("  <size njmax=\"{}\" nconmax=\"{}\" nstack=\"{}\"/>\n", njmax, nconmax, nstack);
  x += "  <visual><global offwidth=\"1280\" offheight=\"720\"/></visual>\n";
  x += "  <asset>\n"
       "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\".85 .85 .85\" rgb2=\".75 .75 .75\" "
       "width=\"64\" height=\"64\"/>\n"
       "    <material name=\"grid\" texture=\"grid\" texrepeat=\"1 1\" texuniform=\"true\"/>\n"
       "  </asset>\n";
  x += "  <worldbody>\n";
  x += "    <light pos=\"0 0 20\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  return x;
}

// The obstacle slots: mocap boxes, slot k holding boxes[k] when given and parked otherwise.
std::string box_slots_mjcf(const WorldSpec& spec, const std::vector<Box>& boxes) {
  std::string x;
  for (int k = 0; k < spec.box_slots; ++k) {
    const bool used = k < static_cast<int>(boxes.size());
    const Box b = used ? boxes[k] : Box{-kParkDistance - 10.0 * k, -kParkDistance, 1.0, 1.0, 1.0, 0.0};
    x += fmt::format("    <body name=\"box{}\" mocap=\"true\" pos=\"{} {} {}\" euler=\"0 0 {}\">\n", k, b.x, b.y,
                     used ? 0.5 * b.height : kParkDepth, b.yaw);
    x += fmt::format(
        "      <geom name=\"box{}\" type=\"box\" size=\"{} {} {}\" friction=\"{} 0.005 0.0001\" contype=\"{}\" "
        "conaffinity=\"{}\" rgba=\".55 .45 .35 1\"/>\n",
        k, 0.5 * b.size_x, 0.5 * b.size_y, 0.5 * b.height, spec.contact_friction, kEnvironmentContype,
        kEnvironmentConaffinity);
    x += "    </body>\n";
  }
  return x;
}

// The relief of the full-body world: static box geoms "relief0".. of the world body, environment contacts.
std::string relief_mjcf(const WorldSpec& spec) {
  std::string x;
  for (std::size_t k = 0; k < spec.relief.size(); ++k) {
    const Slab& s = spec.relief[k];
    const Eigen::Vector4d q = s.quaternion();
    x += fmt::format(
        "    <geom name=\"relief{}\" type=\"box\" pos=\"{} {} {}\" quat=\"{} {} {} {}\" size=\"{} {} {}\" "
        "contype=\"{}\" conaffinity=\"{}\" rgba=\".62 .64 .7 1\"/>\n",  // the floor's friction
        k, s.centre.x(), s.centre.y(), s.centre.z(), q[0], q[1], q[2], q[3], s.half.x(), s.half.y(), s.half.z(),
        kEnvironmentContype, kEnvironmentConaffinity);
  }
  return x;
}

// Full body: sizes of mjData for two robots (48 dofs) touching a few boxes.
constexpr int kFullBodyMaxContacts = 60;
constexpr int kFullBodyMaxConstraintRows = 320;
constexpr int kFullBodyStackSize = 200000;
// The links of the spherical joints: small bodies between their hinges.
constexpr double kGimbalMass = 0.05, kGimbalInertia = 1e-4, kGimbalArmature = 0.01;

std::string gimbal_hinge(const std::string& name, const char* axis, double limit, double damping) {
  // Stiff limits (the time constant is MuJoCo's floor of two steps at 200 Hz): the mount's stops are metal.
  const std::string range =
      limit > 0.0
          ? fmt::format(" limited=\"true\" range=\"{} {}\" solreflimit=\"0.01 1\" solimplimit=\"0.99 0.999 0.001\"",
                        -limit, limit)
          : std::string();
  return fmt::format("<joint name=\"{}\" type=\"hinge\" axis=\"{}\" armature=\"{}\" damping=\"{}\"{}/>\n", name, axis,
                     kGimbalArmature, damping, range);
}
std::string gimbal_inertial() {
  return fmt::format("<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>\n", kGimbalMass, kGimbalInertia,
                     kGimbalInertia, kGimbalInertia);
}

std::string build_full_body_mjcf(const WorldSpec& spec, const std::vector<Box>& boxes) {
  const SystemConfig& sys = spec.system;
  const QuadrupedConfig& q = spec.quadruped;
  const double L = sys.L, lim = q.mount_roll_pitch_limit, dmp = q.mount_damping;
  const double mount_dz = sys.bar_height - q.stand_height;
  std::string x =
      mjcf_header("tandem_full_body", spec.dt, kFullBodyMaxConstraintRows, kFullBodyMaxContacts, kFullBodyStackSize);
  x += fmt::format(
      "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" material=\"grid\" contype=\"{}\" conaffinity=\"{}\"/>\n",
      kEnvironmentContype, kEnvironmentConaffinity);
  // Robot 2 hangs from the bar's far end through yaw, pitch, roll: its roll and pitch are relative to its base.
  std::string chain2;
  chain2 += fmt::format("<body name=\"mount2\" pos=\"0 {} 0\">\n", L) + gimbal_inertial() +
            gimbal_hinge("mount2_yaw", "0 0 1", 0.0, 0.0);
  chain2 += "<body name=\"mount2_pitch\">\n" + gimbal_inertial() + gimbal_hinge("mount2_pitch", "0 1 0", lim, dmp);
  chain2 += "<body name=\"mount2_roll\">\n" + gimbal_inertial() + gimbal_hinge("mount2_roll", "1 0 0", lim, dmp);
  chain2 += quadruped_body_mjcf(q, sys, "r2_", "base2", fmt::format("0 0 {}", -mount_dz), "", "", kRobotContype,
                                kRobotConaffinity);
  chain2 += "</body>\n</body>\n</body>\n";
  // The bar hangs from robot 1's mount through roll, pitch (relative to base 1) and the free yaw.
  std::string chain1;
  chain1 += fmt::format("<body name=\"mount1_roll\" pos=\"0 0 {}\">\n", mount_dz) + gimbal_inertial() +
            gimbal_hinge("mount1_roll", "1 0 0", lim, dmp);
  chain1 += "<body name=\"mount1_pitch\">\n" + gimbal_inertial() + gimbal_hinge("mount1_pitch", "0 1 0", lim, dmp);
  chain1 += "<body name=\"bar\">\n" + gimbal_hinge("bar_yaw", "0 0 1", 0.0, 0.0);
  chain1 += fmt::format(
      "<geom name=\"bar\" type=\"capsule\" fromto=\"0 0 0 0 {} 0\" size=\"{}\" mass=\"{}\" friction=\"{} 0.005 "
      "0.0001\" contype=\"{}\" conaffinity=\"{}\" rgba=\".2 .2 .2 1\"/>\n",
      L, sys.bar_radius, sys.bar_mass, spec.contact_friction, kRobotContype, kRobotConaffinity);
  chain1 += chain2 + "</body>\n</body>\n</body>\n";
  x += quadruped_body_mjcf(q, sys, "r1_", "base1", fmt::format("0 {} {}", -0.5 * L, q.stand_height),
                           "<freejoint name=\"base1_free\"/>", chain1, kRobotContype, kRobotConaffinity);
  x += box_slots_mjcf(spec, boxes);
  x += relief_mjcf(spec);
  x += "</worldbody>\n<actuator>\n" + quadruped_actuators_mjcf(q, "r1_") + quadruped_actuators_mjcf(q, "r2_") +
       "</actuator>\n</mujoco>\n";
  return x;
}

}  // namespace

WorldSpec WorldSpec::from_sections(const SystemConfig& system, const SimConfig& sim, const LocomotionConfig& locomotion,
                                   const QuadrupedConfig& quadruped, double bar_length) {
  WorldSpec s;
  s.system = system;
  if (bar_length > 0.0) s.system.L = bar_length;
  s.locomotion = locomotion;
  s.quadruped = quadruped;
  s.dt = sim.dt;
  s.contact_friction = sim.contact_friction;
  s.box_slots = sim.box_slots;
  return s;
}

std::string build_world_mjcf(const WorldSpec& spec, const std::vector<Box>& boxes) {
  if (spec.locomotion.model == LocomotionFidelity::kFullBody) return build_full_body_mjcf(spec, boxes);
  const SystemConfig& sys = spec.system;
  const LocomotionConfig& lo = spec.locomotion;
  const double L = sys.L;
  const double mount_dz = sys.bar_height - sys.base_height;
  const double mu = spec.contact_friction;
  std::string x = mjcf_header("tandem_reduced_order", spec.dt, kMaxConstraintRows, kMaxContacts, kStackSize);
  x += "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" material=\"grid\" contype=\"0\" conaffinity=\"0\"/>\n";
  const std::string base_geom = fmt::format(
      "type=\"box\" size=\"{} {} {}\" mass=\"{}\" friction=\"{} 0.005 0.0001\" contype=\"{}\" conaffinity=\"{}\"",
      0.5 * sys.base_length, 0.5 * sys.base_width, 0.5 * sys.base_thickness, sys.base_mass, mu, kSystemContype,
      kSystemConaffinity);
  for (int i = 1; i <= 2; ++i) {
    const double y0 = (i == 1 ? -0.5 : 0.5) * L;
    x += fmt::format("    <body name=\"base{}\" pos=\"0 {} {}\">\n", i, y0, sys.base_height);
    x += fmt::format("      <joint name=\"base{}_x\" type=\"slide\" axis=\"1 0 0\"/>\n", i);
    x += fmt::format("      <joint name=\"base{}_y\" type=\"slide\" axis=\"0 1 0\"/>\n", i);
    x += fmt::format("      <joint name=\"base{}_yaw\" type=\"hinge\" axis=\"0 0 1\"/>\n", i);
    x += fmt::format("      <geom name=\"base{}\" {} rgba=\"{}\"/>\n", i, base_geom,
                     i == 1 ? "0.12 0.47 0.71 1" : "1.0 0.5 0.05 1");
    x += fmt::format(
        "      <geom name=\"mount{}\" type=\"cylinder\" size=\"0.04 {}\" pos=\"0 0 {}\" contype=\"0\" "
        "conaffinity=\"0\" mass=\"0\" rgba=\".3 .3 .3 1\"/>\n",
        i, 0.5 * mount_dz, 0.5 * mount_dz);
    if (i == 1) {
      x += fmt::format("      <body name=\"bar\" pos=\"0 0 {}\">\n", mount_dz);
      x += "        <joint name=\"bar_yaw\" type=\"hinge\" axis=\"0 0 1\"/>\n";
      x += fmt::format(
          "        <geom name=\"bar\" type=\"capsule\" fromto=\"0 0 0 0 {} 0\" size=\"{}\" mass=\"{}\" friction=\"{} "
          "0.005 0.0001\" contype=\"{}\" conaffinity=\"{}\" rgba=\".2 .2 .2 1\"/>\n",
          L, sys.bar_radius, sys.bar_mass, mu, kSystemContype, kSystemConaffinity);
      x += "      </body>\n";
    }
    x += "    </body>\n";
  }
  x += box_slots_mjcf(spec, boxes);
  x += "  </worldbody>\n";
  x += "  <contact><exclude body1=\"bar\" body2=\"base2\"/></contact>\n";
  x += fmt::format(
      "  <equality><connect name=\"bar_to_base2\" body1=\"bar\" body2=\"base2\" anchor=\"0 {} 0\"/></equality>\n", L);
  x += "  <actuator>\n";
  for (int i = 1; i <= 2; ++i) {
    for (const char* ax : {"x", "y"})
      x += fmt::format(
          "    <velocity name=\"base{0}_v{1}\" joint=\"base{0}_{1}\" kv=\"{2}\" forcelimited=\"true\" forcerange=\"{3} "
          "{4}\"/>\n",
          i, ax, lo.kv_lin, -lo.force_limit, lo.force_limit);
    x += fmt::format(
        "    <velocity name=\"base{0}_wz\" joint=\"base{0}_yaw\" kv=\"{1}\" forcelimited=\"true\" forcerange=\"{2} "
        "{3}\"/>\n",
        i, lo.kv_ang, -lo.torque_limit, lo.torque_limit);
  }
  x += "  </actuator>\n";
  x += "</mujoco>\n";
  return x;
}

namespace {
/// The compiled model of `xml`, or nullptr with MuJoCo's message in `error`.
mjModel* compile_mjcf(const std::string& xml, std::string& error_text) {
  install_mujoco_handlers();
  std::unique_ptr<mjVFS, MjVfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "tandem_world.xml";
  TANDEM_CHECK(mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) == 0, "VFS is full");
  const int idx = mj_findFileVFS(vfs.get(), name);
  TANDEM_CHECK(idx >= 0, "VFS lost the world file");
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char error[1024] = {0};
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  if (!m) error_text = error;
  return m;
}

std::shared_ptr<const mjModel> shared_model(mjModel* m) {
  return std::shared_ptr<const mjModel>(m, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
}
}  // namespace

std::shared_ptr<const mjModel> compile_mjcf_model(const std::string& xml) {
  std::string error;
  mjModel* m = compile_mjcf(xml, error);
  if (!m) panic(fmt::format("generated MJCF does not compile: {}\n{}", error, xml));
  return shared_model(m);
}

std::shared_ptr<const mjModel> try_compile_mjcf_model(const std::string& xml, std::string& error) {
  mjModel* m = compile_mjcf(xml, error);
  return m ? shared_model(m) : nullptr;
}

std::shared_ptr<const mjModel> compile_world_model(const WorldSpec& spec) {
  return compile_mjcf_model(build_world_mjcf(spec));
}

std::string export_world_mjcf(WorldSpec spec, const std::vector<Box>& boxes, const SE2& start) {
  spec.box_slots = std::max(spec.box_slots, static_cast<int>(boxes.size()));
  World world(compile_world_model(spec), spec);
  world.reset(start, 0.0, 0.0);
  std::string qpos;
  for (int i = 0; i < world.model()->nq; ++i) qpos += fmt::format("{}{}", i ? " " : "", world.data()->qpos[i]);
  std::string xml = build_world_mjcf(spec, boxes);
  const std::string key = fmt::format("  <keyframe><key name=\"start\" qpos=\"{}\"/></keyframe>\n", qpos);
  xml.insert(xml.rfind("</mujoco>"), key);
  return xml;
}

World::World(std::shared_ptr<const mjModel> prototype, const WorldSpec& spec)
    : prototype_(std::move(prototype)),
      spec_(spec),
      full_body_(spec.locomotion.model == LocomotionFidelity::kFullBody) {
  m_ = mj_copyModel(nullptr, prototype_.get());
  d_ = mj_makeData(m_);
  TANDEM_CHECK(m_ && d_, "out of memory building a world");
  for (int i = 0; i < 2; ++i) {
    const std::string b = fmt::format("base{}", i + 1);
    body_base_[i] = mj_name2id(m_, mjOBJ_BODY, b.c_str());
    TANDEM_CHECK(body_base_[i] >= 0, "missing body " + b);
    if (full_body_) continue;
    base_home_[i] = {m_->body_pos[3 * body_base_[i]], m_->body_pos[3 * body_base_[i] + 1]};
    const char* axes[3] = {"_x", "_y", "_yaw"};
    const char* acts[3] = {"_vx", "_vy", "_wz"};
    for (int a = 0; a < 3; ++a) {
      const int j = mj_name2id(m_, mjOBJ_JOINT, (b + axes[a]).c_str());
      TANDEM_CHECK(j >= 0, "missing joint");
      dof_base_[i][a] = m_->jnt_dofadr[j];
      qpos_base_[i][a] = m_->jnt_qposadr[j];
      actuator_[i][a] = mj_name2id(m_, mjOBJ_ACTUATOR, (b + acts[a]).c_str());
      TANDEM_CHECK(actuator_[i][a] >= 0, "missing actuator");
    }
  }
  body_bar_ = mj_name2id(m_, mjOBJ_BODY, "bar");
  qpos_bar_ = m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, "bar_yaw")];
  geom_system_body_.assign(m_->ngeom, -1);
  geom_foot_.assign(m_->ngeom, 0);
  geom_ground_.assign(m_->ngeom, 0);
  geom_ground_[mj_name2id(m_, mjOBJ_GEOM, "floor")] = 1;
  if (full_body_)
    for (std::size_t k = 0; k < spec_.relief.size(); ++k) {
      const int g = mj_name2id(m_, mjOBJ_GEOM, fmt::format("relief{}", k).c_str());
      TANDEM_CHECK(g >= 0, "missing relief geom " + std::to_string(k));
      geom_ground_[g] = 1;
    }
  if (full_body_) {
    for (int i = 0; i < 2; ++i) {
      const std::string prefix = fmt::format("r{}_", i + 1);
      robots_[i] = RobotIndex::find(m_, prefix, fmt::format("base{}", i + 1));
      mount_site_[i] = mj_name2id(m_, mjOBJ_SITE, (prefix + "mount").c_str());
      TANDEM_CHECK(mount_site_[i] >= 0, "missing mount site of " + prefix);
      for (int g : robots_[i].foot_geom) geom_foot_[g] = 1;
    }
    TANDEM_CHECK(robots_[0].free_qpos >= 0 && robots_[1].free_qpos < 0, "robot 1 floats, robot 2 hangs from the bar");
    qpos_mount2_yaw_ = m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, "mount2_yaw")];
    body_mount2_ = mj_name2id(m_, mjOBJ_BODY, "mount2");
    q_nominal_ = nominal_joint_angles(spec_.quadruped);
  } else {
    eq_close_ = mj_name2id(m_, mjOBJ_EQUALITY, "bar_to_base2");
  }
  // A geom belongs to the first of base 2, the bar or base 1 met walking up from its body (reduced order: the
  // bar hangs from base 1; full body: base 2 hangs from the bar, its legs from base 2).
  for (int g = 0; g < m_->ngeom; ++g) {
    for (int b = m_->geom_bodyid[g]; b > 0; b = m_->body_parentid[b]) {
      if (b == body_base_[1])
        geom_system_body_[g] = kBase2;
      else if (b == body_bar_)
        geom_system_body_[g] = kBar;
      else if (b == body_base_[0])
        geom_system_body_[g] = kBase1;
      if (geom_system_body_[g] >= 0) break;
    }
  }
  for (int k = 0; k < spec_.box_slots; ++k) {
    const std::string n = fmt::format("box{}", k);
    const int g = mj_name2id(m_, mjOBJ_GEOM, n.c_str());
    const int b = mj_name2id(m_, mjOBJ_BODY, n.c_str());
    TANDEM_CHECK(g >= 0 && b >= 0 && m_->body_mocapid[b] >= 0, "missing box slot " + n);
    slot_geoms_.push_back(g);
    slot_mocap_.push_back(m_->body_mocapid[b]);
  }
  reset(SE2{}, 0.0, 0.0);
}

const RobotIndex& World::robot(int i) const {
  TANDEM_CHECK(full_body_ && (i == 0 || i == 1), "World::robot: only the full-body world has robots");
  return robots_[i];
}

World::~World() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void World::reset(const SE2& object, double psi_obj_base1, double psi_obj_base2) {
  mj_resetData(m_, d_);
  for (int k = 0; k < num_box_slots(); ++k) clear_box(k);
  const double half = 0.5 * spec_.system.L;
  const std::array<Vec2, 2> r = {object.transform({0.0, -half}), object.transform({0.0, half})};
  const std::array<double, 2> yaw = {object.yaw + psi_obj_base1, object.yaw + psi_obj_base2};
  if (full_body_) {
    // Robot 1 on its free joint; the bar's world yaw (base 1 yaw + bar_yaw) is the object yaw; base 2's yaw is
    // the bar's plus mount2_yaw. Roll and pitch start at zero: the bar level, both robots at stand height.
    place_robot(d_, robots_[0], r[0].x(), r[0].y(), spec_.quadruped.stand_height, yaw[0], q_nominal_);
    place_robot(d_, robots_[1], 0.0, 0.0, 0.0, 0.0, q_nominal_);
    d_->qpos[qpos_bar_] = -psi_obj_base1;
    d_->qpos[qpos_mount2_yaw_] = psi_obj_base2;
    mj_forward(m_, d_);
    return;
  }
  for (int i = 0; i < 2; ++i) {
    d_->qpos[qpos_base_[i][0]] = r[i].x() - base_home_[i].x();
    d_->qpos[qpos_base_[i][1]] = r[i].y() - base_home_[i].y();
    d_->qpos[qpos_base_[i][2]] = yaw[i];
  }
  // The bar's world yaw is base 1's yaw plus the hinge: it must equal the object yaw.
  d_->qpos[qpos_bar_] = -psi_obj_base1;
  mj_forward(m_, d_);
}

void World::set_base_velocity_target(int i, const Vec2& v_in_world, double wz) {
  TANDEM_CHECK(!full_body_, "set_base_velocity_target: the full-body world is driven through its joints");
  d_->ctrl[actuator_[i][0]] = v_in_world.x();
  d_->ctrl[actuator_[i][1]] = v_in_world.y();
  d_->ctrl[actuator_[i][2]] = wz;
}

void World::step() { mj_step(m_, d_); }

SE2 World::base_pose(int i) const {
  if (full_body_) {
    const mjtNum* R = d_->xmat + 9 * body_base_[i];
    return {d_->xpos[3 * body_base_[i]], d_->xpos[3 * body_base_[i] + 1], std::atan2(R[3], R[0])};
  }
  return {base_home_[i].x() + d_->qpos[qpos_base_[i][0]], base_home_[i].y() + d_->qpos[qpos_base_[i][1]],
          wrap_angle(d_->qpos[qpos_base_[i][2]])};
}

Twist2 World::base_twist_in_world(int i) const {
  if (full_body_) {
    mjtNum v[6];
    mj_objectVelocity(m_, d_, mjOBJ_XBODY, body_base_[i], v, /*flg_local=*/0);  // at the body origin
    return {v[3], v[4], v[2]};
  }
  return {d_->qvel[dof_base_[i][0]], d_->qvel[dof_base_[i][1]], d_->qvel[dof_base_[i][2]]};
}

SE2 World::object_pose() const {
  if (full_body_) {
    const mjtNum* a = d_->site_xpos + 3 * mount_site_[0];
    const mjtNum* b = d_->site_xpos + 3 * mount_site_[1];
    return object_frame_from_mounts({a[0], a[1]}, {b[0], b[1]});
  }
  return object_frame_from_mounts(base_pose(0).position(), base_pose(1).position());
}

Twist2 World::object_twist_in_world() const {
  const Vec2 v1 = base_twist_in_world(0).linear(), v2 = base_twist_in_world(1).linear();
  const Vec2 r = base_pose(1).position() - base_pose(0).position();
  const Vec2 v = 0.5 * (v1 + v2);
  const Vec2 perp(-r.y(), r.x());
  const double wz = (v2 - v1).dot(perp) / std::max(r.squaredNorm(), 1e-12);
  return {v.x(), v.y(), wz};
}

void World::set_box(int k, const Box& box) {
  TANDEM_CHECK(k >= 0 && k < num_box_slots(), "slot out of range");
  const int g = slot_geoms_[k];
  const double hx = 0.5 * box.size_x, hy = 0.5 * box.size_y, hz = 0.5 * box.height;
  m_->geom_size[3 * g] = hx;
  m_->geom_size[3 * g + 1] = hy;
  m_->geom_size[3 * g + 2] = hz;
  m_->geom_rbound[g] = std::sqrt(hx * hx + hy * hy + hz * hz);
  mjtNum* p = d_->mocap_pos + 3 * slot_mocap_[k];
  p[0] = box.x;
  p[1] = box.y;
  p[2] = hz;
  mjtNum* q = d_->mocap_quat + 4 * slot_mocap_[k];
  q[0] = std::cos(0.5 * box.yaw);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(0.5 * box.yaw);
}

void World::clear_box(int k) {
  mjtNum* p = d_->mocap_pos + 3 * slot_mocap_[k];
  p[0] = -kParkDistance - 10.0 * k;
  p[1] = -kParkDistance;
  p[2] = kParkDepth;
}

World::ContactForces World::contact_forces_by_kind() const {
  ContactForces f;
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    const int b1 = geom_system_body_[con.geom1], b2 = geom_system_body_[con.geom2];
    if ((b1 >= 0) == (b2 >= 0)) continue;  // only system-versus-environment contacts
    if ((geom_ground_[con.geom1] && geom_foot_[con.geom2]) || (geom_ground_[con.geom2] && geom_foot_[con.geom1]))
      continue;  // a foot on the ground or the relief is walking, not a contact
    mjtNum f6[6];
    mj_contactForce(m_, d_, c, f6);
    const double n = std::sqrt(f6[0] * f6[0] + f6[1] * f6[1] + f6[2] * f6[2]);
    const int b = b1 >= 0 ? b1 : b2;
    f.total[b] += n;
    if (geom_ground_[con.geom1] || geom_ground_[con.geom2]) f.ground[b] += n;
  }
  return f;
}

double World::bar_constraint_force() const {
  if (full_body_) {
    mj_rnePostConstraint(m_, d_);
    const mjtNum* f = d_->cfrc_int + 6 * body_mount2_;  // (torque, force) the bar applies to the base 2 chain
    return std::sqrt(f[3] * f[3] + f[4] * f[4] + f[5] * f[5]);
  }
  double s = 0.0;
  for (int r = 0; r < d_->nefc; ++r)
    if (d_->efc_type[r] == mjCNSTR_EQUALITY && d_->efc_id[r] == eq_close_) s += d_->efc_force[r] * d_->efc_force[r];
  return std::sqrt(s);
}

long mujoco_warning_count() { return g_mujoco_warnings.load(std::memory_order_relaxed); }

double World::base_tilt(int i) const { return std::acos(std::clamp(d_->xmat[9 * body_base_[i] + 8], -1.0, 1.0)); }

double World::base_height(int i) const {
  const mjtNum* p = d_->xpos + 3 * body_base_[i];
  return p[2] - ground_height(p[0], p[1]);
}

double World::ground_height(double x, double y) const { return full_body_ ? relief_height(spec_.relief, x, y) : 0.0; }

bool state_diverged(const mjModel* m, const mjData* d) {
  if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
      d->warning[mjWARN_BADQVEL].number > 0)
    return true;
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) return true;
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i])) return true;
  return false;
}

bool World::diverged() const { return state_diverged(m_, d_); }

}  // namespace tandem
