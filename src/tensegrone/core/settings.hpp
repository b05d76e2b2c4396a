#pragma once
// Planner settings with names and documented defaults (docs/scenario.md lists them).
// Each struct's visit() names its fields, so io reads and writes them without knowing each one;
// the settings that choose a method are enums (their scenario texts are io's).
#include <cstdint>

namespace tensegrone {

/// How a rolling leg is searched (docs/rolling.md); scenario text `sst` | `reference`.
enum class RollingMethod {
  kSst,       ///< the paper's two stages (Alg. 7-10)
  kReference  ///< exact best-first search over the primitives
};

/// The aerial back end's collision term (docs/scenario.md); scenario text `esdf` | `guided`.
enum class CollisionMethod {
  kEsdf,   ///< eq. 11's ESDF term over the leg's box
  kGuided  ///< no ESDF: pushes away along the A* path (Fig. 10b)
};

/// Roadmap (paper Sec. 3, Alg. 1-5).
struct RoadmapSettings {
  int max_samples = 60000;       ///< N_max: the explicit cap on sampler draws
  double samples_per_m3 = 0.12;  ///< budget: draws per m^3 of the bounds (at most N_max)
  int min_samples = 600;         ///< draws made at least (budget floor; before the stall rule)
  int stall_draws = 60;          ///< M: stop after M draws without a new guard or joined components
  double max_time_s = 0.5;       ///< t_max: safety net on top of the sample budget
  double visibility_radius = 12.0;  ///< delta: guards farther than this are not seen
  double theta_local = 1.0;         ///< a sample this close to a rollable top is projected onto it
  double uvd_delta_t = 0.1;         ///< UVD: step along the normalized paths
  double uvd_delta_c = 0.1;         ///< UVD: step along each check line
  int k_paths = 4;                  ///< guide paths kept per mode graph
  /// > 0: sample only the corridor of this half width round the segment from start to goal, grown
  /// by region_growth until start and goal are joined or it covers the bounds (docs/roadmap.md,
  /// Query region); < 0: the whole bounds; 0: automatic (20 m where that corridor covers at most
  /// half of the bounds, else the whole bounds).
  double region_margin_m = 0.0;
  double region_growth = 2.0;
  template <class F>
  void visit(F&& f) {
    f("max_samples", max_samples);
    f("samples_per_m3", samples_per_m3);
    f("min_samples", min_samples);
    f("stall_draws", stall_draws);
    f("max_time_s", max_time_s);
    f("visibility_radius", visibility_radius);
    f("theta_local", theta_local);
    f("uvd_delta_t", uvd_delta_t);
    f("uvd_delta_c", uvd_delta_c);
    f("k_paths", k_paths);
    f("region_margin_m", region_margin_m);
    f("region_growth", region_growth);
  }
};

/// Rolling legs (paper Sec. 4.2, Alg. 7-10).
struct RollingSettings {
  RollingMethod planner = RollingMethod::kSst;
  int sst_iterations = 4000;     ///< N of Alg. 9
  int lead_t = 3000;             ///< Alg. 7: iterations guided by the guide path
  double guide_radius = 1.5;     ///< Alg. 7: r
  double delta_bn = 0.6;         ///< best-near radius
  double delta_s = 0.25;         ///< witness radius
  double delta_e = 0.2;          ///< Alg. 8: propagation stop distance
  double step_prop = 2.0;        ///< Alg. 8: Step_prop, the propagation target length
  int max_steps = 6;             ///< Alg. 8: tLengthMax
  int stage2_iterations = 3000;  ///< N of Alg. 10
  double stage2_radius = 1.5;    ///< stage 2 starts within this of the target
  double reference_resolution_m = 0.01;
  double reference_resolution_deg = 1.0;
  int reference_max_expansions = 400000;
  int sst_refine_iterations = 100;  ///< Alg. 9 is anytime: iterations kept after the first solution
  double goal_bias = 0.1;           ///< Alg. 7 addition: share of samples drawn at the goal
  double stage2_random = 0.2;       ///< Alg. 10: share of random (not greedy) control choices
  double stage2_ellipse_slack = 1.0;    ///< Alg. 10: information ellipse, |F1F2| + 2 (tol + slack)
  int shortcut_window = 14;             ///< post-pass: rolls per re-planned window (0 = off)
  double shortcut_radius = 0.7;         ///< post-pass: a window ends within this of the old path
  double shortcut_resolution_m = 0.05;  ///< post-pass: the window search's state merging
  double shortcut_resolution_deg = 5.0;
  int shortcut_max_expansions = 6000;   ///< post-pass: per window search
  double guide_fallback_spacing = 2.0;  ///< stage-1 fallback: waypoints along the guide (0 = off)
  double guide_fallback_radius = 0.5;   ///< stage-1 fallback: a waypoint is reached within this
  double geodesic_cell = 0.1;           ///< flood-fill grid of the ground, m (0 = no field)
  bool geodesic_guide = true;  ///< stage 1 without a guide: the geodesic path (else straight)
  int fallback_max_expansions = 60000;  ///< last resort: weighted best-first search (0 = off)
  double fallback_weight = 2.0;         ///< last resort: f = g + weight * h
  double fallback_resolution_m = 0.05;  ///< last resort: state merging
  double fallback_resolution_deg = 5.0;
  template <class F>
  void visit(F&& f) {
    f("planner", planner);
    f("sst_iterations", sst_iterations);
    f("lead_t", lead_t);
    f("guide_radius", guide_radius);
    f("delta_bn", delta_bn);
    f("delta_s", delta_s);
    f("delta_e", delta_e);
    f("step_prop", step_prop);
    f("max_steps", max_steps);
    f("stage2_iterations", stage2_iterations);
    f("stage2_radius", stage2_radius);
    f("reference_resolution_m", reference_resolution_m);
    f("reference_resolution_deg", reference_resolution_deg);
    f("reference_max_expansions", reference_max_expansions);
    f("sst_refine_iterations", sst_refine_iterations);
    f("goal_bias", goal_bias);
    f("stage2_random", stage2_random);
    f("stage2_ellipse_slack", stage2_ellipse_slack);
    f("shortcut_window", shortcut_window);
    f("shortcut_radius", shortcut_radius);
    f("shortcut_resolution_m", shortcut_resolution_m);
    f("shortcut_resolution_deg", shortcut_resolution_deg);
    f("shortcut_max_expansions", shortcut_max_expansions);
    f("guide_fallback_spacing", guide_fallback_spacing);
    f("guide_fallback_radius", guide_fallback_radius);
    f("geodesic_cell", geodesic_cell);
    f("geodesic_guide", geodesic_guide);
    f("fallback_max_expansions", fallback_max_expansions);
    f("fallback_weight", fallback_weight);
    f("fallback_resolution_m", fallback_resolution_m);
    f("fallback_resolution_deg", fallback_resolution_deg);
  }
};

/// Aerial legs (paper Sec. 4.1, eq. 1-13, Alg. 6).
struct AerialSettings {
  double resolution = 0.2;   ///< voxel size of the leg's grid and ESDF
  double esdf_margin = 2.0;  ///< the leg's ESDF box grows by this around its guide and ends
  double epsilon1 = 1.5;     ///< eq. 4: weight of h1, distance to goal
  double epsilon2 = 1.0;     ///< eq. 4: weight of h2, distance to the guide path
  int astar_max_expansions = 200000;
  double lambda_s = 1.0;   ///< eq. 11: smoothness
  double lambda_c = 10.0;  ///< eq. 11: collision
  double lambda_d = 1.0;   ///< eq. 11: feasibility
  double d_min = 0.3;      ///< eq. 11: wanted ESDF margin beyond the inflated radius
  CollisionMethod collision = CollisionMethod::kEsdf;
  int optimizer_iterations = 200;
  int time_reallocations = 8;
  double control_point_spacing =
      0.5;                ///< initial B-spline control points lie about this far apart (m)
  int guided_rounds = 3;  ///< collision "guided": collision checks that add anchors
  template <class F>
  void visit(F&& f) {
    f("resolution", resolution);
    f("esdf_margin", esdf_margin);
    f("epsilon1", epsilon1);
    f("epsilon2", epsilon2);
    f("astar_max_expansions", astar_max_expansions);
    f("lambda_s", lambda_s);
    f("lambda_c", lambda_c);
    f("lambda_d", lambda_d);
    f("d_min", d_min);
    f("collision", collision);
    f("optimizer_iterations", optimizer_iterations);
    f("time_reallocations", time_reallocations);
    f("control_point_spacing", control_point_spacing);
    f("guided_rounds", guided_rounds);
  }
};

/// The scenario's `planner` section.
struct PlannerSettings {
  std::uint64_t seed = 1;
  double time_limit_s = 1.0;
  /// Anytime: after the first plan, follow at most this many further guide paths (those whose
  /// roadmap cost lies below the best plan's energy) and keep the cheapest plan; 0 = first plan.
  int improve_attempts = 3;
  RoadmapSettings roadmap;
  RollingSettings rolling;
  AerialSettings aerial;
};

}  // namespace tensegrone
