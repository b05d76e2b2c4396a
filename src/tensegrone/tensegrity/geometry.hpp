#pragma once
// The six-bar tensegrity's rigid geometry (paper Sec. 2; docs/tensegrity.md): nodes, rods,
// cables, virtual edges, the 20 hull faces, their adjacency, the 60 directed rolls, resting poses
// and the exact roll about a shared edge.
#include <array>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone {

using Edge = std::array<int, 2>;  ///< two node numbers, ascending

/// Closed faces (the paper's Delta: all edges cables) and open faces (Lambda: one virtual edge).
enum class FaceKind { kClosed, kOpen };
/// The three kinds of single roll (no closed-to-closed roll exists).
enum class RollKind { kClosedToOpen, kOpenToClosed, kOpenToOpen };
const char* toString(RollKind k);

/// The face across one edge of a face.
struct Neighbour {
  int face = -1;
  Edge edge{0, 0};
};

/// One directed face-to-face roll about the shared edge.
struct Roll {
  int from = -1;
  int to = -1;
  Edge edge{0, 0};
  RollKind kind = RollKind::kClosedToOpen;
  double tip_angle =
      0.0;              ///< rad: the body's rotation, the angle between the faces' outward normals
  double travel = 0.0;  ///< m: ground distance between the centre's projections before and after
};

class Tensegrity {
 public:
  static constexpr int kNodes = 12;
  static constexpr int kFaces = 20;

  /// @pre rod_length > 0, 0 < open_face_apex_deg <= 60 (60 = regular icosahedron; above it the hull
  /// changes its faces). @throws InputError otherwise.
  explicit Tensegrity(double rod_length = 0.8, double open_face_apex_deg = 45.0);
  explicit Tensegrity(const TensegritySpec& spec);

  double rodLength() const { return rod_length_; }
  double apexDeg() const { return apex_deg_; }
  /// s: half the distance between two parallel rods, from sin(apex/2) = s / c.
  double rodOffset() const { return s_; }
  /// c: length of every cable.
  double cableLength() const;

  /// Body-frame node positions, numbered as in tensegrity.md (origin at the centre).
  const std::array<Vec3, kNodes>& nodesBody() const { return nodes_; }
  static const std::array<Edge, 6>& rods();
  static const std::array<Edge, 24>& cables();
  static const std::array<Edge, 6>& virtualEdges();
  /// True when (a, b), in any order, is a cable.
  static bool isCable(int a, int b);

  /// The 20 hull faces (computed from the nodes), ascending triples in lexicographic order.
  const std::vector<FaceNodes>& faces() const { return faces_; }
  /// Index of a face given in any node order; -1 when the triple is not a face.
  int faceIndex(FaceNodes nodes) const;
  bool isClosed(int face) const { return kinds_[face] == FaceKind::kClosed; }
  FaceKind kind(int face) const { return kinds_[face]; }
  /// Neighbour k lies across the edge opposite node faces()[face][k].
  const std::array<Neighbour, 3>& neighbours(int face) const { return neighbours_[face]; }
  /// Outward unit normal of a face in the body frame.
  const Vec3& outwardNormal(int face) const { return normals_[face]; }
  /// Height of the centre above a surface the face rests on.
  double centreHeight(int face) const { return heights_[face]; }
  /// Distance in the face's plane from the centre's projection (the circumcentre) to the edge
  /// opposite node k: how far the centre may shift before the body tips over that edge.
  std::array<double, 3> stabilityMargins(int face) const;

  /// The 60 directed rolls, ordered by (from, neighbour slot).
  const std::vector<Roll>& rolls() const { return rolls_; }
  /// The roll from `from` to `to`, or nullptr when they are not adjacent.
  const Roll* findRoll(int from, int to) const;

  /// Radius of the sphere through all nodes: sqrt(h^2 + s^2).
  double boundingRadius() const;

  /// Takeoff faces (paper Sec. 2): the spec's explicit list, or, with a thrust axis, every face
  /// whose upward direction when resting on it (minus its outward normal) is within
  /// max_takeoff_tilt_deg of the body-frame thrust axis. Ascending face indices. @throws InputError
  /// for a triple that is no face.
  std::vector<int> takeoffFaceIndices(const TensegritySpec& spec) const;
  /// The same faces as ascending node triples.
  std::vector<FaceNodes> takeoffFaces(const TensegritySpec& spec) const;

  /// The pose resting on `face` on a horizontal surface at `height` (docs/scenario.md): the
  /// centre's projection (the face's circumcentre) at xy, yaw = direction from xy to the face's
  /// lowest-numbered node. @throws InternalError when `face` is not a face (a broken precondition).
  Pose restingPose(SurfaceId surface, double height, FaceNodes face, Vec2 xy, double yaw_rad) const;
  /// Yaw of a resting pose as defined above.
  double yawOf(const Pose& pose) const;
  /// World positions of the 12 nodes.
  std::array<Vec3, kNodes> worldNodes(const Pose& pose) const;

  /// The exact roll onto the adjacent face `to_face` about the shared edge, which stays fixed in
  /// the world; the new face ends on the plane with no node below it. @pre to_face is adjacent to
  /// pose.face.
  Pose roll(const Pose& pose, int to_face) const;
  /// The rotation of the body in mid roll: angle `fraction` * tip angle about the shared edge (0 =
  /// the pose, 1 = roll(pose, to_face)).
  Pose partialRoll(const Pose& pose, int to_face, double fraction) const;

 private:
  void computeFaces();
  void computeAdjacency();
  void computeRolls();

  double rod_length_ = 0.8;
  double apex_deg_ = 45.0;
  double s_ = 0.0;
  std::array<Vec3, kNodes> nodes_;
  std::vector<FaceNodes> faces_;
  std::vector<FaceKind> kinds_;
  std::vector<Vec3> normals_;
  std::vector<double> heights_;
  std::vector<std::array<Neighbour, 3>> neighbours_;
  std::vector<Roll> rolls_;
  std::array<signed char, kNodes * kNodes * kNodes> face_of_{};
};

}  // namespace tensegrone
