// Implementation of certmesh/io/atomic_file.hpp (see there for the protocol and the rules on
// output paths). POSIX calls throughout; O_TMPFILE and linkat through /proc are Linux's.
#include "certmesh/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <climits>
#include <cstring>
#include <iostream>
#include <random>
#include <stdexcept>
#include <streambuf>
#include <utility>

#include "certmesh/exact/error.hpp"

namespace certmesh::io {

namespace fs = std::filesystem;

// A written temporary: unnamed (fd open, named empty) or named (fd closed).
struct PendingOutput {
  int fd = -1;
  fs::path named;
  fs::path target;    // the resolved target (symbolic links followed)
  std::string shown;  // the path as the user gave it, for messages

  PendingOutput() = default;
  PendingOutput(const PendingOutput&) = delete;
  PendingOutput& operator=(const PendingOutput&) = delete;
  ~PendingOutput() { discard(); }
  void discard() {
    if (fd >= 0) ::close(fd);
    fd = -1;
    if (!named.empty()) ::unlink(named.c_str());
    named.clear();
  }
};

namespace {

constexpr int kMaxLinkHops = 40;  // as the kernel's ELOOP limit
constexpr std::size_t kTemporaryNameLength = 18;  // ".certmesh-" + 8 characters

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError("cannot write output '" + path + "': " + why, ErrorSite{path, 0, {}, {}, {}});
}

std::string errno_text(int e) { return std::strerror(e); }

struct Target {
  fs::path file;  // symbolic links followed
  fs::path folder;
  bool exists = false;
  mode_t mode = 0;
};

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "it is a directory";
  if (S_ISCHR(m)) return "it is a character device (certmesh writes regular files only)";
  if (S_ISBLK(m)) return "it is a block device (certmesh writes regular files only)";
  if (S_ISFIFO(m)) return "it is a named pipe (fifo; certmesh writes regular files only, '-' is standard output)";
  if (S_ISSOCK(m)) return "it is a socket (certmesh writes regular files only)";
  return "it is not a regular file";
}

long path_limit(const fs::path& folder, int name, long fallback) {
  errno = 0;
  const long v = ::pathconf(folder.c_str(), name);
  return v > 0 ? v : fallback;
}

Target resolve_output(const std::string& path) {
  if (path.empty()) refuse(path, "the path is empty");
  Target t;
  fs::path p(path);
  struct stat st {};
  for (int hop = 0;; ++hop) {
    if (hop > kMaxLinkHops) refuse(path, "too many levels of symbolic links");
    if (::lstat(p.c_str(), &st) != 0) {
      const int e = errno;
      if (e == ENOENT) break;  // created by the write (its folder is checked below)
      if (e == ENOTDIR) refuse(path, "a part of the path before '" + p.filename().string() + "' is not a folder");
      if (e == ENAMETOOLONG) refuse(path, "the name is too long for the file system (NAME_MAX / PATH_MAX)");
      refuse(path, errno_text(e));
    }
    if (!S_ISLNK(st.st_mode)) {
      t.exists = true;
      t.mode = st.st_mode;
      break;
    }
    std::array<char, PATH_MAX> buffer{};
    const ssize_t n = ::readlink(p.c_str(), buffer.data(), buffer.size() - 1);
    if (n < 0) refuse(path, "cannot read the symbolic link '" + p.string() + "': " + errno_text(errno));
    const fs::path next(std::string(buffer.data(), static_cast<std::size_t>(n)));
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  t.file = p;
  const std::string via = t.file.string() == path ? std::string() : " (the target of the link, '" + t.file.string() + "')";
  if (t.exists && !S_ISREG(t.mode)) refuse(path, kind_of(t.mode) + via);
  if (t.file.filename().empty()) refuse(path, "the path names a folder, not a file");
  t.folder = t.file.parent_path().empty() ? fs::path(".") : t.file.parent_path();
  struct stat fst {};
  if (::stat(t.folder.c_str(), &fst) != 0) {
    const int e = errno;
    refuse(path, (e == ENOENT ? "its folder '" + t.folder.string() + "' does not exist"
                              : "its folder '" + t.folder.string() + "': " + errno_text(e)) + via);
  }
  if (!S_ISDIR(fst.st_mode)) refuse(path, "'" + t.folder.string() + "' is not a folder" + via);
  if (::access(t.folder.c_str(), W_OK | X_OK) != 0)
    refuse(path, "cannot create files in its folder '" + t.folder.string() + "': " + errno_text(errno) + via);
  const std::size_t name = t.file.filename().string().size();
  const long name_max = path_limit(t.folder, _PC_NAME_MAX, NAME_MAX);
  if (name > static_cast<std::size_t>(name_max))
    refuse(path, "the file name has " + std::to_string(name) + " bytes, more than the file system allows (NAME_MAX " +
                     std::to_string(name_max) + ")" + via);
  const long path_max = path_limit(t.folder, _PC_PATH_MAX, PATH_MAX);
  const std::size_t longest = t.folder.string().size() + 1 + std::max(name, kTemporaryNameLength);
  if (longest >= static_cast<std::size_t>(path_max))
    refuse(path, "the path has " + std::to_string(longest) + " bytes, at least the system's limit (PATH_MAX " +
                     std::to_string(path_max) + ")" + via);
  return t;
}

// ".certmesh-" and 8 random characters: concurrent runs never share a temporary.
fs::path temporary_name(const fs::path& folder) {
  static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  std::random_device seed;
  std::mt19937_64 rng(seed());
  std::string name = ".certmesh-";
  for (int k = 0; k < 8; ++k) name += digits[rng() % 36];
  return folder / name;
}

// A named temporary in `folder`, created exclusively; fd open for writing.
void open_named(PendingOutput& out, const fs::path& folder) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path candidate = temporary_name(folder);
    const int fd = ::open(candidate.c_str(), O_CREAT | O_EXCL | O_RDWR | O_CLOEXEC, 0666);
    if (fd >= 0) {
      out.fd = fd;
      out.named = candidate;
      return;
    }
    if (errno != EEXIST) refuse(out.shown, "cannot create a temporary file in '" + folder.string() + "': " + errno_text(errno));
  }
  refuse(out.shown, "cannot create a temporary file in '" + folder.string() + "'");
}

int open_unnamed(const fs::path& folder) {
#ifdef O_TMPFILE
  return ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
#else
  (void)folder;
  errno = EOPNOTSUPP;
  return -1;
#endif
}

// Gives the unnamed file `fd` the name `dest`; false with errno when it cannot.
bool link_unnamed(int fd, const fs::path& dest) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, dest.c_str(), AT_SYMLINK_FOLLOW) == 0) return true;
  if (errno == EEXIST) return false;
#ifdef AT_EMPTY_PATH
  const int first = errno;
  if (::linkat(fd, "", AT_FDCWD, dest.c_str(), AT_EMPTY_PATH) == 0) return true;
  if (errno != EEXIST) errno = first;
#endif
  return false;
}

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// An unnamed file that cannot be linked (no /proc, no AT_EMPTY_PATH): its content goes to a
// named temporary instead.
void copy_to_named(PendingOutput& out) {
  PendingOutput copy;
  copy.shown = out.shown;
  open_named(copy, out.target.parent_path().empty() ? fs::path(".") : out.target.parent_path());
  std::array<char, 1 << 16> buffer{};
  if (::lseek(out.fd, 0, SEEK_SET) != 0) refuse(out.shown, "cannot read back the temporary: " + errno_text(errno));
  for (;;) {
    const ssize_t n = ::read(out.fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuse(out.shown, "cannot read back the temporary: " + errno_text(errno));
    if (n == 0) break;
    if (!write_all(copy.fd, buffer.data(), static_cast<std::size_t>(n)))
      refuse(out.shown, "error writing the output: " + errno_text(errno));
  }
  struct stat st {};
  if (::fstat(out.fd, &st) == 0) ::fchmod(copy.fd, st.st_mode & 07777);
  out.discard();
  std::swap(out.fd, copy.fd);
  std::swap(out.named, copy.named);
}

void rename_onto(PendingOutput& out) {
  if (::rename(out.named.c_str(), out.target.c_str()) != 0)
    refuse(out.shown, "cannot rename the temporary file onto it: " + errno_text(errno));
  out.named.clear();
}

// The written temporary becomes the target (header: link when new, else link + rename).
void publish(PendingOutput& out) {
  if (out.named.empty()) {
    if (link_unnamed(out.fd, out.target)) {
      out.discard();
      return;
    }
    if (errno != EEXIST) {
      copy_to_named(out);
    } else {
      for (int attempt = 0; out.named.empty(); ++attempt) {
        const fs::path candidate = temporary_name(out.target.parent_path().empty() ? fs::path(".") : out.target.parent_path());
        if (link_unnamed(out.fd, candidate)) {
          out.named = candidate;
        } else if (errno != EEXIST || attempt >= 100) {
          copy_to_named(out);
        }
      }
    }
  }
  if (out.fd >= 0) ::close(out.fd);
  out.fd = -1;
  rename_onto(out);
}

// An output stream over a file descriptor; remembers the first write error.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    if (n > 0 && error_ == 0 && !write_all(fd_, pbase(), n)) error_ = errno ? errno : EIO;
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }
  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

OutputGroup* open_group = nullptr;

}  // namespace

void check_output_path(const std::string& path) {
  if (path != "-") resolve_output(path);
}

bool unnamed_temporaries_supported(const std::string& folder) {
  const int fd = open_unnamed(folder);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

OutputGroup::OutputGroup() {
  if (open_group) throw std::logic_error("OutputGroup: a group is already open");
  open_group = this;
}

OutputGroup::~OutputGroup() {
  pending_.clear();  // each PendingOutput discards its temporary
  if (open_group == this) open_group = nullptr;
}

bool OutputGroup::is_open() { return open_group != nullptr; }

void OutputGroup::commit() {
  open_group = nullptr;
  while (!pending_.empty()) {
    publish(*pending_.front());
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
  const Target target = resolve_output(path);
  auto out = std::make_unique<PendingOutput>();
  out->target = target.file;
  out->shown = path;
  out->fd = open_unnamed(target.folder);
  if (out->fd < 0) open_named(*out, target.folder);  // no O_TMPFILE here: a named temporary
  {
    DescriptorBuffer buffer(out->fd);
    std::ostream stream(&buffer);
    write(stream);  // an exception discards the temporary (~PendingOutput)
    stream.flush();
    if (buffer.error() != 0 || !stream)
      throw InputError("error writing output file '" + path + "': " + errno_text(buffer.error() ? buffer.error() : EIO),
                       ErrorSite{path, 0, {}, {}, {}});
  }
  if (target.exists) ::fchmod(out->fd, target.mode & 07777);
  if (open_group) {
    open_group->pending_.push_back(std::move(out));
    return;
  }
  publish(*out);
}

}  // namespace certmesh::io
