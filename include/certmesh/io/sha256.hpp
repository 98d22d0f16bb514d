// certmesh/io/sha256.hpp — SHA-256 (FIPS 180-4) for the provenance of output meshes.
//
// A certified mesh names the exact input it was made from by the hash of the input
// file's bytes (FORMATS.md "provenance": input_sha256), so a reader can check that a
// certificate belongs to the curves it has. Self-written: no new dependency.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace certmesh::io {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  // The digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> finish();

 private:
  void compress(const std::uint8_t* block);
  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

// Lower-case hexadecimal digest of `bytes`.
std::string sha256_hex(std::string_view bytes);

// Lower-case hexadecimal digest of a file's bytes (InputError when it cannot be read).
std::string sha256_file_hex(const std::string& path);

}  // namespace certmesh::io
