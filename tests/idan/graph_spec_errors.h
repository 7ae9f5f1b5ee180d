#pragma once
// The error messages of the graph-spec loaders, for tests of their bad-input cases: each returns
// the GraphSpecError's message, and fails the test (returning "") when nothing is thrown.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tamp/idan/graph_spec_loader.h"

namespace tamp::idan::testing {

inline std::string parseError(const std::string& yaml_text, const std::string& file_name) {
  try {
    parseYamlGraphSpec(yaml_text, file_name);
  } catch (const GraphSpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for the text given as " << file_name;
  return "";
}

inline std::string loadError(const std::filesystem::path& path) {
  try {
    loadGraphSpec(path);
  } catch (const GraphSpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

}  // namespace tamp::idan::testing
