// certmesh/geom/point.hpp — exact points and vectors in the plane.
//
// Point2 is used both as a point and as a vector (differences, control vectors).
// Coordinates are exact Rationals; all operations are exact.
// Orientation convention of the whole project: counter-clockwise is positive
// (cross(b - a, c - a) > 0 for a CCW triangle a, b, c).
#pragma once

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/number.hpp"

#include <cstddef>
#include <ostream>

namespace certmesh {

struct Point2 {
  Rational x;
  Rational y;

  Point2() = default;
  Point2(Rational x_, Rational y_) : x(std::move(x_)), y(std::move(y_)) {}

  friend bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Point2& a, const Point2& b) { return !(a == b); }
  // Lexicographic (x, then y): a total order for sorting and maps.
  friend bool operator<(const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  }
  friend Point2 operator+(const Point2& a, const Point2& b) { return {a.x + b.x, a.y + b.y}; }
  friend Point2 operator-(const Point2& a, const Point2& b) { return {a.x - b.x, a.y - b.y}; }
  friend Point2 operator-(const Point2& a) { return {-a.x, -a.y}; }
  friend Point2 operator*(const Rational& s, const Point2& a) { return {s * a.x, s * a.y}; }
  friend Point2 operator*(const Point2& a, const Rational& s) { return {s * a.x, s * a.y}; }
  friend Point2 operator/(const Point2& a, const Rational& s) { return {a.x / s, a.y / s}; }
  Point2& operator+=(const Point2& b) { x += b.x; y += b.y; return *this; }
  Point2& operator-=(const Point2& b) { x -= b.x; y -= b.y; return *this; }
  Point2& operator*=(const Rational& s) { x *= s; y *= s; return *this; }

  friend std::ostream& operator<<(std::ostream& os, const Point2& p) {
    return os << '(' << p.x << ", " << p.y << ')';
  }
};

inline Rational dot(const Point2& a, const Point2& b) { return a.x * b.x + a.y * b.y; }
// z-component of the 3D cross product: positive when b is CCW from a.
inline Rational cross(const Point2& a, const Point2& b) { return a.x * b.y - a.y * b.x; }
inline Rational squared_length(const Point2& a) { return dot(a, a); }
inline Rational squared_distance(const Point2& a, const Point2& b) { return squared_length(b - a); }
inline Point2 midpoint(const Point2& a, const Point2& b) { return (a + b) / Rational(2); }

// Hash of the exact coordinates, for std::unordered_map keyed by points: one exact comparison
// per lookup instead of the log n comparisons (and the ordering cost) of std::map.
struct Point2Hash {
  std::size_t operator()(const Point2& p) const { return hash_of(p.x) * 1000003u ^ hash_of(p.y); }
};

}  // namespace certmesh
