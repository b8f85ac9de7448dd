// The float arithmetic rcssserver3d does around ODE (its "salt" library: float vectors, column-major
// float 4x4 matrices), reproduced so that the twin rounds where the server rounds. Values go
// into ODE as doubles of these floats, as the server's do.
#pragma once

#include <cmath>

#include <ode/ode.h>

namespace skillforge::ode_twin {

struct Vec3f {
  float x = 0, y = 0, z = 0;
  Vec3f operator+(const Vec3f& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3f operator-(const Vec3f& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3f operator*(float s) const { return {x * s, y * s, z * s}; }
  Vec3f operator/(float s) const { return {x / s, y / s, z / s}; }
  Vec3f& operator+=(const Vec3f& o) { return *this = *this + o; }
  float length() const { return std::sqrt(x * x + y * y + z * z); }
};

inline Vec3f toFloat(const dReal* v) { return {float(v[0]), float(v[1]), float(v[2])}; }

// A rigid transform as salt keeps it: m[col * 4 + row].
struct Mat4f {
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  float& el(int row, int col) { return m[col * 4 + row]; }
  float el(int row, int col) const { return m[col * 4 + row]; }

  static Mat4f rotationZ(float angle_rad) {
    Mat4f r;
    const float c = float(std::cos(double(angle_rad))), s = float(std::sin(double(angle_rad)));
    r.el(0, 0) = c, r.el(0, 1) = -s, r.el(1, 0) = s, r.el(1, 1) = c;
    return r;
  }
  // A body's rotation (and, with `with_position`, its position) from ODE.
  static Mat4f ofBody(dBodyID body, bool with_position) {
    const dReal* r = dBodyGetRotation(body);
    Mat4f t;
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) t.el(row, col) = float(r[row * 4 + col]);
    if (with_position) {
      const dReal* p = dBodyGetPosition(body);
      t.m[12] = float(p[0]), t.m[13] = float(p[1]), t.m[14] = float(p[2]);
    }
    return t;
  }
  void toOde(dMatrix3 out) const {
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) out[row * 4 + col] = el(row, col);
      out[row * 4 + 3] = 0;
    }
  }
  Vec3f pos() const { return {m[12], m[13], m[14]}; }

  Vec3f rotate(const Vec3f& v) const {
    return {v.x * m[0] + v.y * m[4] + v.z * m[8], v.x * m[1] + v.y * m[5] + v.z * m[9], v.x * m[2] + v.y * m[6] + v.z * m[10]};
  }
  Vec3f operator*(const Vec3f& v) const {
    return {v.x * m[0] + v.y * m[4] + v.z * m[8] + m[12], v.x * m[1] + v.y * m[5] + v.z * m[9] + m[13],
            v.x * m[2] + v.y * m[6] + v.z * m[10] + m[14]};
  }
  Mat4f operator*(const Mat4f& o) const {
    Mat4f r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        r.el(i, j) = el(i, 0) * o.el(0, j) + el(i, 1) * o.el(1, j) + el(i, 2) * o.el(2, j) + el(i, 3) * o.el(3, j);
    return r;
  }
  // Transposes the rotation and inverts the position with it (salt's InvertRotationMatrix).
  void invertRotation() {
    std::swap(el(0, 1), el(1, 0));
    std::swap(el(0, 2), el(2, 0));
    std::swap(el(1, 2), el(2, 1));
    const Vec3f p = rotate(pos());
    m[12] = -p.x, m[13] = -p.y, m[14] = -p.z;
  }
};

// salt's gDegToRad / gRadToDeg: computed in double, returned as the argument's type.
inline float degToRad(float deg) { return float(deg * (M_PI / 180.0)); }
inline float radToDeg(double rad) { return float(rad * (180.0 / M_PI)); }

}  // namespace skillforge::ode_twin
