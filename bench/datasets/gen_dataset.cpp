// bench/datasets/gen_dataset.cpp — writes a seeded random dataset of curve JSON inputs like
// the paper's datasets A-D (Sec. 6; datasets.hpp says what each kind holds).
//
//   gen_dataset KIND COUNT DIR [--curves N|LO-HI] [--seed S] [--digits17|--fractions]
//
// KIND is A, B, C or D; COUNT instances DIR/KIND_0001.json ... with about N curves each
// (default 10; LO-HI draws each instance's size; 3 to 1000 curves per instance). Coordinates
// are short decimals (multiples of 10^-3) by default, 17 significant digits with --digits17
// (like binary64 values printed in full), "p/q" strings of io::write_curve_json with
// --fractions. Also writes DIR/manifest.txt (the file names, for `certmesh batch`) and
// DIR/notes.txt (one line per instance: curves, redraws, and for D whether the default
// nesting rule refuses it). Instance i depends only on (KIND, i, its size, S, the format).
// Every written file is read back and must give the same exact curves.
#include "datasets.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/curve_json.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace certmesh;
using namespace certmesh::datasets;

namespace {

const char* kUsage =
    "usage: gen_dataset A|B|C|D COUNT DIR [--curves N|LO-HI] [--seed S] [--digits17|--fractions]\n";

enum class Format { Short, Digits17, Fractions };

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

long long whole(const std::string& s, const char* what) {
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || v < 0) throw std::invalid_argument(std::string("gen_dataset: bad ") + what + ": " + s);
  return v;
}

// The exact decimal of a grid value (at most 40 significant digits: exact for our grids).
std::string number(const Rational& r) { return to_decimal(r, 40); }

std::string curve_json_text(const CurveInput& in, Format f) {
  std::ostringstream o;
  if (f == Format::Fractions) {
    io::write_curve_json(o, in);
    return o.str();
  }
  o << "[";
  for (std::size_t i = 0; i < in.curves.size(); ++i) {
    const BezierCurve& c = in.curves[i].curve;
    o << (i ? ",\n " : "") << "{\"type\": \"BezierCurve\", \"curve_id\": " << in.curves[i].id
      << ", \"degree\": " << c.degree() << ", \"poles\": [";
    for (std::size_t k = 0; k < c.poles.size(); ++k)
      o << (k ? ", " : "") << "[" << number(c.poles[k].x) << ", " << number(c.poles[k].y) << "]";
    o << "]}";
  }
  o << "]\n";
  return o.str();
}

// The 17-digit grid: 10^-(17 - d), d the number of digits of the largest integer part below
// the coordinate bound, so that coordinates of that magnitude have 17 significant digits
// (smaller ones fewer: one grid for all keeps shared points and C1 handles exact).
Grid grid_for(Format f, Kind kind, int curves) {
  if (f != Format::Digits17) return {Rational(1, 1000)};
  const Rational b = coordinate_bound(kind, curves);
  const Integer below = numerator_of(b) / denominator_of(b) - 1;
  const int digits = static_cast<int>(below.str().size());
  Integer den = 1;
  for (int k = 0; k < 17 - digits; ++k) den *= 10;
  return {Rational(1, den)};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> pos;
    int lo = 10, hi = 10;
    std::uint64_t seed = 1;
    Format format = Format::Short;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if ((a == "--curves" || a == "--seed") && i + 1 < argc) {
        const std::string v = argv[++i];
        if (a == "--seed") {
          seed = static_cast<std::uint64_t>(whole(v, "seed"));
        } else if (auto dash = v.find('-'); dash != std::string::npos) {
          lo = static_cast<int>(whole(v.substr(0, dash), "--curves"));
          hi = static_cast<int>(whole(v.substr(dash + 1), "--curves"));
        } else {
          lo = hi = static_cast<int>(whole(v, "--curves"));
        }
      } else if (a == "--digits17") {
        format = Format::Digits17;
      } else if (a == "--fractions") {
        format = Format::Fractions;
      } else if (!a.empty() && a[0] == '-') {
        throw std::invalid_argument("gen_dataset: unknown option " + a);
      } else {
        pos.push_back(a);
      }
    }
    if (pos.size() != 3 || pos[0].size() != 1 || pos[0][0] < 'A' || pos[0][0] > 'D' || lo < 3 || hi > 1000 ||
        lo > hi)
      throw std::invalid_argument(kUsage);
    const Kind kind = static_cast<Kind>(pos[0][0] - 'A');
    const long long count = whole(pos[1], "COUNT");
    const std::string dir = pos[2];
    std::filesystem::create_directories(dir);
    std::ostringstream manifest, notes;
    manifest << "# gen_dataset " << pos[0] << ' ' << count << " --curves " << lo << '-' << hi << " --seed " << seed
             << (format == Format::Digits17 ? " --digits17" : format == Format::Fractions ? " --fractions" : "") << '\n';
    int refused = 0, redraws = 0;
    for (long long i = 1; i <= count; ++i) {
      const std::uint64_t s = splitmix(splitmix(seed) ^ (static_cast<std::uint64_t>(kind) << 56) ^ static_cast<std::uint64_t>(i));
      const int curves = lo + static_cast<int>(splitmix(s) % static_cast<std::uint64_t>(hi - lo + 1));
      std::string name = std::to_string(i);
      name = pos[0] + "_" + std::string(name.size() < 4 ? 4 - name.size() : 0, '0') + name + ".json";
      Instance inst = make_instance(kind, curves, s, grid_for(format, kind, curves));
      inst.input.source_name = name;
      const std::string text = curve_json_text(inst.input, format);
      const CurveInput back = io::parse_curve_json(text, name);
      bool same = back.curves.size() == inst.input.curves.size();
      for (std::size_t k = 0; same && k < back.curves.size(); ++k) same = back.curves[k].curve == inst.input.curves[k].curve;
      if (!same) throw std::logic_error("gen_dataset: " + name + " does not read back to the same curves");
      io::write_file_atomically(dir + "/" + name, [&](std::ostream& o) { o << text; });
      manifest << name << '\n';
      notes << name << " curves " << inst.input.curves.size() << " redraws " << inst.redraws;
      if (!inst.default_rule_refusal.empty()) {
        ++refused;
        std::string first = inst.default_rule_refusal.substr(0, inst.default_rule_refusal.find('\n'));
        notes << " refused-by-default-rule: " << first;
      }
      notes << '\n';
      redraws += inst.redraws;
    }
    io::write_file_atomically(dir + "/manifest.txt", [&](std::ostream& o) { o << manifest.str(); });
    io::write_file_atomically(dir + "/notes.txt", [&](std::ostream& o) { o << notes.str(); });
    std::cout << "gen_dataset: " << count << " instances of kind " << pos[0] << " in " << dir << " (" << redraws
              << " pieces redrawn" << (kind == Kind::D ? ", " + std::to_string(refused) + " refused by the default nesting rule" : std::string())
              << ")\n";
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << (std::string(e.what()) == kUsage ? "" : "\n");
    return 2;
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 4;
  }
}
