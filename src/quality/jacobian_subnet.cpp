// quality/jacobian_subnet.hpp.
#include "certmesh/quality/jacobian_subnet.hpp"

namespace certmesh {

JacobianSubnet root_subnet(const IntegerJacobianNets& nets, bool with_q) {
  JacobianSubnet s;
  s.det = nets.det;
  if (with_q) s.q = nets.q;
  return s;
}

std::array<JacobianSubnet, 4> split_subnet(const JacobianSubnet& s) {
  std::array<BernsteinTriangle<Integer>, 4> det = midpoint_split_scaled(s.det);
  std::array<BernsteinTriangle<Integer>, 4> q;
  if (!s.q.net.empty()) q = midpoint_split_scaled(s.q);
  std::array<JacobianSubnet, 4> out;
  for (std::size_t c = 0; c < 4; ++c) {
    out[c].det = std::move(det[c]);
    out[c].q = std::move(q[c]);
    out[c].level = s.level + 1;
    out[c].path = s.path;
    out[c].path.push_back(static_cast<std::uint8_t>(c));
  }
  return out;
}

Rational subnet_value(const Integer& entry, const IntegerJacobianNets& nets, int level) {
  const unsigned shift = static_cast<unsigned>(nets.det.degree * level);
  return Rational(entry) / (nets.scale * Rational(Integer(1) << shift));
}

std::array<Bary, 3> subnet_corners(const std::vector<std::uint8_t>& path) {
  std::array<Bary, 3> c{bary_corner(0), bary_corner(1), bary_corner(2)};
  for (std::uint8_t child : path) c = midpoint_child_corners(c, child);
  return c;
}

std::pair<std::size_t, std::size_t> min_max_index(const std::vector<Integer>& net) {
  std::size_t lo = 0, hi = 0;
  for (std::size_t g = 1; g < net.size(); ++g) {
    if (net[g] < net[lo]) lo = g;
    if (net[g] > net[hi]) hi = g;
  }
  return {lo, hi};
}

}  // namespace certmesh
