#include "tensegrone/tensegrity/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tensegrone/core/error.hpp"

namespace tensegrone {
namespace {

constexpr std::array<Edge, 6> kRods{{{0, 1}, {2, 3}, {4, 5}, {6, 7}, {8, 9}, {10, 11}}};
constexpr std::array<Edge, 24> kCables{{{1, 4},  {4, 8},  {7, 8},  {7, 11}, {3, 11}, {1, 3},
                                        {0, 10}, {9, 10}, {0, 9},  {2, 6},  {5, 6},  {2, 5},
                                        {0, 8},  {0, 4},  {1, 10}, {3, 10}, {9, 11}, {7, 9},
                                        {2, 4},  {1, 2},  {3, 6},  {6, 11}, {5, 7},  {5, 8}}};
constexpr std::array<Edge, 6> kVirtual{{{0, 7}, {1, 6}, {2, 8}, {3, 9}, {4, 10}, {5, 11}}};

/// s from sin(apex/2) = s / c with c^2 = (h - s)^2 + h^2 + s^2: with k = sin^2(apex/2),
/// (1 - 2k) s^2 + 2 k h s - 2 k h^2 = 0, the positive root.
double rodOffsetFromApex(double h, double apex_deg) {
  const double sh = std::sin(deg2rad(apex_deg) / 2.0);
  const double k = sh * sh;
  const double a = 1.0 - 2.0 * k, b = 2.0 * k * h, c = -2.0 * k * h * h;
  if (std::abs(a) < 1e-12) return -c / b;
  return (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
}

/// Rotation of the body's frame that puts the body vector `down_body` on -z and `forward_body`
/// (perpendicular to it) along yaw.
Mat3 restingRotation(const Vec3& down_body, const Vec3& forward_body, double yaw) {
  Mat3 b, w;
  b.col(0) = forward_body;
  b.col(2) = down_body;
  b.col(1) = down_body.cross(forward_body);
  const Vec3 fw(std::cos(yaw), std::sin(yaw), 0.0);
  const Vec3 dw(0.0, 0.0, -1.0);
  w.col(0) = fw;
  w.col(2) = dw;
  w.col(1) = dw.cross(fw);
  return w * b.transpose();
}

}  // namespace

const char* toString(RollKind k) {
  switch (k) {
    case RollKind::kClosedToOpen:
      return "DL";
    case RollKind::kOpenToClosed:
      return "LD";
    case RollKind::kOpenToOpen:
      return "LL";
  }
  return "DL";
}

Tensegrity::Tensegrity(double rod_length, double open_face_apex_deg)
    : rod_length_(rod_length), apex_deg_(open_face_apex_deg) {
  if (!(rod_length > 0.0) || !std::isfinite(rod_length))
    throw InputError("rod_length must be > 0, got " + std::to_string(rod_length));
  if (!(open_face_apex_deg > 0.0 && open_face_apex_deg <= 60.0))
    throw InputError("open_face_apex_deg must be in (0, 60], got " +
                     std::to_string(open_face_apex_deg));
  const double h = rod_length / 2.0;
  s_ = rodOffsetFromApex(h, open_face_apex_deg);
  const double s = s_;
  nodes_ = {Vec3(s, 0, -h), Vec3(s, 0, h),   Vec3(0, h, s),  Vec3(0, -h, s),
            Vec3(h, s, 0),  Vec3(-h, s, 0),  Vec3(-s, 0, h), Vec3(-s, 0, -h),
            Vec3(0, h, -s), Vec3(0, -h, -s), Vec3(h, -s, 0), Vec3(-h, -s, 0)};
  computeFaces();
  computeAdjacency();
  computeRolls();
}

Tensegrity::Tensegrity(const TensegritySpec& spec)
    : Tensegrity(spec.rod_length, spec.open_face_apex_deg) {}

double Tensegrity::cableLength() const { return (nodes_[1] - nodes_[4]).norm(); }

const std::array<Edge, 6>& Tensegrity::rods() { return kRods; }
const std::array<Edge, 24>& Tensegrity::cables() { return kCables; }
const std::array<Edge, 6>& Tensegrity::virtualEdges() { return kVirtual; }

bool Tensegrity::isCable(int a, int b) {
  const Edge e{std::min(a, b), std::max(a, b)};
  return std::find(kCables.begin(), kCables.end(), e) != kCables.end();
}

// The convex hull by brute force over the 220 node triples: a triple is a face when every other
// node lies strictly on one side of its plane (no four nodes are coplanar on the hull for apex <=
// 60 deg).
void Tensegrity::computeFaces() {
  face_of_.fill(-1);
  const double eps = 1e-9 * rod_length_;
  for (int i = 0; i < kNodes; ++i)
    for (int j = i + 1; j < kNodes; ++j)
      for (int k = j + 1; k < kNodes; ++k) {
        Vec3 n = (nodes_[j] - nodes_[i]).cross(nodes_[k] - nodes_[i]);
        int above = 0, below = 0;
        for (int m = 0; m < kNodes; ++m) {
          if (m == i || m == j || m == k) continue;
          const double d = n.dot(nodes_[m] - nodes_[i]);
          if (d > eps) ++above;
          if (d < -eps) ++below;
        }
        if (above + below != kNodes - 3 || (above != 0 && below != 0)) continue;
        if (above > 0) n = -n;  // outward: away from the other nodes
        n.normalize();
        const int idx = static_cast<int>(faces_.size());
        faces_.push_back({i, j, k});
        normals_.push_back(n);
        heights_.push_back(n.dot(nodes_[i]));
        const bool closed = isCable(i, j) && isCable(j, k) && isCable(i, k);
        kinds_.push_back(closed ? FaceKind::kClosed : FaceKind::kOpen);
        face_of_[(i * kNodes + j) * kNodes + k] = static_cast<signed char>(idx);
      }
  if (static_cast<int>(faces_.size()) != kFaces)
    throw InputError("tensegrity hull has " + std::to_string(faces_.size()) +
                     " faces, expected 20 (open_face_apex_deg out of range?)");
}

void Tensegrity::computeAdjacency() {
  neighbours_.assign(faces_.size(), {});
  for (int f = 0; f < kFaces; ++f)
    for (int k = 0; k < 3; ++k) {
      const Edge e{faces_[f][(k + 1) % 3], faces_[f][(k + 2) % 3]};
      const Edge edge{std::min(e[0], e[1]), std::max(e[0], e[1])};
      for (int g = 0; g < kFaces; ++g) {
        if (g == f) continue;
        const auto& fg = faces_[g];
        const bool has0 = std::find(fg.begin(), fg.end(), edge[0]) != fg.end();
        const bool has1 = std::find(fg.begin(), fg.end(), edge[1]) != fg.end();
        if (has0 && has1) neighbours_[f][k] = Neighbour{g, edge};
      }
      if (neighbours_[f][k].face < 0) throw InputError("tensegrity hull is not closed");
    }
}

void Tensegrity::computeRolls() {
  for (int f = 0; f < kFaces; ++f)
    for (const Neighbour& nb : neighbours_[f]) {
      Roll r;
      r.from = f;
      r.to = nb.face;
      r.edge = nb.edge;
      if (isClosed(f) && isClosed(nb.face)) throw InputError("closed-to-closed roll in the hull");
      r.kind = isClosed(f)         ? RollKind::kClosedToOpen
               : isClosed(nb.face) ? RollKind::kOpenToClosed
                                   : RollKind::kOpenToOpen;
      r.tip_angle = std::acos(std::clamp(normals_[f].dot(normals_[nb.face]), -1.0, 1.0));
      const Pose p = restingPose(kGround, 0.0, faces_[f], Vec2::Zero(), 0.0);
      r.travel = roll(p, nb.face).center.head<2>().norm();
      rolls_.push_back(r);
    }
}

int Tensegrity::faceIndex(FaceNodes nodes) const {
  for (int n : nodes)
    if (n < 0 || n >= kNodes) return -1;
  const FaceNodes f = canonicalFace(nodes);
  return face_of_[(f[0] * kNodes + f[1]) * kNodes + f[2]];
}

std::array<double, 3> Tensegrity::stabilityMargins(int face) const {
  const Vec3 p = heights_[face] * normals_[face];  // the centre's projection on the face's plane
  std::array<double, 3> m{};
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = nodes_[faces_[face][(k + 1) % 3]];
    const Vec3& b = nodes_[faces_[face][(k + 2) % 3]];
    m[k] = (b - a).cross(p - a).norm() / (b - a).norm();
  }
  return m;
}

const Roll* Tensegrity::findRoll(int from, int to) const {
  if (from < 0 || from >= kFaces) return nullptr;
  for (int k = 0; k < 3; ++k)
    if (neighbours_[from][k].face == to) return &rolls_[static_cast<std::size_t>(from * 3 + k)];
  return nullptr;
}

double Tensegrity::boundingRadius() const { return nodes_[0].norm(); }

std::vector<int> Tensegrity::takeoffFaceIndices(const TensegritySpec& spec) const {
  std::vector<int> out;
  if (spec.thrust_axis) {
    const Vec3 axis = spec.thrust_axis->normalized();
    const double cos_max = std::cos(deg2rad(spec.max_takeoff_tilt_deg));
    for (int f = 0; f < kFaces; ++f)
      if (-normals_[f].dot(axis) >= cos_max - 1e-12) out.push_back(f);
    return out;
  }
  for (const FaceNodes& t : spec.takeoff_faces) {
    const int f = faceIndex(t);
    if (f < 0)
      throw InputError("takeoff face (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) +
                       ", " + std::to_string(t[2]) + ") is not a face of the tensegrity");
    out.push_back(f);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<FaceNodes> Tensegrity::takeoffFaces(const TensegritySpec& spec) const {
  std::vector<FaceNodes> out;
  for (int f : takeoffFaceIndices(spec)) out.push_back(faces_[f]);
  return out;
}

Pose Tensegrity::restingPose(SurfaceId surface, double height, FaceNodes face, Vec2 xy,
                             double yaw_rad) const {
  const int f = faceIndex(face);
  if (f < 0)
    throw InputError("(" + std::to_string(face[0]) + ", " + std::to_string(face[1]) + ", " +
                     std::to_string(face[2]) + ") is not a face of the tensegrity");
  const Vec3& n = normals_[f];
  const Vec3 forward = (nodes_[faces_[f][0]] - heights_[f] * n).normalized();
  Pose p;
  p.surface = surface;
  p.face = faces_[f];
  p.rotation = Quat(restingRotation(n, forward, yaw_rad)).normalized();
  if (p.rotation.w() < 0.0) p.rotation.coeffs() = -p.rotation.coeffs();
  p.center = Vec3(xy.x(), xy.y(), height + heights_[f]);
  return p;
}

double Tensegrity::yawOf(const Pose& pose) const {
  const Vec3 d = pose.rotation * nodes_[pose.face[0]];
  return std::atan2(d.y(), d.x());
}

std::array<Vec3, Tensegrity::kNodes> Tensegrity::worldNodes(const Pose& pose) const {
  std::array<Vec3, kNodes> w;
  const Mat3 r = pose.rotation.toRotationMatrix();
  for (int i = 0; i < kNodes; ++i) w[i] = r * nodes_[i] + pose.center;
  return w;
}

Pose Tensegrity::partialRoll(const Pose& pose, int to_face, double fraction) const {
  const int from = faceIndex(pose.face);
  const Neighbour* nb = nullptr;
  if (from >= 0)
    for (const Neighbour& x : neighbours_[from])
      if (x.face == to_face) nb = &x;
  if (nb == nullptr) throw InputError("roll to a face that is not adjacent");
  const Vec3 a = pose.rotation * nodes_[nb->edge[0]] + pose.center;
  const Vec3 b = pose.rotation * nodes_[nb->edge[1]] + pose.center;
  const Vec3 u = (b - a).normalized();
  // The signed angle about the edge that turns the new face's outward normal onto -z.
  const Vec3 n = pose.rotation * normals_[to_face];
  const Vec3 down(0.0, 0.0, -1.0);
  const double angle = std::atan2(u.dot(n.cross(down)), n.dot(down));
  const Quat q(Eigen::AngleAxisd(fraction * angle, u));
  Pose out = pose;
  out.rotation = (q * pose.rotation).normalized();
  if (out.rotation.w() < 0.0) out.rotation.coeffs() = -out.rotation.coeffs();
  out.center = a + q * (pose.center - a);
  if (fraction == 1.0) out.face = faces_[to_face];
  return out;
}

Pose Tensegrity::roll(const Pose& pose, int to_face) const {
  Pose out = partialRoll(pose, to_face, 1.0);
  // The contact plane is exact: the new face rests at the old face's height.
  out.center.z() = pose.center.z() - heights_[faceIndex(pose.face)] + heights_[to_face];
  return out;
}

}  // namespace tensegrone
