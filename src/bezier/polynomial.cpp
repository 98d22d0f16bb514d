// Power-basis polynomials over the rationals: Euclid, Sturm sequences, bisection.
#include "certmesh/bezier/polynomial.hpp"

#include "certmesh/bezier/bernstein.hpp"

#include <stdexcept>

namespace certmesh {

void trim(PowerPolynomial& p) {
  while (!p.empty() && sign_of(p.back()) == 0) p.pop_back();
}

PowerPolynomial power_from_bernstein(const std::vector<Rational>& b) {
  const int n = static_cast<int>(b.size()) - 1;
  PowerPolynomial a(b.size(), Rational(0));
  for (int k = 0; k <= n; ++k) {
    Rational sum(0);
    for (int i = 0; i <= k; ++i) {
      const Rational term = Rational(binomial(k, i)) * b[static_cast<std::size_t>(i)];
      if ((k - i) % 2 == 0) sum += term; else sum -= term;
    }
    a[static_cast<std::size_t>(k)] = Rational(binomial(n, k)) * sum;
  }
  trim(a);
  return a;
}

Rational evaluate_power(const PowerPolynomial& p, const Rational& t) {
  Rational r(0);
  for (std::size_t k = p.size(); k-- > 0;) r = r * t + p[k];
  return r;
}

PowerPolynomial derivative(const PowerPolynomial& p) {
  PowerPolynomial d;
  for (std::size_t k = 1; k < p.size(); ++k) d.push_back(Rational(static_cast<long>(k)) * p[k]);
  trim(d);
  return d;
}

PowerPolynomial multiply(const PowerPolynomial& a, const PowerPolynomial& b) {
  if (a.empty() || b.empty()) return {};
  PowerPolynomial p(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) p[i + j] += a[i] * b[j];
  trim(p);
  return p;
}

std::pair<PowerPolynomial, PowerPolynomial> divide(const PowerPolynomial& a, const PowerPolynomial& b_in) {
  PowerPolynomial b = b_in;
  trim(b);
  if (b.empty()) throw std::invalid_argument("divide: division by the zero polynomial");
  PowerPolynomial r = a;
  trim(r);
  if (r.size() < b.size()) return {{}, r};
  PowerPolynomial q(r.size() - b.size() + 1, Rational(0));
  for (std::size_t k = q.size(); k-- > 0;) {
    const Rational f = r[k + b.size() - 1] / b.back();
    q[k] = f;
    for (std::size_t j = 0; j < b.size(); ++j) r[k + j] -= f * b[j];
  }
  trim(q);
  trim(r);
  return {q, r};
}

PowerPolynomial polynomial_gcd(PowerPolynomial a, PowerPolynomial b) {
  trim(a);
  trim(b);
  while (!b.empty()) {
    PowerPolynomial r = divide(a, b).second;
    a = std::move(b);
    b = std::move(r);
  }
  if (!a.empty()) {
    const Rational lead = a.back();
    for (Rational& c : a) c /= lead;
  }
  return a;
}

namespace {

// Squarefree part: same distinct roots, all simple (so the Sturm count is plain).
PowerPolynomial squarefree(const PowerPolynomial& p) {
  const PowerPolynomial g = polynomial_gcd(p, derivative(p));
  return g.size() <= 1 ? p : divide(p, g).first;
}

std::vector<PowerPolynomial> sturm_sequence(const PowerPolynomial& p) {
  std::vector<PowerPolynomial> s{p, derivative(p)};
  while (!s.back().empty()) {
    PowerPolynomial r = divide(s[s.size() - 2], s.back()).second;
    for (Rational& c : r) c = -c;
    s.push_back(std::move(r));
  }
  s.pop_back();
  return s;
}

int sign_variations(const std::vector<PowerPolynomial>& s, const Rational& t) {
  int count = 0, last = 0;
  for (const PowerPolynomial& q : s) {
    const int v = sign_of(evaluate_power(q, t));
    if (v == 0) continue;
    if (last != 0 && v != last) ++count;
    last = v;
  }
  return count;
}

}  // namespace

int count_roots(const PowerPolynomial& p_in, const Rational& lo, const Rational& hi) {
  PowerPolynomial p = p_in;
  trim(p);
  if (p.empty()) throw std::invalid_argument("count_roots: zero polynomial");
  const auto s = sturm_sequence(squarefree(p));
  return sign_variations(s, lo) - sign_variations(s, hi);
}

std::optional<RootBracket> first_root(const PowerPolynomial& p_in, const Rational& lo_in, const Rational& hi_in,
                                      const Rational& width) {
  PowerPolynomial p = p_in;
  trim(p);
  if (p.empty()) throw std::invalid_argument("first_root: zero polynomial");
  if (sign_of(evaluate_power(p, lo_in)) == 0) return RootBracket{lo_in, lo_in};
  const PowerPolynomial q = squarefree(p);
  const auto s = sturm_sequence(q);
  Rational lo = lo_in, hi = hi_in;
  int v_lo = sign_variations(s, lo);
  if (v_lo - sign_variations(s, hi) == 0) return std::nullopt;
  // Invariant: p(lo) != 0 and the smallest root in (lo, hi] is the one sought.
  while (hi - lo > width) {
    if (q.size() == 2) break;
    const Rational mid = (lo + hi) / 2;
    if (sign_of(evaluate_power(q, mid)) == 0) {
      if (v_lo - sign_variations(s, mid) == 1) return RootBracket{mid, mid};
      hi = mid;
    } else if (v_lo - sign_variations(s, mid) > 0) {
      hi = mid;
    } else {
      lo = mid;
      v_lo = sign_variations(s, lo);
    }
  }
  if (q.size() == 2) {  // a single linear factor: the root is rational
    const Rational r = -q[0] / q[1];
    return RootBracket{r, r};
  }
  if (sign_of(evaluate_power(q, hi)) == 0 && v_lo - sign_variations(s, hi) == 1) return RootBracket{hi, hi};
  const Rational guess = simplest_rational_between(lo, hi);
  if (sign_of(evaluate_power(q, guess)) == 0 && v_lo - sign_variations(s, guess) == 1)
    return RootBracket{guess, guess};
  return RootBracket{lo, hi};
}

}  // namespace certmesh

namespace certmesh {

namespace {

void isolate_in(const PowerPolynomial& q, const std::vector<PowerPolynomial>& s, const Rational& lo,
                const Rational& hi, std::vector<RootBracket>& out) {
  const int n = sign_variations(s, lo) - sign_variations(s, hi);  // roots in (lo, hi]
  if (n == 0) return;
  if (n == 1) {
    if (sign_of(evaluate_power(q, hi)) == 0) out.push_back({hi, hi});
    else out.push_back({lo, hi});
    return;
  }
  const Rational mid = (lo + hi) / 2;
  isolate_in(q, s, lo, mid, out);
  isolate_in(q, s, mid, hi, out);
}

}  // namespace

namespace {

Integer floor_of(const Rational& r) {
  const Integer n = numerator_of(r), d = denominator_of(r);
  Integer q = n / d;  // truncates toward zero
  if (sign_of(n) < 0 && q * d != n) q -= 1;
  return q;
}

}  // namespace

Rational simplest_rational_between(const Rational& lo, const Rational& hi) {
  if (hi < lo) throw std::invalid_argument("simplest_rational_between: empty interval");
  if (sign_of(lo) <= 0 && sign_of(hi) >= 0) return Rational(0);
  if (sign_of(hi) < 0) return -simplest_rational_between(-hi, -lo);
  const Integer f = floor_of(lo);
  if (Rational(f) == lo) return lo;
  if (Rational(f + 1) <= hi) return Rational(f + 1);
  // lo, hi in (f, f + 1): f + 1 / x with x simplest in [1 / (hi - f), 1 / (lo - f)].
  return Rational(f) + Rational(1) / simplest_rational_between(Rational(1) / (hi - Rational(f)),
                                                               Rational(1) / (lo - Rational(f)));
}

std::vector<RootBracket> isolate_roots(const PowerPolynomial& p_in, const Rational& lo, const Rational& hi) {
  PowerPolynomial p = p_in;
  trim(p);
  if (p.empty()) throw std::invalid_argument("isolate_roots: zero polynomial");
  const PowerPolynomial q = squarefree(p);
  std::vector<RootBracket> out;
  if (sign_of(evaluate_power(q, lo)) == 0) out.push_back({lo, lo});
  if (lo < hi) isolate_in(q, sturm_sequence(q), lo, hi, out);
  return out;
}

RootBracket refine_root(const PowerPolynomial& p, RootBracket b, const Rational& width) {
  if (b.lo == b.hi) return b;
  // The root r is simple for the squarefree part q, alone in (lo, hi) and q(hi) != 0
  // (q(lo) may vanish: a neighbouring exact root): q has the sign of q(hi) on (r, hi].
  const PowerPolynomial q = squarefree(p);
  const int s_hi = sign_of(evaluate_power(q, b.hi));
  while (b.hi - b.lo > width) {
    const Rational mid = (b.lo + b.hi) / 2;
    const int s_mid = sign_of(evaluate_power(q, mid));
    if (s_mid == 0) return {mid, mid};
    if (s_mid == s_hi) b.hi = mid; else b.lo = mid;
  }
  const Rational guess = simplest_rational_between(b.lo, b.hi);
  if (sign_of(evaluate_power(q, guess)) == 0) return {guess, guess};
  return b;
}

int sign_at_root(const PowerPolynomial& p, const RootBracket& bracket, const PowerPolynomial& h_in) {
  PowerPolynomial h = h_in;
  trim(h);
  if (h.empty()) return 0;
  if (bracket.lo == bracket.hi) return sign_of(evaluate_power(h, bracket.lo));
  // Common roots of p and h inside the bracket can only be the isolated root itself.
  const PowerPolynomial g = polynomial_gcd(p, h);
  if (g.size() > 1 && count_roots(g, bracket.lo, bracket.hi) > 0) return 0;
  // h(r) != 0 now: shrink the bracket until h has no root in (lo, hi], where r lies.
  RootBracket b = bracket;
  while (count_roots(h, b.lo, b.hi) != 0) {
    b = refine_root(p, b, (b.hi - b.lo) / 2);
    if (b.lo == b.hi) break;
  }
  return sign_of(evaluate_power(h, b.hi));
}

}  // namespace certmesh
