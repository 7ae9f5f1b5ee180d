#include "tamp/common/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tamp::common {
namespace {

/// Closes the descriptor on every path out of readTextFile.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string mebibytes(std::uintmax_t bytes) {
  return bytes % (std::uintmax_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                                : std::to_string(bytes) + " bytes";
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked right after.
  const Descriptor fd(::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    const int err = errno;
    if (err == ENOENT) throw FileReadError(name, "cannot open the file for reading: no such file");
    throw FileReadError(name,
                        std::string("cannot open the file for reading: ") + std::strerror(err));
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0)
    throw FileReadError(name, std::string("cannot read the file: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw FileReadError(name, "is a directory, expected a regular file");
  if (!S_ISREG(info.st_mode))
    throw FileReadError(
        name, "is not a regular file (a device, FIFO or socket), expected a regular file");
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes)
    throw FileReadError(name, "is " + std::to_string(info.st_size) + " bytes, more than the " +
                                  mebibytes(max_bytes) + " an input file may have");
  std::string text;
  text.resize(static_cast<std::size_t>(info.st_size));
  std::size_t used = 0;
  // The file may grow while it is read: read to its end, but never past the cap.
  for (;;) {
    if (used == text.size()) {
      if (text.size() > max_bytes)
        throw FileReadError(
            name, "has grown past the " + mebibytes(max_bytes) + " an input file may have");
      text.resize(text.size() + 4096);
    }
    const ssize_t n = ::read(fd.get(), text.data() + used, text.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileReadError(name, std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  text.resize(used);
  return normaliseText(std::move(text));
}

std::string normaliseText(std::string text) {
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  if (text.find('\r') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out.push_back(text[i]);
    } else {
      out.push_back('\n');
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    }
  }
  return out;
}

}  // namespace tamp::common
