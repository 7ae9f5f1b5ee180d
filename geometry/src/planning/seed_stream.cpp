#include "tamp/geometry/planning/seed_stream.h"

#include <stdexcept>
#include <utility>

namespace tamp::geometry {

SeedStream::SeedStream(std::uint64_t base, std::map<std::string, Stream, std::less<>> streams)
    : base_(base), streams_(std::move(streams)) {}

std::uint64_t SeedStream::next(std::string_view name) {
  const std::uint64_t seed = at(name, count_);
  ++count_;
  return seed;
}

std::uint64_t SeedStream::at(std::string_view name, std::uint64_t index) const {
  const auto it = streams_.find(name);
  if (it == streams_.end())
    throw std::invalid_argument("SeedStream: no stream named '" + std::string(name) + "'");
  return base_ * it->second.multiplier + it->second.offset + index;
}

std::uint64_t SeedStream::mix(std::initializer_list<std::uint64_t> keys) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (const std::uint64_t k : keys) {
    // splitmix64's finaliser over the running value and the next key.
    std::uint64_t z = h ^ (k + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2));
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    h = z ^ (z >> 31);
  }
  return h;
}

}  // namespace tamp::geometry
