// A 3-vector of doubles (metres, or metres per second) and the few operations the models need;
// Eigen serves the heavy linear algebra, this keeps plain data plain.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <tuple>

namespace chaserig {

// A type of ours rather than an alias of std::array, so that argument-dependent lookup finds
// the operators below from any namespace (for an alias it would look in std only). Deriving from
// std::array keeps element access, iteration, comparison and brace init (Vec3{1, 2, 3}).
struct Vec3 : std::array<double, 3> {};

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Vec3 operator/(const Vec3& a, double s) { return {a[0] / s, a[1] / s, a[2] / s}; }
inline double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace chaserig

// Structured bindings (auto [x, y, z] = v) see a derived class as having one member, the base's
// array, unless the tuple protocol is declared for Vec3 itself; std::get is found through the base.
template <>
struct std::tuple_size<chaserig::Vec3> : std::integral_constant<std::size_t, 3> {};
template <std::size_t I>
struct std::tuple_element<I, chaserig::Vec3> {
  using type = double;
};
