// Reading an input file whole, shared by the scene and SVG readers (header-only, so that each
// library holds its own copy and neither depends on the other). Only a regular file is read:
// a named pipe, a device or a socket would block or never end, so it is refused at once, by
// name, before it is opened for reading.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "flourish/error.hpp"

namespace flourish::io {

// Why `status` is not a regular file ("is a folder, not a file"), or empty when it is one.
inline std::string not_regular(const struct stat& status) {
  if (S_ISREG(status.st_mode)) return {};
  if (S_ISDIR(status.st_mode)) return "is a folder, not a file";
  if (S_ISFIFO(status.st_mode)) return "is a named pipe (FIFO), not a file: flourish reads files";
  if (S_ISSOCK(status.st_mode)) return "is a socket, not a file: flourish reads files";
  return "is a device, not a file: flourish reads files";
}

// The bytes of the regular file `path` (`name` in messages), at most `max_bytes` of them
// (else `too_large` is the reason).
inline std::string read_regular_file(const std::filesystem::path& path, const std::string& name,
                                     std::size_t max_bytes, const std::string& too_large) {
  auto fail = [&](int error) -> std::string {
    if (error == ENOENT || error == ENOTDIR) return "no such file";
    return std::string("cannot be read: ") + std::strerror(error);
  };
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) throw InputError(name, "", fail(errno));
  if (std::string why = not_regular(status); !why.empty()) throw InputError(name, "", why);
  // Non-blocking, so that a file replaced by a pipe since is found out below, not waited on.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputError(name, "", fail(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &status) != 0) throw InputError(name, "", fail(errno));
  if (std::string why = not_regular(status); !why.empty()) throw InputError(name, "", why);
  if (static_cast<unsigned long long>(status.st_size) > max_bytes) {
    throw InputError(name, "", too_large);
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(status.st_size));
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(name, "", fail(errno));
    if (n == 0) break;
    text.append(chunk, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) throw InputError(name, "", too_large);
  }
  return text;
}

// Whether `path` lies in the folder `dir`, given in canonical form, symbolic links followed.
inline bool within_canonical(const std::filesystem::path& path, const std::filesystem::path& dir) {
  std::error_code ec;
  const std::filesystem::path p =
      std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  auto pi = p.begin();
  for (auto di = dir.begin(); di != dir.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

// Whether `path` names something that exists and is not a regular file (a FIFO, a device, a
// socket, a folder): the reason, else empty. For files another program (librsvg) will open.
inline std::string not_a_regular_file(const std::filesystem::path& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return {};
  return not_regular(status);
}

}  // namespace flourish::io
