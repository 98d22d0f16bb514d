// Implementation of src/cli/batch_merge.hpp.
#include "batch_merge.hpp"

#include "batch_summary.hpp"
#include "command.hpp"

#include "certmesh/exact/error.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

namespace fs = std::filesystem;

namespace certmesh::cli {

namespace {

std::vector<fs::path> summary_files(const std::string& source) {
  std::error_code ec;
  if (!fs::is_directory(source, ec)) {
    if (!fs::exists(source, ec)) throw InputError("--merge: no such file or folder: " + source, file_site(source));
    return {fs::path(source)};
  }
  std::vector<fs::path> shards;
  for (const auto& e : fs::directory_iterator(source, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("summary-shard-", 0) == 0 && e.path().extension() == ".json") shards.push_back(e.path());
  }
  std::sort(shards.begin(), shards.end());
  if (!shards.empty()) return shards;
  const fs::path whole = fs::path(source) / "summary.json";
  if (!fs::exists(whole, ec)) throw InputError("--merge: " + source + " holds no summary.json or summary-shard-*.json", file_site(source));
  return {whole};
}

}  // namespace

int merge_summaries(const std::vector<std::string>& sources, const std::string& out, bool quiet) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw InputError("-o " + out + ": cannot create the folder", item_site("-o"));
  const fs::path out_abs = fs::weakly_canonical(fs::absolute(out));
  BatchSummary merged;
  std::map<std::size_t, std::pair<BatchRow, std::string>> rows;  // index -> row, its file
  bool first = true;
  std::size_t files = 0;
  for (const std::string& source : sources) {
    for (const fs::path& file : summary_files(source)) {
      const BatchSummary s = read_summary(file.string());
      ++files;
      if (first) {
        merged.manifest = s.manifest;
        merged.options = s.options;
        merged.inputs = s.inputs;
        first = false;
      } else if (s.options != merged.options || s.inputs != merged.inputs) {
        throw InputError("--merge: " + file.string() + " is from another batch (options '" + s.options + "', " +
                             std::to_string(s.inputs) + " inputs) than the first summary (options '" + merged.options +
                             "', " + std::to_string(merged.inputs) + " inputs)",
                         file_site(file.string()));
      }
      const fs::path dir = fs::weakly_canonical(fs::absolute(file).parent_path());
      for (BatchRow r : s.rows) {
        if (!r.output.empty()) r.output = (dir / r.output).lexically_relative(out_abs).string();
        auto [it, fresh] = rows.emplace(r.index, std::make_pair(r, file.string()));
        if (!fresh)
          throw InputError("--merge: input " + std::to_string(r.index) + " (" + r.input + ") is in both " +
                               it->second.second + " and " + file.string(),
                           file_site(file.string()));
      }
    }
  }
  std::size_t failed = 0;
  std::vector<std::size_t> missing;
  for (std::size_t i = 1; i <= merged.inputs; ++i)
    if (!rows.count(i)) missing.push_back(i);
  for (auto& [index, entry] : rows) {
    failed += entry.first.exit != kOk ? 1 : 0;
    merged.rows.push_back(entry.first);
  }
  write_summary(out, merged);
  if (!quiet) {
    std::cout << "certmesh batch --merge: " << files << " summaries, " << rows.size() << " of " << merged.inputs
              << " inputs: " << rows.size() - failed << " meshed, " << failed << " failed";
    if (!missing.empty()) {
      std::cout << "; missing inputs:";
      for (std::size_t k = 0; k < missing.size() && k < 20; ++k) std::cout << ' ' << missing[k];
      if (missing.size() > 20) std::cout << " ...";
    }
    std::cout << "; table " << (fs::path(out) / "summary.csv").string() << '\n';
  }
  return failed == 0 && missing.empty() ? kOk : kCheckFailed;
}

}  // namespace certmesh::cli
