#pragma once
// A resting pose of the tensegrity body on a horizontal surface.
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone {

/// World node i = rotation * nodes_body[i] + center; `face` (ascending) rests on `surface`.
struct Pose {
  SurfaceId surface = kGround;
  FaceNodes face{0, 4, 8};
  Vec3 center = Vec3::Zero();
  Quat rotation = Quat::Identity();
};

}  // namespace tensegrone
