// Exact orientation on rational points (geom/predicates.hpp).
#include "certmesh/geom/predicates.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/fixed_int.hpp"
#include "certmesh/geom/integer_predicates.hpp"

#include <array>

namespace certmesh {

int orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const std::array<const Rational*, 6> coords{&a.x, &a.y, &b.x, &b.y, &c.x, &c.y};
  std::array<FixedInt<2>, 6> v;
  if (int bits = 0; align_to_fixed(coords, fixed_tier_max_bits<2>, v, bits)) {
    if (bits <= fixed_tier_max_bits<1>) {
      std::array<FixedInt<1>, 6> w;
      for (std::size_t i = 0; i < 6; ++i) w[i] = resized<1>(v[i]);
      return orient2d_fixed(w[0], w[1], w[2], w[3], w[4], w[5]);
    }
    return orient2d_fixed(v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  const CommonDenominator cd = common_denominator_of({coords.begin(), coords.end()});
  return orient2d_integer({cd.num[0], cd.num[2], cd.num[4]}, {cd.num[1], cd.num[3], cd.num[5]});
}

}  // namespace certmesh
