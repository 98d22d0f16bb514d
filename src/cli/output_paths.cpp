// Output paths checked before any work (output_paths.hpp).
#include "output_paths.hpp"

#include "args.hpp"

#include "certmesh/io/atomic_file.hpp"

#include <filesystem>
#include <map>
#include <system_error>

namespace certmesh::cli {

namespace {

// The file a path names, as one spelling: symlinks resolved, ./ and ../ removed.
std::string same_file_key(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return ec ? path : p.string();
}

}  // namespace

void check_outputs(const std::vector<std::string>& paths) {
  std::map<std::string, std::string> seen;  // file -> the first spelling
  for (const std::string& p : paths) {
    const std::string key = p == "-" ? "-" : same_file_key(p);
    const auto [it, fresh] = seen.emplace(key, p);
    if (!fresh)
      throw UsageError("outputs " + it->second + " and " + p + " are the same file" +
                       (p == "-" ? " (standard output)" : "") + ": each output needs its own path");
    if (p != "-") io::check_output_path(p);
  }
}

}  // namespace certmesh::cli
