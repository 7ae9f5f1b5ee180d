#include "option_values.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace tamp::apps {
namespace {

// The value as given; a long one is cut where the message is printed (printError).
std::string quoted(std::string_view text) {
  return "'" + std::string(text) + "'";
}

}  // namespace

std::string formatNumber(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::optional<std::uint64_t> parseInteger(std::string_view text, std::uint64_t min,
                                          std::uint64_t max, std::string& error) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  // from_chars for an unsigned type takes no sign and no blank, and reports overflow.
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < min || value > max) {
    error = quoted(text) + ": expected an integer from " + std::to_string(min) + " to " +
            std::to_string(max);
    return std::nullopt;
  }
  return value;
}

std::optional<double> parseReal(std::string_view text, double min, double max, std::string& error) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || value < min ||
      value > max) {
    error =
        quoted(text) + ": expected a number from " + formatNumber(min) + " to " + formatNumber(max);
    return std::nullopt;
  }
  return value;
}

std::optional<std::uint64_t> parseMemorySize(std::string_view text, std::string& error) {
  std::uint64_t factor = 1;
  std::string_view number = text;
  if (!text.empty()) {
    switch (text.back()) {
      case 'K':
      case 'k':
        factor = std::uint64_t{1} << 10;
        break;
      case 'M':
      case 'm':
        factor = std::uint64_t{1} << 20;
        break;
      case 'G':
      case 'g':
        factor = std::uint64_t{1} << 30;
        break;
      case 'T':
      case 't':
        factor = std::uint64_t{1} << 40;
        break;
      default:
        break;
    }
    if (factor != 1) number.remove_suffix(1);
  }
  std::string ignored;
  const auto value = parseReal(number, 0, static_cast<double>(kMaxMemoryBytes), ignored);
  const double bytes = value ? *value * static_cast<double>(factor) : 0;
  if (!value || bytes < 1 || bytes > static_cast<double>(kMaxMemoryBytes)) {
    error = quoted(text) + ": expected a size such as 4G, 512M or 64K, from 1 byte to 1T";
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(bytes);
}

std::optional<Shard> parseShard(std::string_view text, std::uint64_t max_n, std::string& error) {
  const auto slash = text.find('/');
  std::string ignored;
  std::optional<std::uint64_t> k, n;
  if (slash != std::string_view::npos) {
    n = parseInteger(text.substr(slash + 1), 1, max_n, ignored);
    if (n) k = parseInteger(text.substr(0, slash), 1, *n, ignored);
  }
  if (!k || !n) {
    error = quoted(text) + ": expected k/n with 1 <= k <= n <= " + std::to_string(max_n);
    return std::nullopt;
  }
  return Shard{*k, *n};
}

}  // namespace tamp::apps
