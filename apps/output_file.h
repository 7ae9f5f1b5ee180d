#pragma once
// Where a command writes its result: stdout ("-") or a file. A full disk, a closed pipe or a
// vanished folder must not cost a sweep its records silently, so every write is checked: the
// stream's state after each record (flush()) and after the last byte (close()), and any failure
// becomes an OutputError naming the path and the system's reason.
#include <fstream>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

namespace tamp::apps {

/// A result that could not be written. what() reads "path: cannot write (reason)".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  enum class Mode { kTruncate, kAppend };
  /// Opens `path` ("-": stdout). Throws OutputError when it cannot be opened for writing.
  OutputFile(std::string path, Mode mode);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return file_ ? *file_ : *stdout_; }
  const std::string& path() const { return path_; }
  /// Pushes what was written so far to the file; throws OutputError when any write failed.
  void flush();
  /// flush(), then closes a file (stdout stays open); throws OutputError on failure.
  void close();

 private:
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  std::unique_ptr<std::ofstream> file_;
  std::ostream* stdout_ = nullptr;
};

/// Flushes stdout; throws OutputError when anything written to it was lost.
void flushStdout();

}  // namespace tamp::apps
