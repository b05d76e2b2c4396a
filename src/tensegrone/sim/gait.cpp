// findGait (docs/sim.md, Gait search): for every directed roll, a cable command found in simulation
// on flat ground. As NTRT's T6 controller does, a roll retracts cables until the contact face
// changes, then restores them. Commands found for one roll are tried first on the rolls the body's
// symmetries map it to; the rest of the candidates come in a seeded order.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "tensegrone/core/random.hpp"
#include "tensegrone/sim/roll.hpp"
#include "tensegrone/sim/simulator.hpp"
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
  double fraction = 0.0;  // contraction, a fraction of the cable length
};

// Near the tipping edge first (docs/sim.md, Gait search): the landing face's cables, then the
// cables at its free node, then at the edge's nodes; in a seeded order within each group.
std::vector<Candidate> candidates(const Roll& roll, const Tensegrity& body, Rng& rng) {
  const FaceNodes from = body.faces()[roll.from], to = body.faces()[roll.to];
  const int q = third(to, roll.edge), p = third(from, roll.edge);
  std::vector<std::vector<int>> groups(4);
  for (int i = 0; i < kCables; ++i) {
    const Edge& c = Tensegrity::cables()[i];
    const auto has = [&](int n) { return c[0] == n || c[1] == n; };
    const bool on_to = (has(q) && (has(roll.edge[0]) || has(roll.edge[1])));
    if (on_to)
      groups[0].push_back(i);
    else if (has(q))
      groups[1].push_back(i);
    else if (has(roll.edge[0]) || has(roll.edge[1]))
      groups[2].push_back(i);
    else if (!has(p))
      groups[3].push_back(i);
  }
  std::vector<Candidate> out;
  const double fractions[] = {0.3, 0.45, 0.2, 0.6};
  // Both cables of the landing face together (a closed face has two beside the edge).
  if (groups[0].size() == 2)
    for (double f : fractions) out.push_back({groups[0], f});
  for (double f : fractions)
    for (auto& g : groups) {
      std::vector<int> order = g;
      rng.shuffle(order);
      for (int c : order) out.push_back({{c}, f});
    }
  return out;
}

}  // namespace

GaitTable findGait(const Scenario& scenario, const PhysicsSpec& physics, std::uint64_t seed,
                   const GaitSearchSettings& settings) {
  const Tensegrity body(scenario.robot.tensegrity);
  WorldSpec flat;
  flat.bounds = Aabb{Vec3(-50, -50, 0), Vec3(50, 50, 10)};
  const world::World world(flat);
  SimBody sim(flat, body, physics);
  const BodyObserver obs(body, world, physics.rod_radius_m, kFaceEpsilon * body.rodLength());
  const std::vector<Symmetry> symmetries = bodySymmetries(body);
  Rng rng(seed, 0x6a17);

  GaitTable table;
  table.seed = seed;
  std::ostringstream set;
  set << "max_candidates_per_roll=" << settings.max_candidates_per_roll
      << " max_roll_s=" << settings.max_roll_s;
  table.search_settings = set.str();

  const auto tryCommand = [&](const Roll& roll, GaitRoll cmd) {
    sim.place(body.restingPose(kGround, 0.0, body.faces()[roll.from], Vec2::Zero(), 0.0));
    if (!settle(sim, obs, physics, 3.0)) return false;
    try {
      const RollResult r = executeRoll(sim, obs, physics, cmd);
      return r.landed && r.settled && r.end.face_known && r.end.face == cmd.to;
    } catch (const Unstable&) {
      return false;
    }
  };

  for (const Roll& roll : body.rolls()) {
    GaitRoll g;
    g.from = body.faces()[roll.from];
    g.to = body.faces()[roll.to];
    g.speed_m_per_s = physics.motor_speed_m_per_s;
    g.timeout_s = settings.max_roll_s;
    bool found = false;
    int tried = 0;
    // The images of the commands already found.
    for (const GaitRoll& known : table.rolls) {
      if (found || tried >= settings.max_candidates_per_roll) break;
      if (!known.verified) continue;
      for (const Symmetry& s : symmetries) {
        if (s.face(known.from) != g.from || s.face(known.to) != g.to) continue;
        GaitRoll c = g;
        for (int k : known.cables) c.cables.push_back(s.cable(k));
        c.rest_change_m = known.rest_change_m;
        ++tried;
        if (tryCommand(roll, c)) {
          g = c;
          found = true;
        }
        break;
      }
    }
    for (const Candidate& cand : candidates(roll, body, rng)) {
      if (found || tried >= settings.max_candidates_per_roll) break;
      GaitRoll c = g;
      c.cables = cand.cables;
      c.rest_change_m.assign(cand.cables.size(), -cand.fraction * body.cableLength());
      ++tried;
      if (tryCommand(roll, c)) {
        g = c;
        found = true;
      }
    }
    g.verified = found;
    if (!found) {  // keep the landing face's cable as a best guess, marked unverified
      const int c = cableIndex(roll.edge[0], third(g.to, roll.edge));
      g.cables = {c >= 0 ? c : cableIndex(roll.edge[1], third(g.to, roll.edge))};
      g.rest_change_m = {-0.3 * body.cableLength()};
    }
    table.rolls.push_back(g);
  }
  return table;
}

}  // namespace tensegrone::sim
