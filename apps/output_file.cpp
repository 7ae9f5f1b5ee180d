#include "output_file.h"

#include <cerrno>
#include <cstring>
#include <iostream>

namespace tamp::apps {
namespace {

// The system's reason for the last failed call, when there is one (ofstream keeps errno as the
// failing write(2) or open(2) left it).
std::string reason() {
  return errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
}

}  // namespace

OutputFile::OutputFile(std::string path, Mode mode) : path_(std::move(path)) {
  if (path_ == "-") {
    stdout_ = &std::cout;
    return;
  }
  errno = 0;
  file_ = std::make_unique<std::ofstream>(
      path_, mode == Mode::kAppend ? std::ios::app : std::ios::out | std::ios::trunc);
  if (!*file_)
    fail(mode == Mode::kAppend ? "cannot open for appending" : "cannot open for writing");
}

void OutputFile::fail(const std::string& what) const {
  throw OutputError((path_ == "-" ? std::string("stdout") : path_) + ": " + what + reason());
}

void OutputFile::flush() {
  errno = 0;
  stream().flush();
  if (!stream()) fail("cannot write");
}

void OutputFile::close() {
  flush();
  if (file_) {
    errno = 0;
    file_->close();
    if (!*file_) fail("cannot write");
  }
}

void flushStdout() {
  errno = 0;
  std::cout.flush();
  if (!std::cout)
    throw OutputError(std::string("stdout: cannot write") +
                      (errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : ""));
}

}  // namespace tamp::apps
