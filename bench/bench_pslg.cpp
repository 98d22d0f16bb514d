// bench/bench_pslg.cpp — Chew refinement of the wavy 1000-segment PSLG.
//
//   usage: bench_pslg [IN.poly] [--fractions F1,F2,...]
//     IN.poly     default test/data/pslg/wavy1000.poly (run from the project root)
//     --fractions max-area cases as fractions of the bounding-box area (default 1e-4,1e-5);
//                 the first case has no area bound.
//
// Each case runs in a child process (fork) so that its peak RSS is its own. Prints, per case:
// CPU and wall time of mesh_pslg (CDT + regions + refinement + output collection; CPU time is
// the meaningful one on a shared machine), triangles, Steiner
// points, largest coordinate bit length, peak RSS; and, when `triangle` is on PATH, the
// triangle count and time of `triangle -pq28.6 [-aA]` on the same file (one to one).
// Targets: 28.6° < 0.5 s and <= 1.2x Triangle's triangles; ~465k triangles < 60 s,
// < 2 GiB.
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/gmp_pool.hpp"
#include "certmesh/exact/tan_bounds.hpp"
#include "certmesh/io/triangle_files.hpp"
#include "certmesh/pipeline/pslg_mesher.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using certmesh::Rational;

namespace {

long long now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// User + system CPU time of this process: the machine is shared, wall time is not.
long long cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1000LL +
         (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1000;
}

long peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;  // Linux: kilobytes
}

Rational bbox_area(const certmesh::Pslg& g) {
  Rational x0 = g.vertices[0].p.x, x1 = x0, y0 = g.vertices[0].p.y, y1 = y0;
  for (const auto& v : g.vertices) {
    x0 = std::min(x0, v.p.x), x1 = std::max(x1, v.p.x);
    y0 = std::min(y0, v.p.y), y1 = std::max(y1, v.p.y);
  }
  return (x1 - x0) * (y1 - y0);
}

// `triangle -pq28.6 [-aA]` on a copy of the input: (triangles, ms), or (-1, 0) if missing.
std::pair<long, long long> run_triangle(const std::string& in, const std::optional<Rational>& area) {
  if (std::system("command -v triangle >/dev/null 2>&1") != 0) return {-1, 0};
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "certmesh_bench_pslg";
  std::filesystem::create_directories(dir);
  const std::filesystem::path copy = dir / "in.poly";
  std::filesystem::copy_file(in, copy, std::filesystem::copy_options::overwrite_existing);
  std::string cmd = "triangle -pq28.6 -Q";
  if (area) cmd += " -a" + certmesh::to_decimal(*area, 17);
  cmd += " " + copy.string() + " >/dev/null 2>&1";
  const long long t0 = now_ms();
  const int rc = std::system(cmd.c_str());
  const long long ms = now_ms() - t0;
  long count = -1;
  std::ifstream ele(dir / "in.1.ele");
  if (rc == 0 && ele) ele >> count;
  std::filesystem::remove_all(dir);
  return {count, ms};
}

void run_case(const certmesh::Pslg& g, const std::string& in, const std::optional<Rational>& area,
              const std::string& label) {
  certmesh::pipeline::PslgMeshOptions o;
  o.tan_min_angle = certmesh::tan_degrees_below(Rational(286, 10), 9);
  o.max_area = area;
  const long long t0 = now_ms(), c0 = cpu_ms();
  const auto mesh = certmesh::pipeline::mesh_pslg(g, o);
  const long long ms = now_ms() - t0, cpu = cpu_ms() - c0;
  const auto [tri_count, tri_ms] = run_triangle(in, area);
  std::ostringstream line;
  line << "| " << label << " | " << cpu << " | " << ms << " | " << mesh.triangles.size() << " | "
       << mesh.steiner_points << " | " << mesh.stats.max_coordinate_bits << " | "
       << peak_rss_mib() << " | ";
  if (tri_count >= 0) {
    line << tri_count << " | " << tri_ms << " | ";
    // ratio in thousandths, integer arithmetic
    line << (static_cast<long>(mesh.triangles.size()) * 1000 / tri_count) / 1000 << '.'
         << std::to_string(1000 + (static_cast<long>(mesh.triangles.size()) * 1000 / tri_count) % 1000).substr(1)
         << " |";
  } else {
    line << "n/a | n/a | n/a |";
  }
  std::cout << line.str() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  // As the certmesh command does (exact/gmp_pool.hpp); CERTMESH_BENCH_DEFAULT_ALLOCATOR=1 keeps
  // GMP's own allocator, for before/after comparisons in one build.
  if (std::getenv("CERTMESH_BENCH_DEFAULT_ALLOCATOR") == nullptr) certmesh::install_gmp_pool();
  std::string in = "test/data/pslg/wavy1000.poly";
  std::vector<std::string> fractions{"1e-4", "1e-5"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fractions" && i + 1 < argc) {
      fractions.clear();
      std::stringstream list(argv[++i]);
      for (std::string f; std::getline(list, f, ',');) fractions.push_back(f);
    } else {
      in = a;
    }
  }
  const certmesh::Pslg g = certmesh::io::read_poly_file(in);
  const Rational box = bbox_area(g);
  std::cout << in << ": " << g.vertices.size() << " vertices, " << g.segments.size()
            << " segments, " << g.holes.size() << " holes, bounding box area "
            << certmesh::to_decimal(box, 6) << "; min angle 28.6 deg\n"
            << "| case | certmesh CPU ms | wall ms | triangles | Steiner | max bits | peak RSS MiB | "
               "triangle -pq28.6 triangles | triangle ms | ratio |\n"
            << "|---|---|---|---|---|---|---|---|---|---|" << std::endl;
  std::vector<std::pair<std::string, std::optional<Rational>>> cases{{"28.6°", std::nullopt}};
  for (const std::string& f : fractions) {
    const Rational a = certmesh::parse_rational(f) * box;
    cases.push_back({"28.6°, max area " + f + " box (" + certmesh::to_decimal(a, 4) + ")", a});
  }
  for (const auto& [label, area] : cases) {
    const pid_t pid = fork();
    if (pid == 0) {
      run_case(g, in, area, label);
      std::_Exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::cout << "| " << label << " | failed |\n";
  }
  return 0;
}
