// quality/enclosures.hpp.
#include "certmesh/quality/enclosures.hpp"

#include "certmesh/quality/jacobian_subnet.hpp"

#include <queue>

namespace certmesh {

namespace {

bool within_tolerance(const Rational& lower, const Rational& upper, const EnclosureOptions& o) {
  const Rational gap = upper - lower;
  if (gap <= o.absolute_tolerance) return true;
  const Rational scale = abs(lower) > abs(upper) ? abs(lower) : abs(upper);
  return gap <= o.relative_tolerance * scale;
}

bool may_split(int level, std::size_t subnets, const SubdivisionLimits& limits) {
  return level < limits.max_depth && subnets + 4 <= limits.max_subnets;
}

// Enclosure of min over the domain of s * det J (s = +1 or -1).
Enclosure signed_min_enclosure(const IntegerJacobianNets& nets, int s, const EnclosureOptions& options) {
  struct Item {
    Rational key;  // smallest coefficient of s * det on this sub-net
    JacobianSubnet net;
  };
  const auto later = [](const Item& a, const Item& b) { return a.key > b.key; };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> heap(later);
  Enclosure out;
  bool have_exact = false;
  const auto push = [&](JacobianSubnet net) {
    const auto [lo, hi] = min_max_index(net.det.net);
    Rational key = s * subnet_value(net.det.net[s > 0 ? lo : hi], nets, net.level);
    for (int l = 0; l < 3; ++l) {
      const Rational v = s * subnet_value(net.det.net[triangle_corner_index(net.det.degree, l)], nets, net.level);
      if (!have_exact || v < out.upper) out.upper = v;
      have_exact = true;
    }
    if (net.level > out.depth) out.depth = net.level;
    heap.push({std::move(key), std::move(net)});
  };
  push(root_subnet(nets, false));
  for (;;) {
    out.lower = heap.top().key;
    if (within_tolerance(out.lower, out.upper, options)) {
      out.converged = true;
      break;
    }
    if (!may_split(heap.top().net.level, out.subnets, options.limits)) break;
    JacobianSubnet top = heap.top().net;
    heap.pop();
    for (JacobianSubnet& c : split_subnet(top)) push(std::move(c));
    out.subnets += 4;
  }
  return out;
}

}  // namespace

Enclosure min_det_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options) {
  return signed_min_enclosure(nets, 1, options);
}

Enclosure max_det_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options) {
  Enclosure e = signed_min_enclosure(nets, -1, options);
  std::swap(e.lower, e.upper);
  e.lower = -e.lower;
  e.upper = -e.upper;
  return e;
}

Enclosure scaled_jacobian_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options) {
  const Enclosure mn = min_det_enclosure(nets, options);
  Enclosure out;
  out.depth = mn.depth;
  out.subnets = mn.subnets;
  if (mn.upper.sign() <= 0) {  // an exact non-positive det value: not valid, scaled Jacobian 0
    out.lower = out.upper = 0;
    out.converged = true;
    return out;
  }
  const Enclosure mx = max_det_enclosure(nets, options);
  out.lower = mn.lower.sign() > 0 ? mn.lower / mx.upper : Rational(0);
  out.upper = mn.upper / mx.lower;
  out.converged = mn.converged && mx.converged;
  out.depth = std::max(mn.depth, mx.depth);
  out.subnets = mn.subnets + mx.subnets;
  return out;
}

namespace {

// q / det with det > 0, kept as the pair: quotients are compared by cross products and made
// Rational (a gcd of long integers) only where a caller reads one.
struct Ratio {
  Integer q, det;
  bool operator<(const Ratio& o) const { return q * o.det < o.q * det; }
  Rational value() const { return Rational(q, det); }
};

}  // namespace

QuotientEnclosure max_quotient_enclosure(const IntegerJacobianNets& nets, const QuotientTolerance& close_enough,
                                         const SubdivisionLimits& limits) {
  if (nets.q.net.size() != nets.det.net.size())
    throw InputError("max_quotient_enclosure: the Jacobian nets carry no Q polynomial");
  struct Item {
    std::optional<Ratio> bound;  // upper bound of Q / det on the sub-net; nullopt: none
    JacobianSubnet net;
  };
  const auto earlier = [](const Item& a, const Item& b) {  // unbounded first, then largest bound
    if (!a.bound) return false;
    if (!b.bound) return true;
    return *a.bound < *b.bound;
  };
  std::priority_queue<Item, std::vector<Item>, decltype(earlier)> heap(earlier);
  QuotientEnclosure out;
  std::optional<Ratio> lower;  // the largest exact corner value so far
  bool lower_changed = false;  // since out.lower was last set from it
  const auto read_lower = [&] {
    if (lower_changed) out.lower = lower->value();
    lower_changed = false;
  };
  // Returns false when a corner has det <= 0 (the quotient is unbounded there: stop).
  const auto push = [&](JacobianSubnet net) {
    const int d = net.det.degree;
    for (int l = 0; l < 3; ++l) {
      const std::size_t c = triangle_corner_index(d, l);
      if (net.det.net[c].sign() <= 0) return false;
      Ratio v{net.q.net[c], net.det.net[c]};  // the common scale cancels
      if (!lower || *lower < v) {
        lower = std::move(v);
        lower_changed = true;
      }
    }
    std::optional<Ratio> bound;
    bool positive = true;
    std::size_t best = 0;
    for (std::size_t g = 0; g < net.det.net.size() && positive; ++g) {
      positive = net.det.net[g].sign() > 0;
      if (positive && net.q.net[g] * net.det.net[best] > net.q.net[best] * net.det.net[g]) best = g;
    }
    if (positive) {
      if (net.q.net[best].sign() < 0) bound = Ratio{Integer(0), Integer(1)};
      else bound = Ratio{net.q.net[best], net.det.net[best]};
    }
    if (net.level > out.depth) out.depth = net.level;
    heap.push({std::move(bound), std::move(net)});
    return true;
  };
  if (!push(root_subnet(nets, true))) {
    out.valid_corners = false;
    read_lower();
    return out;
  }
  for (;;) {
    const Item& top = heap.top();
    read_lower();
    const std::optional<Rational> upper = top.bound ? std::optional<Rational>(top.bound->value()) : std::nullopt;
    if (upper && close_enough(out.lower, *upper)) {
      out.upper = upper;
      out.converged = true;
      return out;
    }
    if (!may_split(top.net.level, out.subnets, limits)) {
      out.upper = upper;
      return out;
    }
    JacobianSubnet net = top.net;
    heap.pop();
    for (JacobianSubnet& c : split_subnet(net))
      if (!push(std::move(c))) {
        out.valid_corners = false;
        read_lower();
        out.upper.reset();
        return out;
      }
    out.subnets += 4;
  }
}

// MIPS^2 = (4/3) r^2 is increasing in r >= 0 (Q >= 0 at every exact point), so the
// quotient's bounds square to MIPS^2 bounds and the tolerance is judged on the squares.
MipsSquaredEnclosure max_mips_squared_enclosure(const IntegerJacobianNets& nets, const EnclosureOptions& options) {
  if (nets.q.net.size() != nets.det.net.size())
    throw InputError("max_mips_squared_enclosure: the Jacobian nets carry no Q polynomial");
  const Rational four_thirds(4, 3);
  const auto squared = [&](const Rational& r) { return four_thirds * r * r; };
  const QuotientEnclosure e = max_quotient_enclosure(
      nets, [&](const Rational& lower, const Rational& upper) {
        return within_tolerance(squared(lower), squared(upper), options);
      }, options.limits);
  MipsSquaredEnclosure out;
  out.valid_corners = e.valid_corners;
  out.lower = squared(e.lower);
  if (e.upper) out.upper = squared(*e.upper);
  out.converged = e.converged;
  out.depth = e.depth;
  out.subnets = e.subnets;
  return out;
}

}  // namespace certmesh
