// Flood fill of the CDT into components, their nesting depth, and domain region ids.
#include "certmesh/cdt/regions.hpp"

#include <deque>

namespace certmesh::cdt {

RegionLabels classify_regions(const Triangulation& t, std::span<const Point2> hole_seeds,
                              HoleRule rule) {
  const std::size_t n = t.triangle_capacity();
  std::vector<int> component(n, -1);
  int components = 0;
  std::vector<std::uint32_t> first_triangle;
  t.for_each_triangle([&](TriangleId start) {
    if (component[start.value] >= 0) return;
    const int c = components++;
    first_triangle.push_back(start.value);
    std::vector<TriangleId> stack{start};
    component[start.value] = c;
    while (!stack.empty()) {
      const TriangleId x = stack.back();
      stack.pop_back();
      const auto nb = t.neighbours(x);
      for (int i = 0; i < 3; ++i) {
        if (!nb[i].valid() || t.is_constrained(x, i) || component[nb[i].value] >= 0) continue;
        component[nb[i].value] = c;
        stack.push_back(nb[i]);
      }
    }
  });
  // Depth by breadth-first search over the components, crossing one constrained edge a step.
  std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(components));
  std::vector<int> depth(static_cast<std::size_t>(components), -1);
  std::deque<int> queue;
  t.for_each_triangle([&](TriangleId x) {
    const auto nb = t.neighbours(x);
    for (int i = 0; i < 3; ++i) {
      if (!nb[i].valid()) {
        const int c = component[x.value];
        if (depth[c] < 0) {
          depth[c] = 0;
          queue.push_back(c);
        }
      } else if (t.is_constrained(x, i)) {
        adjacent[component[x.value]].push_back(component[nb[i].value]);
      }
    }
  });
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (int d : adjacent[c])
      if (depth[d] < 0) {
        depth[d] = depth[c] + 1;
        queue.push_back(d);
      }
  }
  std::vector<char> hole(static_cast<std::size_t>(components), 0);
  for (int c = 0; c < components; ++c) {
    if (depth[c] == 0) hole[c] = 1;
    else if (rule == HoleRule::Parity && depth[c] % 2 == 0) hole[c] = 1;
  }
  std::optional<TriangleId> hint;
  for (const Point2& s : hole_seeds) {
    const TriangleId x = t.locate(s, hint);
    hint = x;
    hole[component[x.value]] = 1;
  }
  RegionLabels out;
  out.region_of_triangle.assign(n, -1);
  std::vector<int> id(static_cast<std::size_t>(components), -1);
  for (int c = 0; c < components; ++c)  // components are numbered by smallest triangle id
    if (!hole[c]) id[c] = out.region_count++;
  t.for_each_triangle([&](TriangleId x) { out.region_of_triangle[x.value] = id[component[x.value]]; });
  return out;
}

void apply_region_tags(Triangulation& t, const RegionLabels& labels) {
  for (std::uint32_t i = 0; i < t.triangle_capacity(); ++i) {
    const TriangleId x{i};
    if (t.is_triangle_live(x)) t.set_region_tag(x, labels.region_of_triangle[i]);
  }
}

}  // namespace certmesh::cdt
