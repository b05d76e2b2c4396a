// The MuJoCo side of SimBody. MuJoCo's default error handler ends the process: ours throws, and
// warnings are read after every step (a bad acceleration silently resets the state otherwise).
#include "tensegrone/sim/body.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <utility>

#include "tensegrone/core/error.hpp"
#include "tensegrone/sim/model_xml.hpp"
#include "tensegrone/sim/rest_shape.hpp"

namespace tensegrone::sim {
namespace {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

thread_local std::string t_warning;

[[noreturn]] void onError(const char* msg) { throw MujocoError(msg); }
void onWarning(const char* msg) { t_warning = msg; }

void installHooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onError;
    mju_user_warning = onWarning;
  });
}

const char* warningName(int w) {
  switch (w) {
    case mjWARN_INERTIA:
      return "bad inertia";
    case mjWARN_CONTACTFULL:
      return "contact buffer full";
    case mjWARN_CNSTRFULL:
      return "constraint buffer full";
    case mjWARN_VGEOMFULL:
      return "visual buffer full";
    case mjWARN_BADQPOS:
      return "bad position (NaN, Inf or huge value)";
    case mjWARN_BADQVEL:
      return "bad velocity (NaN, Inf or huge value)";
    case mjWARN_BADQACC:
      return "bad acceleration (NaN, Inf or huge value)";
    case mjWARN_BADCTRL:
      return "bad control";
    default:
      return "warning";
  }
}

}  // namespace

struct SimBody::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::string xml;
  PhysicsSpec physics;
  RestShape rest;
  double delay = 0.0;
  RestLengths nominal{}, current{}, target{};
  std::deque<std::pair<double, RestLengths>> pending;  // (time it takes effect, target)
  std::array<double, kCables> tension{};
  std::array<int, 6> rod_body{}, rod_geom{};
  std::array<int, Tensegrity::kNodes> site{};
  int drone_body = -1;
  std::vector<int> geom_obstacle;  // geom id -> obstacle index, -1 for the rest
  long steps = 0;
  Vec3 drone_force = Vec3::Zero(), drone_torque = Vec3::Zero();
  std::array<bool, kCables> broken{}, stuck{};  // injected faults (docs/execute.md, Faults)
  Vec3 gust = Vec3::Zero();

  std::array<int, Tensegrity::kNodes> node_body{};
  std::vector<std::array<int, 2>> members;  // node pairs: the 24 cables, then the virtual edges

  Vec3 sitePos(int n) const {
    const mjtNum* p = d->site_xpos + 3 * site[n];
    return Vec3(p[0], p[1], p[2]);
  }

  // A node's velocity from its rod's free joint: linear velocity of the rod's origin (world
  // frame) plus the angular velocity (rod frame) crossed with the node's offset.
  Vec3 nodeVelocity(int n, const Vec3& p) const {
    const int b = node_body[n];
    const mjtNum* v = d->qvel + m->jnt_dofadr[m->body_jntadr[b]];
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->xmat + 9 * b);
    const Vec3 w = rot * Vec3(v[3], v[4], v[5]);
    return Vec3(v[0], v[1], v[2]) +
           w.cross(p - Vec3(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]));
  }

  // Pull-only spring-dampers on the cables (docs/sim.md, Cables: no force while slack, never a
  // push), the virtual-edge members as cables or struts, all as forces at the node sites.
  void applyMembers() {
    std::fill(d->xfrc_applied, d->xfrc_applied + 6 * m->nbody, 0.0);
    const double k = physics.cable_stiffness_n_per_m, c = physics.cable_damping_ns_per_m;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const int a = members[i][0], b = members[i][1];
      const bool cable = i < static_cast<std::size_t>(kCables);
      const Vec3 pa = sitePos(a), pb = sitePos(b);
      const Vec3 dir = (pb - pa) / (pb - pa).norm();
      const double length = (pb - pa).norm();
      const double speed = dir.dot(nodeVelocity(b, pb) - nodeVelocity(a, pa));
      const double stretch = length - (cable ? current[i] : rest.virtual_rest_length);
      double t = k * stretch + c * speed;
      if (cable || rest.virtual_force > 0.0) t = stretch > 0.0 ? std::max(0.0, t) : 0.0;
      if (cable && broken[i]) t = 0.0;
      if (cable) tension[i] = t;
      push(a, pa, t * dir);
      push(b, pb, -t * dir);
    }
    for (int k3 = 0; k3 < 3; ++k3) {
      d->xfrc_applied[6 * drone_body + k3] += drone_force[k3];
      d->xfrc_applied[6 * drone_body + 3 + k3] += drone_torque[k3];
    }
    if (gust.squaredNorm() > 0.0)
      for (int b : rod_body)
        for (int k3 = 0; k3 < 3; ++k3) d->xfrc_applied[6 * b + k3] += gust[k3] / 6.0;
  }

  void push(int node, const Vec3& at, const Vec3& f) {
    const int b = node_body[node];
    const Vec3 com(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]);
    const Vec3 tau = (at - com).cross(f);
    for (int k3 = 0; k3 < 3; ++k3) {
      d->xfrc_applied[6 * b + k3] += f[k3];
      d->xfrc_applied[6 * b + 3 + k3] += tau[k3];
    }
  }

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

SimBody::SimBody(const WorldSpec& world, const Tensegrity& body, const PhysicsSpec& physics,
                 double ground_tilt_deg, double actuator_delay_s)
    : impl_(std::make_unique<Impl>()) {
  installHooks();
  Impl& s = *impl_;
  s.physics = physics;
  s.delay = actuator_delay_s;
  s.rest = restShape(body, physics);
  const ModelXml model = buildModelXml(world, body, physics, s.rest, ground_tilt_deg);
  s.xml = model.xml;
  auto vfs = std::make_unique<mjVFS>();  // a few MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "tensegrone.xml";
  char err[1000] = "";
  try {
    if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(s.xml.size())) != 0)
      throw InputError("MuJoCo: cannot hold the model in its virtual file system");
    const int f = mj_findFileVFS(vfs.get(), name);
    std::memcpy(vfs->filedata[f], s.xml.data(), s.xml.size());
    s.m = mj_loadXML(name, vfs.get(), err, sizeof err);
    mj_deleteVFS(vfs.get());
    if (!s.m) throw InputError(std::string("MuJoCo refused the model: ") + err);
    s.d = mj_makeData(s.m);
  } catch (const MujocoError& e) {
    throw InputError(std::string("MuJoCo refused the model: ") + e.what());
  }
  for (int i = 0; i < 6; ++i) {
    const std::string rod = "rod" + std::to_string(i);
    s.rod_body[i] = mj_name2id(s.m, mjOBJ_BODY, rod.c_str());
    s.rod_geom[i] = mj_name2id(s.m, mjOBJ_GEOM, rod.c_str());
  }
  for (int n = 0; n < Tensegrity::kNodes; ++n) {
    s.site[n] = mj_name2id(s.m, mjOBJ_SITE, ("n" + std::to_string(n)).c_str());
    s.node_body[n] = s.m->site_bodyid[s.site[n]];
  }
  for (const Edge& e : Tensegrity::cables()) s.members.push_back({e[0], e[1]});
  if (s.rest.virtual_members)
    for (const Edge& e : Tensegrity::virtualEdges()) s.members.push_back({e[0], e[1]});
  s.drone_body = mj_name2id(s.m, mjOBJ_BODY, "drone");
  s.geom_obstacle.assign(s.m->ngeom, -1);
  for (int g = 0; g < s.m->ngeom; ++g) {
    const char* gname = mj_id2name(s.m, mjOBJ_GEOM, g);
    if (gname && gname[0] == 'o') s.geom_obstacle[g] = std::atoi(gname + 1);
  }
  // The end caps' rolling resistance: damping of each rod's spin about its own axis (MuJoCo
  // integrates joint damping implicitly). Without it a rod on the ground rolls like a wheel, a mode
  // no cable damps (cables end on the axis), and the body never comes to rest. Free-joint angular
  // dofs are in the rod's frame, whose axes are the body frame's: the rod lies along one of them.
  const double spin = 0.5 * (physics.rod_mass_kg + 2.0 * physics.end_mass_kg) * body.rodLength() *
                      body.rodLength();  // N m s/rad: (kg m^2) / (1 s)
  for (int i = 0; i < 6; ++i) {
    const int dof = s.m->jnt_dofadr[s.m->body_jntadr[s.rod_body[i]]];
    const Edge& rod = Tensegrity::rods()[i];
    const Vec3 axis = (body.nodesBody()[rod[1]] - body.nodesBody()[rod[0]]).normalized();
    for (int k = 0; k < 3; ++k)
      if (std::abs(axis[k]) > 0.5) s.m->dof_damping[dof + 3 + k] = spin;
  }
  s.nominal.fill(s.rest.cable_rest_length);
  s.current = s.target = s.nominal;
}

SimBody::~SimBody() = default;

struct SimBody::State {
  mjData* d = nullptr;
  RestLengths current{}, target{};
  std::deque<std::pair<double, RestLengths>> pending;
  long steps = 0;
  Vec3 drone_force = Vec3::Zero(), drone_torque = Vec3::Zero(), gust = Vec3::Zero();
  std::array<bool, kCables> broken{}, stuck{};
  std::vector<mjtNum> eq_data;
  std::vector<mjtByte> eq_active;
  ~State() {
    if (d) mj_deleteData(d);
  }
};

std::shared_ptr<const SimBody::State> SimBody::save() const {
  const Impl& s = *impl_;
  auto st = std::make_shared<State>();
  st->d = mj_copyData(nullptr, s.m, s.d);
  st->current = s.current;
  st->target = s.target;
  st->pending = s.pending;
  st->steps = s.steps;
  st->drone_force = s.drone_force;
  st->drone_torque = s.drone_torque;
  st->gust = s.gust;
  st->broken = s.broken;
  st->stuck = s.stuck;
  st->eq_data.assign(s.m->eq_data, s.m->eq_data + mjNEQDATA * s.m->neq);
  st->eq_active.assign(s.m->eq_active, s.m->eq_active + s.m->neq);
  return st;
}

void SimBody::restore(const State& st) {
  Impl& s = *impl_;
  mj_copyData(s.d, s.m, st.d);
  s.current = st.current;
  s.target = st.target;
  s.pending = st.pending;
  s.steps = st.steps;
  s.drone_force = st.drone_force;
  s.drone_torque = st.drone_torque;
  s.gust = st.gust;
  s.broken = st.broken;
  s.stuck = st.stuck;
  std::copy(st.eq_data.begin(), st.eq_data.end(), s.m->eq_data);
  std::copy(st.eq_active.begin(), st.eq_active.end(), s.m->eq_active);
}

void SimBody::place(const Pose& pose) {
  Impl& s = *impl_;
  mj_resetData(s.m, s.d);
  const Mat3 r = pose.rotation.toRotationMatrix();
  const Quat q = pose.rotation.normalized();
  // The rigid pose's nodes are the end caps' centres: resting, they sit one radius above the
  // support.
  const Vec3 lifted = pose.center + Vec3(0.0, 0.0, s.physics.rod_radius_m);
  for (int i = 0; i < 6; ++i) {
    const int adr = s.m->jnt_qposadr[s.m->body_jntadr[s.rod_body[i]]];
    const Vec3 c(s.m->body_pos[3 * s.rod_body[i]], s.m->body_pos[3 * s.rod_body[i] + 1],
                 s.m->body_pos[3 * s.rod_body[i] + 2]);
    const Vec3 p = r * c + lifted;
    for (int k = 0; k < 3; ++k) s.d->qpos[adr + k] = p[k];
    s.d->qpos[adr + 3] = q.w();
    s.d->qpos[adr + 4] = q.x();
    s.d->qpos[adr + 5] = q.y();
    s.d->qpos[adr + 6] = q.z();
  }
  s.current = s.target = s.nominal;
  s.pending.clear();
  s.steps = 0;
  s.drone_force.setZero();
  s.drone_torque.setZero();
  s.m->eq_active[0] = 0;
  mj_forward(s.m, s.d);
}

void SimBody::step() {
  Impl& s = *impl_;
  mjModel* m = s.m;
  mjData* d = s.d;
  const double dt = m->opt.timestep;
  while (!s.pending.empty() && s.pending.front().first <= d->time + 1e-12) {
    s.target = s.pending.front().second;
    s.pending.pop_front();
  }
  const double max_move = s.physics.motor_speed_m_per_s * dt;
  for (int i = 0; i < kCables; ++i)
    if (!s.stuck[i]) s.current[i] += std::clamp(s.target[i] - s.current[i], -max_move, max_move);
  try {
    mj_step1(m, d);
    s.applyMembers();
    mj_step2(m, d);
  } catch (const MujocoError& e) {
    throw Unstable(std::string("MuJoCo error: ") + e.what());
  }
  ++s.steps;
  for (int w :
       {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL})
    if (d->warning[w].number > 0)
      throw Unstable(std::string("MuJoCo: ") + warningName(w) +
                     " at t = " + std::to_string(d->time) + " s");
}

Nodes SimBody::nodes() const {
  Nodes n;
  for (int i = 0; i < Tensegrity::kNodes; ++i) {
    const mjtNum* p = impl_->d->site_xpos + 3 * impl_->site[i];
    n[i] = Vec3(p[0], p[1], p[2]);
  }
  return n;
}

double SimBody::time() const { return impl_->d->time; }
long SimBody::steps() const { return impl_->steps; }
double SimBody::timeStep() const { return impl_->m->opt.timestep; }
double SimBody::totalMass() const { return mj_getTotalmass(impl_->m); }
Vec3 SimBody::gravity() const {
  return Vec3(impl_->m->opt.gravity[0], impl_->m->opt.gravity[1], impl_->m->opt.gravity[2]);
}
const RestLengths& SimBody::nominalRestLengths() const { return impl_->nominal; }
const RestLengths& SimBody::restLengths() const { return impl_->current; }
std::array<double, kCables> SimBody::tensions() const { return impl_->tension; }
const std::string& SimBody::xml() const { return impl_->xml; }
double SimBody::actuatorDelay() const { return impl_->delay; }

void SimBody::commandRestLengths(const RestLengths& target) {
  RestLengths t = target;
  for (double& v : t) v = std::max(v, 0.05 * impl_->rest.cable_length);  // a motor's end stop
  impl_->pending.emplace_back(impl_->d->time + impl_->delay, t);
}

void SimBody::breakCable(int cable) { impl_->broken.at(static_cast<std::size_t>(cable)) = true; }
void SimBody::jamCable(int cable) { impl_->stuck.at(static_cast<std::size_t>(cable)) = true; }
void SimBody::setGust(const Vec3& force) { impl_->gust = force; }

Vec3 SimBody::dronePosition() const {
  const mjtNum* p = impl_->d->xpos + 3 * impl_->drone_body;
  return Vec3(p[0], p[1], p[2]);
}

Quat SimBody::droneRotation() const {
  const mjtNum* q = impl_->d->xquat + 4 * impl_->drone_body;
  return Quat(q[0], q[1], q[2], q[3]);
}

Vec3 SimBody::droneAngularVelocity() const {
  mjtNum v[6];
  mj_objectVelocity(impl_->m, impl_->d, mjOBJ_BODY, impl_->drone_body, v, 0);  // rotation first
  return Vec3(v[0], v[1], v[2]);
}

void SimBody::setDroneWrench(const Vec3& force, const Vec3& torque) {
  impl_->drone_force = force;
  impl_->drone_torque = torque;
}

void SimBody::setMerged(bool merged) {
  Impl& s = *impl_;
  if (merged && !s.m->eq_active[0]) {
    // Weld as the two bodies are now (MuJoCo 2.2's weld data: anchor, then body2's pose in
    // body1's frame, then the torque scale), so merging never jerks the body.
    const int b1 = s.m->eq_obj1id[0], b2 = s.m->eq_obj2id[0];
    const Vec3 x1(s.d->xpos[3 * b1], s.d->xpos[3 * b1 + 1], s.d->xpos[3 * b1 + 2]);
    const Vec3 x2(s.d->xpos[3 * b2], s.d->xpos[3 * b2 + 1], s.d->xpos[3 * b2 + 2]);
    const Quat q1(s.d->xquat[4 * b1], s.d->xquat[4 * b1 + 1], s.d->xquat[4 * b1 + 2],
                  s.d->xquat[4 * b1 + 3]);
    const Quat q2(s.d->xquat[4 * b2], s.d->xquat[4 * b2 + 1], s.d->xquat[4 * b2 + 2],
                  s.d->xquat[4 * b2 + 3]);
    const Vec3 rel = q1.conjugate() * (x2 - x1);
    const Quat qr = (q1.conjugate() * q2).normalized();
    mjtNum* data = s.m->eq_data;
    for (int k = 0; k < 3; ++k) data[k] = 0.0;
    for (int k = 0; k < 3; ++k) data[3 + k] = rel[k];
    data[6] = qr.w();
    data[7] = qr.x();
    data[8] = qr.y();
    data[9] = qr.z();
  }
  s.m->eq_active[0] = merged ? 1 : 0;
}

std::vector<RodContact> SimBody::obstacleContacts() const {
  const Impl& s = *impl_;
  std::vector<RodContact> out;
  for (int i = 0; i < s.d->ncon; ++i) {
    const mjContact& c = s.d->contact[i];
    for (int side = 0; side < 2; ++side) {
      const int g = side == 0 ? c.geom1 : c.geom2, other = side == 0 ? c.geom2 : c.geom1;
      const int obstacle = s.geom_obstacle[other];
      if (obstacle < 0) continue;
      for (int r = 0; r < 6; ++r)
        if (s.rod_geom[r] == g) out.push_back({r, obstacle, Vec3(c.pos[0], c.pos[1], c.pos[2])});
    }
  }
  return out;
}

}  // namespace tensegrone::sim
