#pragma once

#include <stdexcept>
#include <string>

namespace tamp::geometry {

/// Bad input to the geometric backend (malformed URDF or scene file, unknown link or agent name).
/// The message names the file (or object) and the field and says what was expected.
class GeometryError : public std::runtime_error {
 public:
  explicit GeometryError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tamp::geometry
