#pragma once
// A plain 3D vector (mm, or N for forces in 3D), as trivial as Vec2 so that particle arrays stay dense.
#include <cmath>

namespace vac {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3& operator+=(Vec3& a, Vec3 b) {
  a.x += b.x, a.y += b.y, a.z += b.z;
  return a;
}
constexpr Vec3& operator-=(Vec3& a, Vec3 b) {
  a.x -= b.x, a.y -= b.y, a.z -= b.z;
  return a;
}
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
// sqrt of the sum of squares, as norm(Vec2) (no overflow guard: lengths up to 1e150 mm stay finite).
inline double norm(Vec3 a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

// A sphere of a 3D packing: centre and radius in mm; its index in the packing is its identity.
struct Sphere {
  Vec3 centre;    // mm
  double radius;  // mm
};

}  // namespace vac
