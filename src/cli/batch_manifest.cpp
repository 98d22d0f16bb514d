// Implementation of src/cli/batch_manifest.hpp.
#include "batch_manifest.hpp"

#include "certmesh/exact/error.hpp"
#include "certmesh/io/read_file.hpp"
#include "certmesh/io/sha256.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace certmesh::cli {

std::string batch_work_folder(const std::string& out_dir) { return (fs::path(out_dir) / ".certmesh-batch").string(); }

namespace {

// A file can be created (and removed again) in `dir`; the name is the process's own, for
// shards of one manifest that start together into one folder (bench/datasets/run_parallel.sh).
void check_writable(const fs::path& dir, const std::string& out_dir) {
  const fs::path probe = dir / (".certmesh-batch-probe-" + std::to_string(getpid()));
  {
    std::ofstream f(probe);
    if (!f) throw InputError("-o " + out_dir + ": the folder is not writable (" + std::strerror(errno) + ")", item_site("-o"));
  }
  std::error_code ec;
  fs::remove(probe, ec);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

struct Listed {
  std::string listed, path;
  std::size_t line;
};

std::vector<Listed> list_folder(const std::string& dir) {
  std::vector<Listed> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if ((ext == ".json" || ext == ".svg" || ext == ".SVG") && !e.is_directory())
      out.push_back({e.path().filename().string(), e.path().string(), 0});
  }
  if (ec) throw InputError("manifest " + dir + ": cannot list the folder: " + ec.message(), file_site(dir));
  std::sort(out.begin(), out.end(), [](const Listed& a, const Listed& b) { return a.listed < b.listed; });
  return out;
}

std::vector<Listed> list_file(const std::string& path) {
  std::istringstream text(io::read_file_bytes(path));
  const fs::path base = fs::path(path).parent_path();
  std::vector<Listed> out;
  std::string raw;
  for (std::size_t line = 1; std::getline(text, raw); ++line) {
    const std::string entry = trim(raw);
    if (entry.empty() || entry[0] == '#') continue;
    const fs::path p(entry);
    out.push_back({entry, (p.is_absolute() ? p : base / p).lexically_normal().string(), line});
  }
  return out;
}

}  // namespace

void prepare_output_folder(const std::string& out_dir) {
  std::error_code ec;
  fs::create_directories(fs::path(batch_work_folder(out_dir)), ec);
  if (ec || !fs::is_directory(out_dir))
    throw InputError("-o " + out_dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : std::string()),
                     item_site("-o"));
  check_writable(out_dir, out_dir);
  check_writable(batch_work_folder(out_dir), out_dir);
}

Manifest read_manifest(const std::string& path, const std::string& out_dir) {
  Manifest m;
  m.source = path;
  std::error_code ec;
  const bool folder = fs::is_directory(path, ec);
  if (!folder && !fs::exists(path, ec)) throw InputError("manifest " + path + ": no such file or folder", file_site(path));
  const std::vector<Listed> listed = folder ? list_folder(path) : list_file(path);
  std::vector<std::string> problems;
  std::map<std::string, std::size_t> by_name;  // output name -> first input index
  std::size_t first_bad_line = 0;
  for (const Listed& l : listed) {
    const std::size_t problems_before = problems.size();
    const std::string where = path + ":" + (l.line ? std::to_string(l.line) + ": " : l.listed + ": ");
    BatchInput in;
    in.index = m.inputs.size() + 1;
    in.listed = l.listed;
    in.path = l.path;
    in.line = l.line;
    in.name = fs::path(l.path).stem().string();
    const fs::path out = fs::path(out_dir) / (in.name + ".json");
    if (fs::is_directory(l.path, ec)) {
      problems.push_back(where + "'" + l.listed + "' is a folder, not an input file");
    } else if (!fs::exists(l.path, ec)) {
      problems.push_back(where + "no such file: " + l.path);
    } else {
      try {
        in.sha256 = io::sha256_file_hex(l.path);
      } catch (const InputError& e) {
        problems.push_back(where + "cannot read " + l.path + ": " + e.what());
      }
      if (fs::exists(out, ec) && fs::equivalent(out, l.path, ec))
        problems.push_back(where + "its output " + out.string() + " would overwrite the input itself");
    }
    if (in.name.rfind("summary", 0) == 0)
      problems.push_back(where + "output name '" + in.name + "' is reserved for the summaries; rename the input");
    if (auto [it, fresh] = by_name.emplace(in.name, m.inputs.size()); !fresh) {
      const BatchInput& first = m.inputs[it->second];
      problems.push_back(where + "output name '" + in.name + "' already comes from " +
                         (first.line ? "line " + std::to_string(first.line) : first.listed) + " (" + first.listed + ")");
    }
    if (problems.size() > problems_before && first_bad_line == 0) first_bad_line = l.line;
    m.inputs.push_back(std::move(in));
  }
  if (m.inputs.empty() && problems.empty()) problems.push_back(path + ": no inputs listed");
  if (!problems.empty()) {
    std::string msg = "bad manifest (nothing was meshed):";
    for (const auto& p : problems) msg += "\n  " + p;
    throw InputError(msg, file_site(path, first_bad_line));
  }
  return m;
}

}  // namespace certmesh::cli
