// libFuzzer target: the scene JSON reader. Bad input must end in GeometryError; anything else is
// a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tamp/common/text_file.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/scene/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text =
      tamp::common::normaliseText(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)tamp::geometry::sceneFromJson(text, "fuzz.json");
  } catch (const tamp::geometry::GeometryError&) {
  }
  return 0;
}
