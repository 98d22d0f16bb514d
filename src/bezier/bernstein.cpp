// Binomial coefficients for the Bernstein basis: a Pascal triangle grown on demand.
#include "certmesh/bezier/bernstein.hpp"

#include <deque>
#include <mutex>

namespace certmesh {

const Integer& binomial(int n, int k) {
  static const Integer zero(0);
  if (n < 0) throw InputError("binomial: negative degree " + std::to_string(n));
  if (k < 0 || k > n) return zero;
  // A deque never moves its rows, so references handed out stay valid while it grows.
  static std::deque<std::vector<Integer>> rows;
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  while (static_cast<int>(rows.size()) <= n) {
    const std::size_t m = rows.size();
    std::vector<Integer> row(m + 1, Integer(1));
    for (std::size_t i = 1; i < m; ++i) row[i] = rows[m - 1][i - 1] + rows[m - 1][i];
    rows.push_back(std::move(row));
  }
  return rows[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)];
}

}  // namespace certmesh
