// quality/certified_tests.hpp.
#include "certmesh/quality/certified_tests.hpp"

#include "certmesh/quality/jacobian_subnet.hpp"

#include <optional>
#include <vector>

namespace certmesh {

namespace {

enum class Verdict { Holds, Fails, Split };

struct Judgement {
  Verdict verdict;
  int corner = 0;  // Fails: the corner of the sub-net where the exact value violates
};

Bary corner_point(const JacobianSubnet& s, int corner) {
  return subnet_corners(s.path)[static_cast<std::size_t>(corner)];
}

// Depth-first test of a property that holds iff it holds on every sub-net.
template <class Judge>
CertifiedAnswer local_test(const IntegerJacobianNets& nets, bool with_q, const SubdivisionLimits& limits, Judge judge) {
  CertifiedAnswer out;
  std::vector<JacobianSubnet> stack;
  stack.push_back(root_subnet(nets, with_q));
  bool undecided = false;
  while (!stack.empty()) {
    JacobianSubnet s = std::move(stack.back());
    stack.pop_back();
    if (s.level > out.depth) out.depth = s.level;
    const Judgement j = judge(s);
    if (j.verdict == Verdict::Holds) continue;
    if (j.verdict == Verdict::Fails) {
      out.answer = Certainty::Fails;
      out.witness = corner_point(s, j.corner);
      return out;
    }
    if (s.level >= limits.max_depth || out.subnets + 4 > limits.max_subnets) {
      undecided = true;
      continue;
    }
    for (JacobianSubnet& c : split_subnet(s)) stack.push_back(std::move(c));
    out.subnets += 4;
  }
  out.answer = undecided ? Certainty::Undecided : Certainty::Holds;
  return out;
}

void require_q(const IntegerJacobianNets& nets, const char* what) {
  if (nets.q.net.size() != nets.det.net.size())
    throw InputError(std::string(what) + ": the Jacobian nets carry no Q polynomial");
}

}  // namespace

CertifiedAnswer validity(const IntegerJacobianNets& nets, const SubdivisionLimits& limits) {
  return local_test(nets, false, limits, [](const JacobianSubnet& s) {
    bool all_positive = true;
    for (const Integer& c : s.det.net)
      if (c.sign() <= 0) { all_positive = false; break; }
    if (all_positive) return Judgement{Verdict::Holds};
    for (int l = 0; l < 3; ++l)
      if (s.det.net[triangle_corner_index(s.det.degree, l)].sign() <= 0) return Judgement{Verdict::Fails, l};
    return Judgement{Verdict::Split};
  });
}

CertifiedAnswer validity(const BezierTriangle& map, const SubdivisionLimits& limits) {
  return validity(integer_jacobian_nets(map, false), limits);
}

CertifiedAnswer mips_at_most(const IntegerJacobianNets& nets, const Rational& mu, const SubdivisionLimits& limits) {
  require_q(nets, "mips_at_most");
  if (mu.sign() <= 0) {  // MIPS >= 2 > mu wherever it is defined, and undefined elsewhere
    CertifiedAnswer out;
    out.answer = Certainty::Fails;
    out.witness = bary_corner(0);
    return out;
  }
  // 4 Q^2 <= 3 mu^2 det^2 with mu = a / b:  (4 b^2) Q^2 <= (3 a^2) det^2.
  const Integer lhs_factor = 4 * denominator_of(mu) * denominator_of(mu);
  const Integer rhs_factor = 3 * numerator_of(mu) * numerator_of(mu);
  return quotient_at_most(nets, [&](const Integer& q, const Integer& det) {
    return q.sign() <= 0 || lhs_factor * q * q <= rhs_factor * det * det;
  }, limits);
}

CertifiedAnswer quotient_at_most(const IntegerJacobianNets& nets, const QuotientWithin& within,
                                 const SubdivisionLimits& limits) {
  require_q(nets, "quotient_at_most");
  return local_test(nets, true, limits, [&](const JacobianSubnet& s) {
    bool holds = true;
    for (std::size_t g = 0; g < s.det.net.size() && holds; ++g)
      holds = s.det.net[g].sign() > 0 && within(s.q.net[g], s.det.net[g]);
    if (holds) return Judgement{Verdict::Holds};
    for (int l = 0; l < 3; ++l) {
      const std::size_t c = triangle_corner_index(s.det.degree, l);
      if (s.det.net[c].sign() <= 0 || !within(s.q.net[c], s.det.net[c])) return Judgement{Verdict::Fails, l};
    }
    return Judgement{Verdict::Split};
  });
}

CertifiedAnswer mips_at_most(const BezierTriangle& map, const Rational& mu, const SubdivisionLimits& limits) {
  return mips_at_most(integer_jacobian_nets(map), mu, limits);
}

namespace {

struct ExactValue {
  Rational value;
  std::vector<std::uint8_t> path;
  int corner = 0;
};

// Bounds of a measure F over one sub-net; bounded = false when the sub-net gives none.
struct SpreadBounds {
  bool bounded = false;
  Rational lo, hi;
};

struct SpreadLeaf {
  JacobianSubnet net;
  SpreadBounds b;
};

// min F >= rho max F over the domain, by splitting only the sub-nets that keep the bounds
// apart (a too small minimum, a too large maximum, or no bounds). `bounds(s)` gives a
// sub-net's SpreadBounds, `corner(s, l)` the exact value of F at its corner l (nullopt: F is
// not defined there; the answer is then Undecided).
template <class Bounds, class Corner>
CertifiedAnswer spread_at_least(JacobianSubnet root, const Rational& rho, const SubdivisionLimits& limits,
                                const Bounds& bounds, const Corner& corner) {
  CertifiedAnswer out;
  if (rho.sign() <= 0) {  // the spread is never negative
    out.answer = Certainty::Holds;
    return out;
  }
  std::optional<ExactValue> smallest, largest;
  bool undefined = false;
  const auto make_leaf = [&](JacobianSubnet s) {
    for (int l = 0; l < 3; ++l) {
      std::optional<Rational> v = corner(s, l);
      if (!v) {
        undefined = true;
        continue;
      }
      if (!smallest || *v < smallest->value) smallest = ExactValue{*v, s.path, l};
      if (!largest || *v > largest->value) largest = ExactValue{std::move(*v), s.path, l};
    }
    SpreadBounds b = bounds(s);
    return SpreadLeaf{std::move(s), std::move(b)};
  };
  std::vector<SpreadLeaf> leaves;
  leaves.push_back(make_leaf(std::move(root)));
  for (;;) {
    bool all_bounded = true;
    std::optional<Rational> lower, upper;
    for (const SpreadLeaf& f : leaves) {
      if (f.net.level > out.depth) out.depth = f.net.level;
      if (!f.b.bounded) {
        all_bounded = false;
        continue;
      }
      if (!lower || f.b.lo < *lower) lower = f.b.lo;
      if (!upper || f.b.hi > *upper) upper = f.b.hi;
    }
    if (all_bounded && lower->sign() > 0 && *lower >= rho * *upper) {
      out.answer = Certainty::Holds;
      return out;
    }
    if (smallest && (smallest->value.sign() <= 0 || smallest->value < rho * largest->value)) {
      out.answer = Certainty::Fails;
      out.witness = subnet_corners(smallest->path)[static_cast<std::size_t>(smallest->corner)];
      out.witness_other = subnet_corners(largest->path)[static_cast<std::size_t>(largest->corner)];
      return out;
    }
    if (undefined) return out;
    std::vector<SpreadLeaf> next;
    bool split_any = false;
    for (SpreadLeaf& f : leaves) {
      // lower, upper: over the bounded sub-nets (set whenever f is bounded)
      const bool culprit = !f.b.bounded || f.b.lo < rho * *upper || rho * f.b.hi > *lower;
      if (!culprit || f.net.level >= limits.max_depth || out.subnets + 4 > limits.max_subnets) {
        next.push_back(std::move(f));
        continue;
      }
      for (JacobianSubnet& c : split_subnet(f.net)) next.push_back(make_leaf(std::move(c)));
      out.subnets += 4;
      split_any = true;
    }
    if (!split_any) return out;  // Undecided
    leaves = std::move(next);
  }
}

}  // namespace

CertifiedAnswer scaled_jacobian_at_least(const IntegerJacobianNets& nets, const Rational& rho,
                                         const SubdivisionLimits& limits) {
  // Fast path, the common case: every coefficient positive and min >= rho max at level 0.
  {
    const auto [lo, hi] = min_max_index(nets.det.net);
    const Integer& mn = nets.det.net[lo];
    if (mn.sign() > 0 && denominator_of(rho) * mn >= numerator_of(rho) * nets.det.net[hi]) {
      CertifiedAnswer out;
      out.answer = Certainty::Holds;
      return out;
    }
  }
  return spread_at_least(
      root_subnet(nets, false), rho, limits,
      [&](const JacobianSubnet& s) {
        const auto [lo, hi] = min_max_index(s.det.net);
        return SpreadBounds{true, subnet_value(s.det.net[lo], nets, s.level), subnet_value(s.det.net[hi], nets, s.level)};
      },
      [&](const JacobianSubnet& s, int l) -> std::optional<Rational> {
        return subnet_value(s.det.net[triangle_corner_index(s.det.degree, l)], nets, s.level);
      });
}

CertifiedAnswer quotient_spread_at_least(const IntegerJacobianNets& nets, const Rational& rho,
                                         const SubdivisionLimits& limits) {
  require_q(nets, "quotient_spread_at_least");
  return spread_at_least(
      root_subnet(nets, true), rho, limits,
      [](const JacobianSubnet& s) {
        // q_g / det_g compared as q_g det_h against q_h det_g (every det_g > 0)
        std::size_t lo = 0, hi = 0;
        for (std::size_t g = 0; g < s.det.net.size(); ++g) {
          if (s.det.net[g].sign() <= 0) return SpreadBounds{};
          if (s.q.net[g] * s.det.net[lo] < s.q.net[lo] * s.det.net[g]) lo = g;
          if (s.q.net[g] * s.det.net[hi] > s.q.net[hi] * s.det.net[g]) hi = g;
        }
        return SpreadBounds{true, Rational(s.q.net[lo], s.det.net[lo]), Rational(s.q.net[hi], s.det.net[hi])};
      },
      [](const JacobianSubnet& s, int l) -> std::optional<Rational> {
        const std::size_t c = triangle_corner_index(s.det.degree, l);
        if (s.det.net[c].sign() <= 0) return std::nullopt;
        return Rational(s.q.net[c], s.det.net[c]);  // the sub-net's common scale cancels
      });
}

CertifiedAnswer scaled_jacobian_at_least(const BezierTriangle& map, const Rational& rho,
                                         const SubdivisionLimits& limits) {
  return scaled_jacobian_at_least(integer_jacobian_nets(map, false), rho, limits);
}

}  // namespace certmesh
