// src/cli/cmd_stats.cpp — `certmesh stats`: quality histograms of a mesh, like
// the paper's Figs. 16-17 (scaled Jacobian and MIPS, by element kind).
//
//   certmesh stats MESH [-o hist.svg] [--depth D]
//
// Every element's certified bounds (verify/element_check.hpp) are counted: the scaled-Jacobian
// lower bound in 20 bins over [0, 1] (elements not certified valid count as 0), the MIPS
// upper bound in bins from 2 (width chosen so that at most 24 bins are used), elements
// without a finite MIPS bound in a last bin "unbounded"; the smallest corner angle (exact,
// bezier/corner_angles.hpp) in 5-degree bins by its certified lower bound. Series: corner / curve / free
// when the file has tags (our JSON), else one series "all". The table goes to stdout; -o
// writes the log-scale histogram picture (io/svg_picture.hpp).
#include "args.hpp"
#include "command.hpp"
#include "guarded.hpp"
#include "output_paths.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/angle_degrees.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/mesh_reader.hpp"
#include "certmesh/io/svg_picture.hpp"
#include "certmesh/verify/element_check.hpp"

#include <iomanip>
#include <iostream>

namespace certmesh::cli {
namespace {

const char* kUsage =
    "usage: certmesh stats MESH [-o hist.svg] [--depth D]\n"
    "Histograms of the certified scaled Jacobian (lower bounds), max MIPS (upper bounds) and\n"
    "smallest corner angle (exact, binned by certified degrees rounded down)\n"
    "per element, split by tag; a table on stdout, the log-scale picture with -o.\n"
    "Exit: 0 done, 2 bad input.\n";

struct Binning {
  Rational start, width;
  std::size_t bins;
  bool overflow_bin;  // a last bin for unbounded values
  std::size_t bin_of(const Rational& v) const {
    if (v <= start) return 0;
    const Integer k = floor_to_integer((v - start) / width);
    return std::min<std::size_t>(bins - 1, k.convert_to<std::size_t>());
  }
  std::vector<std::string> labels() const {
    std::vector<std::string> l;
    for (std::size_t b = 0; b < bins; ++b) l.push_back(to_decimal(start + width * static_cast<long>(b), 4));
    if (overflow_bin) l.push_back("unbounded");
    return l;
  }
};

Binning mips_binning(const Rational& max_value) {
  const Rational span = std::max(max_value - 2, Rational(1, 10));
  static const Rational steps[] = {Rational(1, 20), Rational(1, 10), Rational(1, 5), Rational(1, 4), Rational(1, 2),
                                   Rational(1), Rational(2), Rational(5), Rational(10), Rational(20), Rational(50),
                                   Rational(100), Rational(1000), Rational(10000)};
  Rational w = steps[sizeof(steps) / sizeof(steps[0]) - 1];
  for (const auto& s : steps)
    if (span / s <= 24) {
      w = s;
      break;
    }
  if (span / w > 24) w = Rational(ceil_to_integer(span / 24));  // huge bounds: still 24 bins
  Integer n = ceil_to_integer(span / w);
  if (n * w == span) n += 1;  // the maximum itself gets a bin
  return {Rational(2), w, std::max<std::size_t>(1, n.convert_to<std::size_t>()), true};
}

void print_table(std::ostream& o, const io::HistogramPanel& p) {
  o << p.title << '\n' << std::setw(12) << "bin from";
  for (const auto& s : p.series) o << std::setw(10) << s;
  o << '\n';
  for (std::size_t b = 0; b < p.bin_labels.size(); ++b) {
    o << std::setw(12) << p.bin_labels[b];
    for (const auto& c : p.counts) o << std::setw(10) << c[b];
    o << '\n';
  }
}

int run(const std::vector<std::string>& argv) {
  return run_guarded("stats", kUsage, [&]() -> int {
    const Args args(argv, {"-o", "--depth"}, {"--help"});
    if (args.flag("--help")) {
      std::cout << kUsage;
      return kOk;
    }
    if (args.positional().size() != 1) throw UsageError("expected one mesh file");
    const std::string path = args.positional()[0];
    if (auto out = args.value("-o")) check_outputs({*out});  // refused before any output
    const io::MeshFile file = io::read_mesh_any(path);
    const Mesh& mesh = file.mesh;
    verify::ElementRequest req;
    if (auto d = args.integer("--depth", 0, 24)) req.depth = static_cast<int>(*d);

    std::vector<std::string> series = file.tags_known ? std::vector<std::string>{"corner", "curve", "free"}
                                                      : std::vector<std::string>{"all"};
    std::vector<std::string> colors = file.tags_known ? std::vector<std::string>{"#e07b39", "#3a7fd0", "#8a8a8a"}
                                                      : std::vector<std::string>{"#3a7fd0"};
    auto series_of = [&](std::size_t t) -> std::size_t {
      if (!file.tags_known) return 0;
      const ElementTag tag = mesh.triangles[t].tag;
      return tag == ElementTag::Corner ? 0 : tag == ElementTag::Curve ? 1 : 2;
    };
    std::vector<verify::ElementCheck> reports;
    Rational mips_max(2);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      reports.push_back(verify::check_element(mesh, t, req));
      if (reports.back().cert.mips_upper) mips_max = std::max(mips_max, *reports.back().cert.mips_upper);
    }
    const Binning sj_bins{Rational(0), Rational(1, 20), 20, false};
    const Binning mips_bins = mips_binning(mips_max);
    io::HistogramPanel sj{"scaled Jacobian (certified lower bound per element)", sj_bins.labels(), series, colors,
                          std::vector<std::vector<std::size_t>>(series.size(), std::vector<std::size_t>(sj_bins.bins))};
    io::HistogramPanel mips{"max MIPS (certified upper bound per element, 2 = equilateral)", mips_bins.labels(), series,
                            colors,
                            std::vector<std::vector<std::size_t>>(series.size(), std::vector<std::size_t>(mips_bins.bins + 1))};
    // Smallest corner angle, exact cot (verify/element_check.hpp), in 5-degree bins by its
    // certified lower bound; a last bin for elements without an interior angle at a corner.
    const CertifiedDegreeBins angle_bins(5);
    std::vector<std::string> angle_labels;
    for (std::size_t b = 0; b < angle_bins.size(); ++b) angle_labels.push_back(std::to_string(b * 5));
    angle_labels.push_back("none");
    io::HistogramPanel angles{"smallest corner angle (certified lower bound per element, degrees)", angle_labels, series,
                              colors,
                              std::vector<std::vector<std::size_t>>(series.size(), std::vector<std::size_t>(angle_labels.size()))};
    for (std::size_t t = 0; t < reports.size(); ++t) {
      const verify::ElementCheck& r = reports[t];
      const std::size_t s = series_of(t);
      ++angles.counts[s][r.angle_cot ? angle_bins.bin(*r.angle_cot) : angle_bins.size()];
      ++sj.counts[s][sj_bins.bin_of(r.valid == Certainty::Holds ? r.cert.sj_lower.value_or(Rational(0)) : Rational(0))];
      if (r.cert.mips_upper && r.valid == Certainty::Holds) ++mips.counts[s][mips_bins.bin_of(*r.cert.mips_upper)];
      else ++mips.counts[s][mips_bins.bins];
    }
    std::cout << "certmesh stats " << path << " (" << to_string(file.format) << "): " << mesh.triangles.size()
              << " elements of order " << mesh.order << "\n";
    print_table(std::cout, sj);
    print_table(std::cout, mips);
    print_table(std::cout, angles);
    if (auto out = args.value("-o"))
      io::write_file_atomically(*out, [&](std::ostream& o) {
        io::write_histogram_picture(o, {sj, mips, angles}, "certmesh stats " + path + ": " + std::to_string(mesh.triangles.size()) +
                                                       " elements of order " + std::to_string(mesh.order));
      });
    return kOk;
  });
}

const Registration reg{"stats", "log-scale histograms of certified element quality by tag", &run};

}  // namespace
}  // namespace certmesh::cli
