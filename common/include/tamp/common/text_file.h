#pragma once
// Reading an input file whole, the one way every loader does it (PDDL, graph specs, legacy
// graphs, scene JSON). Only regular files are read (a device such as /dev/zero, a FIFO or a
// directory is refused before the first byte), at most kMaxInputFileBytes of them, so a hostile
// path cannot make a loader read until memory runs out. A leading UTF-8 byte-order mark is
// skipped and CR LF or lone CR line ends become LF, so every parser counts lines as an editor
// shows them.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace tamp::common {

/// The size cap of one input file: 64 MiB, far above any spec, scene or PDDL file the planners
/// can handle (documented in docs/input_files.md).
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;

/// A file that cannot be read. what() reads "path: problem".
class FileReadError : public std::runtime_error {
 public:
  FileReadError(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem), path_(path), problem_(problem) {}
  const std::string& path() const { return path_; }
  /// The message without the path, e.g. "is a directory, expected a regular file".
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  std::string problem_;
};

/// The whole text of the regular file `path`, normalised as normaliseText() does. Throws
/// FileReadError when it is missing, unreadable, not a regular file or larger than `max_bytes`.
std::string readTextFile(const std::filesystem::path& path,
                         std::uintmax_t max_bytes = kMaxInputFileBytes);

/// Drops a leading UTF-8 byte-order mark and turns CR LF and lone CR line ends into LF.
std::string normaliseText(std::string text);

}  // namespace tamp::common
