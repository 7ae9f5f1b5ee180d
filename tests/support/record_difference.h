#pragma once
// Two run records compared field by field apart from what measures time or memory (every field
// ending in _s, peak_memory_mb) and the code version: the rule of analysis/compare_records.py,
// for tests that check runs are reproducible.
#include <nlohmann/json.hpp>
#include <string>

namespace tamp::test {

/// True for the fields a rerun may change: timings, memory, the code version.
inline bool isMeasurement(const std::string& field) {
  return field == "peak_memory_mb" || field == "code_version" ||
         (field.size() > 2 && field.compare(field.size() - 2, 2, "_s") == 0);
}

/// The first field (in key order) where `a` and `b` differ, apart from measurements, as
/// "field: a -> b"; empty when they agree. Nested objects (planner_options, mp_failures) are
/// compared whole.
inline std::string recordDifference(const nlohmann::json& a, const nlohmann::json& b) {
  nlohmann::json fields = nlohmann::json::object();
  for (const auto& [key, value] : a.items()) fields[key] = true;
  for (const auto& [key, value] : b.items()) fields[key] = true;
  for (const auto& [field, unused] : fields.items()) {
    if (isMeasurement(field)) continue;
    const nlohmann::json va = a.contains(field) ? a[field] : nlohmann::json();
    const nlohmann::json vb = b.contains(field) ? b[field] : nlohmann::json();
    if (va != vb) return field + ": " + va.dump() + " -> " + vb.dump();
  }
  return {};
}

}  // namespace tamp::test
