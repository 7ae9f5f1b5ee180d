// libFuzzer target: the legacy graph importer. Lower graphs are looked up in the folder of the
// test data the seeds come from, so their lower-graph names resolve. Bad input must end in
// GraphError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tamp/common/text_file.h"
#include "tamp/idan/graph_spec_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text =
      tamp::common::normaliseText(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)tamp::idan::parseLegacyGraph(text, "fuzz.txt", TAMP_FUZZ_LEGACY_FOLDER);
  } catch (const tamp::idan::GraphError&) {
  }
  return 0;
}
