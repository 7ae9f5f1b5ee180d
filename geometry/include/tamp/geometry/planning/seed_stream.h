#pragma once
// SeedStream: the seeds of a run's sampling queries, derived from one base seed by name, so that
// every query's seed is reproducible and written down once. A stream named "place" gives
// base * multiplier + offset + n for its n-th query; the streams of one SeedStream share one
// counter n, so queries that interleave (a place, then its retreat) never reuse a seed. Keyed
// seeds (at) depend on a caller's index instead (an object, an execution) and leave n alone.
// mix() makes a base from a tuple of keys (run seed, primitive kind, object, n-th attempt on it):
// a stream built on it gives one query the same seeds whatever was planned before it.

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>

namespace tamp::geometry {

class SeedStream {
 public:
  struct Stream {
    std::uint64_t multiplier = 1;
    std::uint64_t offset = 0;
  };

  /// Throws std::invalid_argument on a later lookup of a name not in `streams`.
  SeedStream(std::uint64_t base, std::map<std::string, Stream, std::less<>> streams);

  /// The stream's seed for the next query; advances the shared counter.
  std::uint64_t next(std::string_view name);
  /// The seed next(name) would return, without advancing.
  std::uint64_t peek(std::string_view name) const { return at(name, count_); }
  /// The stream's seed for `index`.
  std::uint64_t at(std::string_view name, std::uint64_t index) const;
  /// A well-spread 64-bit seed of `keys` (splitmix64 over them in order): equal keys give equal
  /// seeds, and neighbouring keys unrelated ones.
  static std::uint64_t mix(std::initializer_list<std::uint64_t> keys);
  /// Queries drawn so far (the shared counter).
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t base_;
  std::map<std::string, Stream, std::less<>> streams_;
  std::uint64_t count_ = 0;
};

}  // namespace tamp::geometry
