#pragma once
// The one checked conversion of command-line numbers. CLI11's own conversions accept what a
// user did not mean: "-1" for an unsigned seed wraps to 2^64 - 1, "4294967297" for a count is
// narrowed further down, "nan" passes every range check, and its range messages print DBL_MAX
// with 309 digits. Every numeric option of `tamp` goes through these functions instead (as a
// CLI11 check in tamp_main.cpp, or directly for compound values such as k/n and 4G), and every
// message states the accepted range.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace tamp::apps {

/// `text` as an integer in [min, max]: decimal digits only (no sign, blank, exponent or
/// suffix). On failure, nothing, and `error` says what was expected.
std::optional<std::uint64_t> parseInteger(std::string_view text, std::uint64_t min,
                                          std::uint64_t max, std::string& error);

/// `text` as a finite number in [min, max] (decimal or exponent notation; "nan" and "inf" are
/// refused). On failure, nothing, and `error` says what was expected.
std::optional<double> parseReal(std::string_view text, double min, double max, std::string& error);

/// The largest --memory-limit: 1 TiB.
inline constexpr std::uint64_t kMaxMemoryBytes = std::uint64_t{1} << 40;
/// A memory size such as 4G, 512M, 64K or a number of bytes, from 1 byte to kMaxMemoryBytes.
std::optional<std::uint64_t> parseMemorySize(std::string_view text, std::string& error);

struct Shard {
  std::uint64_t k = 1, n = 1;
};
/// "k/n" with 1 <= k <= n <= max_n.
std::optional<Shard> parseShard(std::string_view text, std::uint64_t max_n, std::string& error);

/// A number as a message shows it: shortest round-trip form, so DBL_MAX reads 1.8e+308.
std::string formatNumber(double value);

}  // namespace tamp::apps
