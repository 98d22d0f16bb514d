// bezier/jacobian.hpp. The map is first scaled to integer control points (an exact
// similarity by the common denominator L), so every product below is an Integer one; the
// scale L^2, the factor n^2 of the derivatives and the multinomial denominators are
// folded into one rational scale at the end.
#include "certmesh/bezier/jacobian.hpp"

#include <boost/multiprecision/integer.hpp>

#include <cstdint>
#include <type_traits>

namespace certmesh {

static_assert(sizeof(long) == 8, "the __int128 fast path converts through long (mpz_get_si)");

namespace {

struct IntVec {
  Integer x, y;
};

void require_map(const BezierTriangle& p, const char* what) {
  require_triangle_net(p, what);
  if (p.degree < 1) throw InputError(std::string(what) + ": a degree-0 triangle has no Jacobian");
}

template <class V, class Diff>
BernsteinTriangle<V> derivative_net(const BernsteinTriangle<V>& p, bool along_v, Diff diff) {
  const int m = p.degree - 1;
  BernsteinTriangle<V> d{m, {}};
  d.net.reserve(triangle_net_size(m));
  for (int i = m; i >= 0; --i)
    for (int j = m - i; j >= 0; --j) {
      const int k = m - i - j;
      d.net.push_back(diff(along_v ? p.at(i, j + 1, k) : p.at(i + 1, j, k), p.at(i, j, k + 1)));
    }
  return d;
}

}  // namespace

BezierTriangle derivative_u(const BezierTriangle& p) {
  require_map(p, "derivative_u");
  const Rational n(p.degree);
  return derivative_net(p, false, [&](const Point2& a, const Point2& b) { return n * (a - b); });
}

BezierTriangle derivative_v(const BezierTriangle& p) {
  require_map(p, "derivative_v");
  const Rational n(p.degree);
  return derivative_net(p, true, [&](const Point2& a, const Point2& b) { return n * (a - b); });
}

namespace {

// det and Q raw sums (times C(g), without the cofactors) over integer derivative nets of
// value type V: Integer in general, __int128 when the bit lengths allow (see below).
template <class V>
struct Vec {
  V x, y;
};

template <class V>
V weight_as(const ProductTerm& t) {
  if constexpr (std::is_same_v<V, Integer>) return t.weight;
  else return static_cast<V>(t.small_weight);
}

template <class V>
void raw_products(const BernsteinTriangle<Vec<V>>& du, const BernsteinTriangle<Vec<V>>& dv,
                  const ProductTable& table, bool with_q, std::vector<V>& det, std::vector<V>& q) {
  det.assign(table.result_multinomial.size(), V(0));
  q.assign(with_q ? table.result_multinomial.size() : 0, V(0));
  for (const ProductTerm& t : table.terms) {
    const Vec<V>& ur = du.net[t.r];
    const Vec<V>& vr = dv.net[t.r];
    const Vec<V>& us = du.net[t.s];
    const Vec<V>& vs = dv.net[t.s];
    const V w = weight_as<V>(t);
    det[t.g] += w * (ur.x * vs.y - ur.y * vs.x);
    if (with_q) q[t.g] += w * (ur.x * (us.x - vs.x) + ur.y * (us.y - vs.y) + vr.x * vs.x + vr.y * vs.y);
  }
}

Integer from_int128(__int128 v) {
  if (v >= INT64_MIN && v <= INT64_MAX) return Integer(static_cast<long>(v));
  const bool negative = v < 0;
  unsigned __int128 m = negative ? static_cast<unsigned __int128>(-(v + 1)) + 1 : static_cast<unsigned __int128>(v);
  Integer r = Integer(static_cast<unsigned long>(m >> 64)) << 64;
  r += Integer(static_cast<unsigned long>(m));
  return negative ? Integer(-r) : r;
}

std::size_t bits_of(const Integer& z) { return z.is_zero() ? 0 : boost::multiprecision::msb(abs(z)) + 1; }

std::size_t bits_of(std::size_t v) {
  std::size_t b = 0;
  while (v > 0) { ++b; v >>= 1; }
  return b;
}

}  // namespace

IntegerJacobianNets integer_jacobian_nets(const BezierTriangle& p, bool with_q) {
  require_map(p, "integer_jacobian_nets");
  Integer common = 1;
  for (const Point2& c : p.net)
    for (const Rational* v : {&c.x, &c.y}) {
      const Integer den = denominator_of(*v);
      if (den != 1 && den != common) common = boost::multiprecision::lcm(common, den);
    }
  BernsteinTriangle<IntVec> ip{p.degree, {}};
  ip.net.reserve(p.net.size());
  std::size_t point_bits = 0;
  const auto scaled = [&](const Rational& v) {
    const Integer den = denominator_of(v);
    Integer z = den == common ? numerator_of(v) : Integer(numerator_of(v) * (common / den));
    point_bits = std::max(point_bits, bits_of(z));
    return z;
  };
  for (const Point2& c : p.net) {
    Integer x = scaled(c.x);
    ip.net.push_back({std::move(x), scaled(c.y)});
  }
  const ProductTable& table = product_table(p.degree - 1, p.degree - 1);

  // Fast path: a derivative component has at most point_bits + 1 bits; a raw sum has at most
  // terms.size() summands, each a weight times up to 6 products of two components; times
  // the cofactor. When that bound fits in 126 bits everything is exact in __int128.
  std::vector<Integer> det, q;
  const std::size_t need = 2 * (point_bits + 1) + table.weight_bits + bits_of(6 * table.terms.size()) + table.cofactor_bits;
  if (need <= 126 && point_bits <= 62 && table.weight_bits <= 62 && table.cofactor_bits <= 62) {
    using Wide = __int128;
    BernsteinTriangle<Vec<Wide>> ipw{p.degree, {}};
    for (const IntVec& c : ip.net) ipw.net.push_back({c.x.convert_to<long>(), c.y.convert_to<long>()});  // mpz_get_si
    const auto diff = [](const Vec<Wide>& a, const Vec<Wide>& b) { return Vec<Wide>{a.x - b.x, a.y - b.y}; };
    std::vector<Wide> wd, wq;
    raw_products(derivative_net(ipw, false, diff), derivative_net(ipw, true, diff), table, with_q, wd, wq);
    det.reserve(wd.size());
    q.reserve(wq.size());
    for (std::size_t g = 0; g < wd.size(); ++g) {
      const Wide cof = table.small_cofactor[g];
      det.push_back(from_int128(wd[g] * cof));
      if (with_q) q.push_back(from_int128(wq[g] * cof));
    }
  } else {
    BernsteinTriangle<Vec<Integer>> ipz{p.degree, {}};
    for (const IntVec& c : ip.net) ipz.net.push_back({c.x, c.y});
    const auto diff = [](const Vec<Integer>& a, const Vec<Integer>& b) { return Vec<Integer>{a.x - b.x, a.y - b.y}; };
    raw_products(derivative_net(ipz, false, diff), derivative_net(ipz, true, diff), table, with_q, det, q);
    for (std::size_t g = 0; g < det.size(); ++g) det[g] *= table.cofactor[g];
    for (std::size_t g = 0; g < q.size(); ++g) q[g] *= table.cofactor[g];
  }
  const int d = 2 * (p.degree - 1);
  const Integer n2 = Integer(p.degree) * p.degree;
  return {{d, std::move(det)}, {d, std::move(q)}, Rational(table.common_multiple * common * common, n2)};
}

JacobianPolynomials jacobian_polynomials(const BezierTriangle& p) {
  IntegerJacobianNets in = integer_jacobian_nets(p);
  JacobianPolynomials out{{in.det.degree, {}}, {in.q.degree, {}}};
  for (const Integer& c : in.det.net) out.det.net.push_back(Rational(c) / in.scale);
  for (const Integer& c : in.q.net) out.q.net.push_back(Rational(c) / in.scale);
  return out;
}

Rational signed_area(const BezierTriangle& p) {
  const BernsteinTriangle<Rational> det = jacobian_polynomials(p).det;
  Rational sum = 0;
  for (const Rational& c : det.net) sum += c;
  return sum / Rational(static_cast<long>(det.net.size())) / 2;
}

}  // namespace certmesh
