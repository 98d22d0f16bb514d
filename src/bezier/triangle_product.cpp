// bezier/triangle_product.hpp: multinomials and the cached product tables.
#include "certmesh/bezier/triangle_product.hpp"

#include "certmesh/bezier/bernstein.hpp"

#include <boost/multiprecision/integer.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>

namespace certmesh {

Integer triangle_multinomial(int d, int i, int j) {
  if (i < 0 || j < 0 || i + j > d) return Integer(0);
  return binomial(d, i) * binomial(d - i, j);
}

namespace {

// C(d; g) by storage index g.
std::vector<Integer> multinomials_in_storage_order(int d) {
  std::vector<Integer> out;
  out.reserve(triangle_net_size(d));
  for (int i = d; i >= 0; --i)
    for (int j = d - i; j >= 0; --j) out.push_back(triangle_multinomial(d, i, j));
  return out;
}

std::unique_ptr<ProductTable> build_table(int m1, int m2) {
  auto t = std::make_unique<ProductTable>();
  t->m1 = m1;
  t->m2 = m2;
  const int d = m1 + m2;
  t->result_multinomial = multinomials_in_storage_order(d);
  t->common_multiple = 1;
  for (const Integer& c : t->result_multinomial) t->common_multiple = boost::multiprecision::lcm(t->common_multiple, c);
  const auto bits = [](const Integer& z) { return z.is_zero() ? std::size_t{0} : boost::multiprecision::msb(z) + 1; };
  const auto small = [&](const Integer& z) { return bits(z) <= 62 ? z.convert_to<long>() : 0L; };
  for (const Integer& c : t->result_multinomial) {
    t->cofactor.push_back(t->common_multiple / c);
    t->small_cofactor.push_back(small(t->cofactor.back()));
    t->cofactor_bits = std::max(t->cofactor_bits, bits(t->cofactor.back()));
  }
  const std::vector<Integer> first = multinomials_in_storage_order(m1), second = multinomials_in_storage_order(m2);
  for (int gi = d; gi >= 0; --gi)
    for (int gj = d - gi; gj >= 0; --gj)
      for (int ri = std::max(0, gi - m2); ri <= std::min(gi, m1); ++ri)
        for (int rj = std::max(0, gj - m2); rj <= std::min(gj, m1 - ri); ++rj) {
          const int si = gi - ri, sj = gj - rj;
          if (si + sj > m2) continue;
          const std::size_t r = triangle_net_index(m1, ri, rj), s = triangle_net_index(m2, si, sj);
          t->terms.push_back({static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(s),
                              static_cast<std::uint32_t>(triangle_net_index(d, gi, gj)), first[r] * second[s], 0L});
          t->terms.back().small_weight = small(t->terms.back().weight);
          t->weight_bits = std::max(t->weight_bits, bits(t->terms.back().weight));
        }
  if (m1 == m2)
    for (const ProductTerm& term : t->terms) {
      if (term.r < term.s) t->upper.push_back({term.r, term.s, term.g});
      if (term.r == term.s) t->diagonal.push_back({term.r, term.s, term.g});
    }
  return t;
}

}  // namespace

const ProductTable& product_table(int m1, int m2) {
  if (m1 < 0 || m2 < 0)
    throw InputError("product_table: degrees " + std::to_string(m1) + ", " + std::to_string(m2) + " must be >= 0");
  static std::mutex mutex;
  static std::map<std::pair<int, int>, std::unique_ptr<ProductTable>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{m1, m2}];
  if (!slot) slot = build_table(m1, m2);
  return *slot;
}

}  // namespace certmesh
