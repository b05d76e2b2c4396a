// findGait (docs/sim.md, Gait search): for every directed roll, a cable command found in simulation
// on flat ground. As NTRT's T6 controller does, a roll retracts cables until the contact face
// changes, then restores them. Commands found for one roll are tried first on the rolls the body's
// symmetries map it to; the rest of the candidates come in a seeded order.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "tensegrone/core/random.hpp"
#include "tensegrone/sim/gait.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/perturb.hpp"
#include "tensegrone/sim/roll.hpp"
#include "tensegrone/sim/symmetry.hpp"

namespace tensegrone::sim {
namespace {

int cableIndex(int a, int b) {
  const auto& c = Tensegrity::cables();
  for (std::size_t i = 0; i < c.size(); ++i)
    if ((c[i][0] == a && c[i][1] == b) || (c[i][0] == b && c[i][1] == a))
      return static_cast<int>(i);
  return -1;
}

int third(const FaceNodes& f, const Edge& e) {
  for (int n : f)
    if (n != e[0] && n != e[1]) return n;
  return -1;
}

struct Candidate {
  std::vector<int> cables;
  std::vector<double> fractions;  // rest-length change per cable, a fraction of the cable length
};

std::vector<int> cableNeighbours(int n) {
  std::vector<int> out;
  for (const Edge& c : Tensegrity::cables())
    if (c[0] == n || c[1] == n) out.push_back(c[0] == n ? c[1] : c[0]);
  return out;
}

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// A roll across a virtual edge (a, b) from (a, b, p) to (a, b, q): p and q end one rod, and the
// centre must pass over the edge, 0.47 h away horizontally: no cable of the two faces moves it so
// far. The rod "above p" (p's two cable neighbours off the edge, X) can: its six other cables to
// the edge and to X's common neighbour r contracted, its two cables to p let out (slack), so X
// swings over the edge and takes the centre with it (docs/sim.md, Gait search).
Candidate swingOverVirtualEdge(const FaceNodes& from, const Edge& edge, double contract) {
  int p = -1;
  for (int n : from)
    if (n != edge[0] && n != edge[1]) p = n;
  std::vector<int> x;
  for (int n : cableNeighbours(p))
    if (n != edge[0] && n != edge[1]) x.push_back(n);
  int r = -1;
  for (int n : cableNeighbours(x[0]))
    if (n != p && contains(cableNeighbours(x[1]), n)) r = n;
  Candidate c;
  for (int xn : x)
    for (int y : cableNeighbours(xn)) {
      const bool out = y == p, in = y == edge[0] || y == edge[1] || y == r;
      if (!out && !in) continue;
      c.cables.push_back(cableIndex(xn, y));
      c.fractions.push_back(out ? 0.2 : -contract);
    }
  return c;
}

// The two faces' own cables first (contracting an edge of the face that is down tips the body over
// the next edge of that face: docs/sim.md, Gait search), then the cables at the landing face's free
// node, then at the edge's nodes, then the rest; in a seeded order within each group. Across a
// virtual edge the rod swing above comes first. Singles at 45 % of the two faces' cables; then,
// onto an open face, pairs: one of those contracted by 45 % with a cable at the landing face's
// free node (not on that face) let out by 20 %, which keeps the body from rolling on past the open
// face; then triples with two of those let out (where the octocopter's mass tips the body on past
// one let out); then the remaining singles at 45 %, 30 % and 60 %.
std::vector<Candidate> candidates(const Roll& roll, const Tensegrity& body, Rng& rng) {
  const FaceNodes from = body.faces()[roll.from], to = body.faces()[roll.to];
  const int q = third(to, roll.edge);
  const auto onFace = [](const FaceNodes& f, const Edge& c) {
    const auto has = [&](int n) { return n == f[0] || n == f[1] || n == f[2]; };
    return has(c[0]) && has(c[1]);
  };
  std::vector<std::vector<int>> groups(4);
  std::vector<int> at_q;
  for (int i = 0; i < kCables; ++i) {
    const Edge& c = Tensegrity::cables()[i];
    const auto has = [&](int n) { return c[0] == n || c[1] == n; };
    if (has(q) && !onFace(to, c)) at_q.push_back(i);
    if (onFace(from, c) || onFace(to, c))
      groups[0].push_back(i);
    else if (has(q))
      groups[1].push_back(i);
    else if (has(roll.edge[0]) || has(roll.edge[1]))
      groups[2].push_back(i);
    else
      groups[3].push_back(i);
  }
  for (auto& g : groups) rng.shuffle(g);
  rng.shuffle(at_q);
  std::vector<Candidate> out;
  if (roll.kind == RollKind::kOpenToOpen)
    for (double f : {0.6, 0.5, 0.7}) out.push_back(swingOverVirtualEdge(from, roll.edge, f));
  for (int c : groups[0]) out.push_back({{c}, {-0.45}});
  if (!body.isClosed(roll.to)) {  // a closed face holds the body by itself
    for (double f : {0.45, 0.55})
      for (int c : groups[0])
        for (int d : at_q) out.push_back({{c, d}, {-f, 0.2}});
    for (int c : groups[0])
      for (std::size_t i = 0; i < at_q.size(); ++i)
        for (std::size_t j = i + 1; j < at_q.size(); ++j)
          out.push_back({{c, at_q[i], at_q[j]}, {-0.45, 0.2, 0.2}});
  }
  for (double f : {0.45, 0.3, 0.6})
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (g > 0 || f != 0.45)
        for (int c : groups[g]) out.push_back({{c}, {-f}});
  return out;
}

}  // namespace

RunSettings gaitSearchWorld(const PhysicsSpec& nominal, const PerturbSpec& perturb,
                            std::uint64_t seed, int roll, int sample) {
  const std::uint64_t roll_seed =
      Rng(seed, 0x9a17'0000ULL + static_cast<std::uint64_t>(roll)).next() >> 11;
  return drawRun(nominal, perturb, roll_seed, sample + 1);
}

std::optional<RunSettings> gaitSearchSteepWorld(const PhysicsSpec& nominal,
                                                const PerturbSpec& perturb, std::uint64_t seed,
                                                int roll, int sample) {
  for (const PerturbRange& r : perturb.ranges) {
    if (r.name != "ground_tilt_deg" || !(r.high > 0.0)) continue;
    RunSettings w = gaitSearchWorld(nominal, perturb, seed, roll, sample);
    w.ground_tilt_deg = r.high;
    return w;
  }
  return std::nullopt;
}

int gaitSearchWorlds(const GaitSearchSettings& s) {
  const int drawn = std::max(0, s.perturbed_samples);
  const bool steep = drawn > 0 && s.steep_world &&
                     gaitSearchSteepWorld(PhysicsSpec{}, parsePerturb(s.perturb), 0, 0, 0);
  return drawn + (steep ? kSteepWorlds : 0);
}

struct GaitSearch::Impl {
  const Tensegrity& body;
  PhysicsSpec physics;
  GaitSearchSettings settings;
  WorldSpec flat;
  world::World world;
  SimBody sim;
  BodyObserver obs;
  std::vector<Symmetry> symmetries;
  Rng rng;
  // The body settled on each face once (null: it did not settle); every candidate starts there.
  std::map<FaceNodes, std::shared_ptr<const SimBody::State>> settled;
  PerturbSpec perturb;
  std::uint64_t seed;
  // The perturbed worlds of one roll, each with the body settled on the roll's face (built when
  // the roll's first command lands nominally).
  struct World {
    RunSettings run;
    std::unique_ptr<SimBody> sim;
    std::unique_ptr<BodyObserver> obs;
    std::shared_ptr<const SimBody::State> settled;  // null: it did not settle
  };
  int worlds_roll = -1;
  int last_landed = -1;  // of the command the last search returned
  std::vector<World> worlds;

  Impl(const Tensegrity& b, const PhysicsSpec& p, std::uint64_t seed, const GaitSearchSettings& s)
      : body(b),
        physics(p),
        settings(s),
        flat(flatWorld()),
        world(flat),
        sim(flat, b, p),
        obs(b, world, p.rod_radius_m, kFaceEpsilon * b.rodLength()),
        symmetries(bodySymmetries(b)),
        rng(seed, 0x6a17),
        perturb(parsePerturb(s.perturb)),
        seed(seed) {}

  void buildWorlds(int roll) {
    if (worlds_roll == roll) return;
    worlds.clear();
    worlds_roll = roll;
    const FaceNodes from = body.faces()[body.rolls()[roll].from];
    const int n = gaitSearchWorlds(settings);
    for (int j = 0; j < n; ++j) {
      World w;
      // With steep_world the last kSteepWorlds have the ground at the top of its tilt range,
      // falling away from the body's face in four directions (the body placed turned by 90°).
      const int steep = j - settings.perturbed_samples;
      w.run = steep < 0 ? gaitSearchWorld(physics, perturb, seed, roll, j)
                        : *gaitSearchSteepWorld(physics, perturb, seed, roll, j);
      const double yaw = steep < 0 ? 0.0 : steep * M_PI / 2.0;
      w.sim = std::make_unique<SimBody>(flat, body, w.run.physics, w.run.ground_tilt_deg,
                                        w.run.actuator_delay_s);
      w.obs = std::make_unique<BodyObserver>(body, world, w.run.physics.rod_radius_m,
                                             kFaceEpsilon * body.rodLength());
      w.sim->place(body.restingPose(kGround, 0.0, from, Vec2::Zero(), yaw));
      try {
        if (settle(*w.sim, *w.obs, w.run.physics, 3.0)) w.settled = w.sim->save();
      } catch (const Unstable&) {
      }
      worlds.push_back(std::move(w));
    }
  }

  static WorldSpec flatWorld() {
    WorldSpec w;
    w.bounds = Aabb{Vec3(-50, -50, 0), Vec3(50, 50, 10)};
    return w;
  }
};

GaitSearch::GaitSearch(const Tensegrity& body, const PhysicsSpec& physics, std::uint64_t seed,
                       const GaitSearchSettings& settings)
    : impl_(std::make_unique<Impl>(body, physics, seed, settings)) {}
GaitSearch::~GaitSearch() = default;

namespace {

// Ends a candidate early: a third face came down before the planned one (the body tipped the
// wrong way; it never comes back by itself).
struct WrongWay {};
struct EarlyStop : Watch {
  FaceNodes from, to;
  bool landed = false;
  void onMeasure(const MeasuredPose& m, const Nodes&) override {
    if (!m.face_known) return;
    if (m.face == to) landed = true;
    if (!landed && m.face != from && m.face != to) throw WrongWay{};
  }
};

}  // namespace

namespace {

// Runs `cmd` from the saved state; true when it ends settled on `cmd.to`.
bool landsFrom(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
               const SimBody::State& start, const GaitRoll& cmd) {
  try {
    sim.restore(start);
    EarlyStop stop;
    stop.from = canonicalFace(cmd.from);
    stop.to = canonicalFace(cmd.to);
    RollOptions where_only;  // where it lands, not how still it ends
    where_only.wait_still = false;
    const RollResult r = executeRoll(sim, obs, physics, cmd, &stop, where_only);
    return r.landed && r.settled && r.end.face_known && r.end.face == stop.to;
  } catch (const Unstable&) {
    return false;
  } catch (const WrongWay&) {
    return false;
  }
}

}  // namespace

bool GaitSearch::verify(const GaitRoll& cmd) {
  Impl& s = *impl_;
  checkStop(s.settings.stop);
  auto [at, fresh] = s.settled.try_emplace(canonicalFace(cmd.from));
  if (fresh) {
    s.sim.place(s.body.restingPose(kGround, 0.0, cmd.from, Vec2::Zero(), 0.0));
    try {
      if (settle(s.sim, s.obs, s.physics, 3.0)) at->second = s.sim.save();
    } catch (const Unstable&) {
    }
  }
  return at->second && landsFrom(s.sim, s.obs, s.physics, *at->second, cmd);
}

int GaitSearch::perturbedLandings(int roll, const GaitRoll& cmd, int to_beat) {
  Impl& s = *impl_;
  s.buildWorlds(roll);
  const int n = static_cast<int>(s.worlds.size());
  int landed = 0;
  for (int j = 0; j < n; ++j) {
    checkStop(s.settings.stop);
    Impl::World& w = s.worlds[j];
    if (w.settled && landsFrom(*w.sim, *w.obs, w.run.physics, *w.settled, cmd)) ++landed;
    if (landed + (n - j - 1) <= to_beat) break;  // it cannot beat the best any more
  }
  return landed;
}

GaitRoll GaitSearch::search(int index, const std::vector<GaitRoll>& known) {
  Impl& s = *impl_;
  const Roll& roll = s.body.rolls()[index];
  GaitRoll g;
  g.from = s.body.faces()[roll.from];
  g.to = s.body.faces()[roll.to];
  g.speed_m_per_s = s.physics.motor_speed_m_per_s;
  g.timeout_s = s.settings.max_roll_s;
  const GaitRoll base = g;
  s.last_landed = -1;
  int tried = 0, best = -1;
  const int all = gaitSearchWorlds(s.settings);
  // Keeps the command landing in the most perturbed worlds (the first of equals); true (stop
  // searching) when it lands in all of them.
  const auto attempt = [&](GaitRoll c) {
    if (tried >= s.settings.max_candidates_per_roll) return false;
    ++tried;
    if (!verify(c)) return false;
    const int landed = all == 0 ? 0 : perturbedLandings(index, c, best);
    if (landed > best) {
      best = s.last_landed = landed;
      g = c;
      g.verified = true;
    }
    return landed == all;
  };
  for (const GaitRoll& k : known) {
    if (!k.verified) continue;
    for (const Symmetry& sym : s.symmetries) {
      if (sym.face(k.from) != g.from || sym.face(k.to) != g.to) continue;
      GaitRoll c = base;
      for (int cable : k.cables) c.cables.push_back(sym.cable(cable));
      c.rest_change_m = k.rest_change_m;
      if (attempt(c)) return g;
      break;  // one image per known command
    }
  }
  for (const Candidate& cand : candidates(roll, s.body, s.rng)) {
    GaitRoll c = base;
    c.cables = cand.cables;
    c.rest_change_m.clear();
    for (double f : cand.fractions) c.rest_change_m.push_back(f * s.body.cableLength());
    if (attempt(c)) return g;
  }
  if (best >= 0) return g;
  const int q = third(g.to, roll.edge);
  const int c = cableIndex(roll.edge[0], q);
  g.cables = {c >= 0 ? c : cableIndex(roll.edge[1], q)};
  g.rest_change_m = {-0.3 * s.body.cableLength()};
  return g;
}

std::string describe(const GaitSearchSettings& s) {
  std::ostringstream out;
  out << "max_candidates_per_roll=" << s.max_candidates_per_roll << " max_roll_s=" << s.max_roll_s
      << " perturbed_samples=" << s.perturbed_samples;
  if (s.perturbed_samples > 0) out << " perturb=" << s.perturb;
  if (gaitSearchWorlds(s) > s.perturbed_samples) out << " steep_world=1";
  return out.str();
}

int GaitSearch::lastPerturbedLandings() const { return impl_->last_landed; }

GaitTable findGait(const Scenario& scenario, const PhysicsSpec& physics, std::uint64_t seed,
                   const GaitSearchSettings& settings) {
  const Tensegrity body(scenario.robot.tensegrity);
  GaitSearch search(body, physics, seed, settings);
  GaitTable table;
  table.seed = seed;
  table.search_settings = describe(settings);
  for (int r = 0; r < static_cast<int>(body.rolls().size()); ++r)
    table.rolls.push_back(search.search(r, table.rolls));
  return table;
}

}  // namespace tensegrone::sim
