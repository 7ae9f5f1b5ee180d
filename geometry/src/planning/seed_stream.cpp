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

}  // namespace tamp::geometry
