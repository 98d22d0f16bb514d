// Implementation of certmesh/io/atomic_file.hpp (see there for the protocol).
#include "certmesh/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <stdexcept>

#include "certmesh/exact/error.hpp"

namespace certmesh::io {
namespace {

// A temporary name beside `path` that does not exist yet. The random suffix keeps
// concurrent runs writing the same output from clobbering each other's temporaries.
std::filesystem::path fresh_temporary_beside(const std::filesystem::path& target) {
  std::random_device seed;
  std::mt19937_64 rng(seed());
  static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string suffix = ".tmp.";
    for (int k = 0; k < 8; ++k) suffix += digits[rng() % 36];
    std::filesystem::path candidate = target;
    candidate += suffix;
    std::error_code ec;
    if (!std::filesystem::exists(candidate, ec) && !ec) return candidate;
  }
  throw InputError("cannot create a temporary file beside '" + target.string() + "'");
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

OutputGroup* open_group = nullptr;

void rename_into_place(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) throw InputError("cannot rename temporary file to '" + target.string() + "': " + ec.message());
}

}  // namespace

OutputGroup::OutputGroup() {
  if (open_group) throw std::logic_error("OutputGroup: a group is already open");
  open_group = this;
}

OutputGroup::~OutputGroup() {
  for (const auto& [temporary, target] : pending_) remove_quietly(temporary);
  open_group = nullptr;
}

void OutputGroup::commit() {
  open_group = nullptr;
  while (!pending_.empty()) {
    rename_into_place(pending_.front().first, pending_.front().second);
    pending_.erase(pending_.begin());
  }
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  if (path == "-") {
    write(std::cout);
    std::cout.flush();
    if (!std::cout) throw InputError("error writing to standard output");
    return;
  }
  const std::filesystem::path target(path);
  const std::filesystem::path temporary = fresh_temporary_beside(target);
  try {
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) {
        throw InputError("cannot open '" + temporary.string() + "' for writing (output '" +
                         path + "'): " + std::strerror(errno));
      }
      write(out);
      out.flush();
      if (!out) throw InputError("error writing output file '" + path + "'");
      out.close();
      if (!out) throw InputError("error closing output file '" + path + "'");
    }
    if (open_group) open_group->pending_.push_back({temporary, target});
    else rename_into_place(temporary, target);
  } catch (...) {
    remove_quietly(temporary);
    throw;
  }
}

}  // namespace certmesh::io
