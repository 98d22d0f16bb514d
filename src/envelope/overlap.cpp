// Exact overlap and margin tests of two straight envelope triangles (see overlap.hpp).
//
// Why integers: step (2e) runs these tests on every candidate pair in every bisection
// round (tens of thousands on long close boundaries), and in Rational (mpq) arithmetic
// each one spent about 400k instructions in gcds and allocation. The six vertices are
// brought to one common denominator first (an exact similarity with a positive factor, so
// every sign and every comparison of squared distances is unchanged), and the tests run
// on the integer numerators:
//   - in FixedInt<2>, <4> or <8> (exact/fixed_int.hpp, no allocation) when the bit
//     lengths known in advance fit: with |coordinate| < 2^b and lambda = ln / ld of at
//     most l bits, the largest value formed is cross^2 * ld^2 or ln^2 * L * |s|^2 with
//     cross, L, |s|^2 < 2^(2b+3), so below 2^(4b+2l+6); the tier needs 4b + 2l + 7 <= 64N - 2;
//   - in GMP integers (no gcds either) beyond that, or when the odd parts of the
//     denominators have no common multiple below 2^62.
// Every route evaluates the same template, so the answers are identical.
#include "certmesh/envelope/overlap.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/fixed_int.hpp"

#include <algorithm>
#include <optional>

namespace certmesh::envelope {

namespace {

// An N-limb integer whose products are taken modulo 2^(64N): exact because every value
// the tests form is proven to fit (see the bounds above).
template <int N>
struct Wide {
  FixedInt<N> v;
};
template <int N>
Wide<N> operator+(const Wide<N>& a, const Wide<N>& b) { return {a.v + b.v}; }
template <int N>
Wide<N> operator-(const Wide<N>& a, const Wide<N>& b) { return {a.v - b.v}; }
template <int N>
Wide<N> operator*(const Wide<N>& a, const Wide<N>& b) { return {resized<N>(mul(a.v, b.v))}; }
template <int N>
int sign_of(const Wide<N>& a) { return certmesh::sign_of(a.v); }
template <int N>
int compare(const Wide<N>& a, const Wide<N>& b) { return certmesh::compare(a.v, b.v); }

int sign_of(const Integer& a) { return a.sign(); }
int compare(const Integer& a, const Integer& b) { return a.compare(b); }

template <class T>
struct Vec {
  T x, y;
};
template <class T>
Vec<T> operator-(const Vec<T>& a, const Vec<T>& b) { return {a.x - b.x, a.y - b.y}; }
template <class T>
bool same_point(const Vec<T>& a, const Vec<T>& b) {
  return compare(a.x, b.x) == 0 && compare(a.y, b.y) == 0;
}
template <class T>
T cross_of(const Vec<T>& u, const Vec<T>& v) { return u.x * v.y - u.y * v.x; }
template <class T>
T dot_of(const Vec<T>& u, const Vec<T>& v) { return u.x * v.x + u.y * v.y; }
template <class T>
int orient_of(const Vec<T>& a, const Vec<T>& b, const Vec<T>& c) { return sign_of(cross_of(b - a, c - a)); }

template <class T>
using Tri = std::array<Vec<T>, 3>;

template <class T>
int orientation(const Tri<T>& t) { return orient_of(t[0], t[1], t[2]); }

// Some edge line of a (CCW) has all of b in its closed outer half-plane.
template <class T>
bool edge_of_separates(const Tri<T>& a, const Tri<T>& b) {
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec<T>& p = a[k];
    const Vec<T>& q = a[(k + 1) % 3];
    if (std::all_of(b.begin(), b.end(), [&](const Vec<T>& x) { return orient_of(p, q, x) <= 0; })) return true;
  }
  return false;
}

template <class T>
bool overlap_of(Tri<T> a, Tri<T> b) {
  const int oa = orientation(a), ob = orientation(b);
  if (oa == 0 || ob == 0) return false;
  if (oa < 0) std::swap(a[1], a[2]);
  if (ob < 0) std::swap(b[1], b[2]);
  // Convex polygons with disjoint interiors are separated by an edge line of one of them.
  return !edge_of_separates(a, b) && !edge_of_separates(b, a);
}

// The closed segments [a0, a1] and [b0, b1] (neither a single point) cross at a point
// interior to both, or are collinear with a common part of positive length: the cases
// geom/segment.hpp calls Crossing and Overlapping.
template <class T>
bool meet_beyond_a_touch(const Vec<T>& a0, const Vec<T>& a1, const Vec<T>& b0, const Vec<T>& b1) {
  if (same_point(a0, a1) || same_point(b0, b1)) return false;
  const int o1 = orient_of(a0, a1, b0), o2 = orient_of(a0, a1, b1);
  if (o1 == 0 && o2 == 0) {  // collinear: compare the projections onto a1 - a0
    const Vec<T> d = a1 - a0;
    const T ta = dot_of(d, d), t0 = dot_of(b0 - a0, d), t1 = dot_of(b1 - a0, d);
    const T& lo_b = compare(t0, t1) <= 0 ? t0 : t1;
    const T& hi_b = compare(t0, t1) <= 0 ? t1 : t0;
    // max(0, lo_b) < min(ta, hi_b)
    return sign_of(hi_b) > 0 && compare(lo_b, ta) < 0 && compare(lo_b, hi_b) < 0 && sign_of(ta) > 0;
  }
  const int o3 = orient_of(b0, b1, a0), o4 = orient_of(b0, b1, a1);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

// Some vertex of s lies on a closed edge of t without being a vertex of t (overlap.hpp
// touch_off_vertices).
template <class T>
bool vertex_on_edge_of(const Tri<T>& s, const Tri<T>& t) {
  for (const Vec<T>& p : s) {
    if (same_point(p, t[0]) || same_point(p, t[1]) || same_point(p, t[2])) continue;
    for (std::size_t l = 0; l < 3; ++l) {
      const Vec<T>& q0 = t[l];
      const Vec<T>& q1 = t[(l + 1) % 3];
      if (orient_of(q0, q1, p) == 0 && sign_of(dot_of(p - q0, q1 - q0)) >= 0 && sign_of(dot_of(p - q1, q0 - q1)) >= 0)
        return true;
    }
  }
  return false;
}

template <class T>
T longest_squared_edge(const Tri<T>& t) {
  T l = dot_of(t[1] - t[0], t[1] - t[0]);
  for (std::size_t k = 1; k < 3; ++k) {
    const Vec<T> e = t[(k + 1) % 3] - t[k];
    const T s = dot_of(e, e);
    if (compare(s, l) > 0) l = s;
  }
  return l;
}

// The squared distance from v to [s0, s1] is below num / den (den > 0); an on-curve v whose
// nearest point is an on-curve end point of the segment does not count.
template <class T>
bool vertex_edge_nearer(const Tri<T>& a, const std::array<bool, 3>& a_on, const Tri<T>& b,
                        const std::array<bool, 3>& b_on, const T& num, const T& den) {
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t m = 0; m < 3; ++m) {
      const std::size_t m1 = (m + 1) % 3;
      const Vec<T>& v = a[k];
      const Vec<T> s = b[m1] - b[m];
      const Vec<T> from0 = v - b[m], from1 = v - b[m1];
      // The nearest point: b[m] (kind 0), b[m1] (kind 1) or an interior point (kind 2).
      const int kind = sign_of(dot_of(from0, s)) <= 0 ? 0 : sign_of(dot_of(from1, s)) >= 0 ? 1 : 2;
      if (a_on[k] && ((kind == 0 && b_on[m]) || (kind == 1 && b_on[m1]))) continue;
      bool nearer = false;
      if (kind == 2) {  // distance^2 = cross^2 / |s|^2
        const T c = cross_of(from0, s);
        nearer = compare(c * c * den, num * dot_of(s, s)) < 0;
      } else {
        const Vec<T>& d = kind == 0 ? from0 : from1;
        nearer = compare(dot_of(d, d) * den, num) < 0;
      }
      if (nearer) return true;
    }
  return false;
}

// The relation of a and b (overlap.hpp) with lambda = lambda_num / lambda_den >= 0; margin as
// dist(a, b) < sqrt(lambda_num^2 / lambda_den^2 * min(L_a, L_b)).
template <class T>
Relation relation_of(const Tri<T>& a, const std::array<bool, 3>& a_on, const Tri<T>& b,
                     const std::array<bool, 3>& b_on, const T& lambda_num, const T& lambda_den) {
  if (overlap_of(a, b)) return Relation::Overlap;
  if (sign_of(lambda_num) == 0)
    return vertex_on_edge_of(a, b) || vertex_on_edge_of(b, a) ? Relation::Touch : Relation::Apart;
  const T la = longest_squared_edge(a), lb = longest_squared_edge(b);
  const T num = lambda_num * lambda_num * (compare(la, lb) <= 0 ? la : lb);
  const T den = lambda_den * lambda_den;
  if (sign_of(num) <= 0) return Relation::Apart;  // nothing is nearer than distance 0
  // Distance 0 away from vertex pairs: crossing or collinear overlapping edges.
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t m = 0; m < 3; ++m)
      if (meet_beyond_a_touch(a[k], a[(k + 1) % 3], b[m], b[(m + 1) % 3])) return Relation::TooClose;
  // Otherwise the closed triangles' distance is attained between a vertex of one and an
  // edge of the other.
  return vertex_edge_nearer(a, a_on, b, b_on, num, den) || vertex_edge_nearer(b, b_on, a, a_on, num, den)
             ? Relation::TooClose
             : Relation::Apart;
}

// The twelve coordinates of a and b over one common denominator O * 2^E (O odd < 2^62), as
// FixedInt<4> numerators with their largest bit length; nullopt when they have no such form.
struct AlignedPair {
  FixedInt<4> x[6], y[6];
  int bits = 0;
};

std::optional<AlignedPair> aligned_fixed(const Triangle2& a, const Triangle2& b) {
  std::array<const Rational*, 12> c;
  for (std::size_t i = 0; i < 3; ++i) {
    c[2 * i] = &a[i].x, c[2 * i + 1] = &a[i].y;
    c[6 + 2 * i] = &b[i].x, c[6 + 2 * i + 1] = &b[i].y;
  }
  std::array<FixedInt<4>, 12> v;
  AlignedPair p;
  if (!align_to_fixed(c, 253, v, p.bits)) return std::nullopt;
  for (std::size_t i = 0; i < 6; ++i) p.x[i] = v[2 * i], p.y[i] = v[2 * i + 1];
  return p;
}

template <class T>
std::array<Tri<T>, 2> triangles_of(const AlignedPair& p, T (*convert)(const FixedInt<4>&)) {
  std::array<Tri<T>, 2> t;
  for (std::size_t i = 0; i < 6; ++i) t[i / 3][i % 3] = {convert(p.x[i]), convert(p.y[i])};
  return t;
}

template <int N>
Wide<N> to_wide(const FixedInt<4>& x) { return {resized<N>(x)}; }

// The same pair over the lcm of all denominators, in GMP integers (any size).
std::array<Tri<Integer>, 2> triangles_big(const Triangle2& a, const Triangle2& b) {
  std::vector<const Rational*> c;
  for (const Triangle2* t : {&a, &b})
    for (const Point2& q : *t) c.insert(c.end(), {&q.x, &q.y});
  const CommonDenominator cd = common_denominator_of(c);
  std::array<Tri<Integer>, 2> t;
  for (std::size_t i = 0; i < 6; ++i) t[i / 3][i % 3] = {cd.num[2 * i], cd.num[2 * i + 1]};
  return t;
}

int bit_length_of(const Integer& z) { return z.is_zero() ? 0 : static_cast<int>(msb(abs(z))) + 1; }

// Runs test(Tri<T> a, Tri<T> b, T lambda_num, T lambda_den) in the cheapest exact tier.
template <class Test>
Relation on_integers(const Triangle2& a, const Triangle2& b, const Rational& lambda, Test test) {
  const Integer ln = numerator(lambda), ld = denominator(lambda);
  const int l = std::max(bit_length_of(ln), bit_length_of(ld));
  if (const std::optional<AlignedPair> p = aligned_fixed(a, b); p && l <= 62) {
    const int need = 4 * p->bits + 2 * l + 7;
    auto run = [&](auto limbs) {
      constexpr int N = decltype(limbs)::value;
      const auto [ta, tb] = triangles_of<Wide<N>>(*p, &to_wide<N>);
      return test(ta, tb, Wide<N>{resized<N>(FixedInt<1>{{static_cast<std::uint64_t>(ln)}})},
                  Wide<N>{resized<N>(FixedInt<1>{{static_cast<std::uint64_t>(ld)}})});
    };
    if (need <= 64 * 2 - 2) return run(std::integral_constant<int, 2>{});
    if (need <= 64 * 4 - 2) return run(std::integral_constant<int, 4>{});
    if (need <= 64 * 8 - 2) return run(std::integral_constant<int, 8>{});
  }
  const auto [ta, tb] = triangles_big(a, b);
  return test(ta, tb, ln, ld);
}

}  // namespace

Rational triangle_area2(const Triangle2& t) { return cross(t[1] - t[0], t[2] - t[0]); }

Relation relation(const Triangle2& a, const std::array<bool, 3>& a_on_curve, const Triangle2& b,
                  const std::array<bool, 3>& b_on_curve, const Rational& lambda) {
  // The margin is relative to the SMALLER of the two elements (each measured by its own
  // longest edge): near a sharp corner a large corner-piece envelope sits at a distance
  // proportional to the corner radius from the small envelopes beyond the other curve's q,
  // and a margin relative to the larger one would shrink the corner forever (the ratio is
  // scale invariant). Relative to the smaller one, bisection still removes every violation.
  // One alignment of the six vertices serves the overlap and the margin test.
  return on_integers(a, b, abs(lambda), [&](const auto& ta, const auto& tb, const auto& ln, const auto& ld) {
    return relation_of(ta, a_on_curve, tb, b_on_curve, ln, ld);
  });
}

bool interiors_overlap(const Triangle2& a, const Triangle2& b) {
  return relation(a, {}, b, {}, Rational(0)) == Relation::Overlap;
}

bool touch_off_vertices(const Triangle2& a, const Triangle2& b) {
  return relation(a, {}, b, {}, Rational(0)) == Relation::Touch;
}

bool closer_than_margin(const Triangle2& a, const std::array<bool, 3>& a_on_curve,
                        const Triangle2& b, const std::array<bool, 3>& b_on_curve,
                        const Rational& lambda) {
  return lambda.sign() != 0 && relation(a, a_on_curve, b, b_on_curve, lambda) != Relation::Apart;
}

}  // namespace certmesh::envelope
