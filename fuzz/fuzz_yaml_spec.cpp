// libFuzzer target: the YAML graph-spec loader. Bad input must end in GraphError (the loader's
// GraphSpecError or the builder's); anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tamp/common/text_file.h"
#include "tamp/idan/graph_spec_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text =
      tamp::common::normaliseText(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)tamp::idan::parseYamlGraphSpec(text, "fuzz.yaml");
  } catch (const tamp::idan::GraphError&) {
  }
  return 0;
}
