#pragma once
// Motions an in-the-loop simulation found for a primitive, kept by the world that executes it:
// what the simulation found is what executes (no second sampling of grasps, IK or paths) while
// the world is still in the configuration they were found in. A world numbers its
// configurations (e.g. by its executions so far); an offer applies to one key (the primitive,
// or what of it the motions depend on) in one configuration, and a new offer replaces it.

#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace tamp::geometry {

template <class Key, class Motion>
class OfferedMotions {
 public:
  /// `motions`, best first, for `key` in `configuration`; replaces any earlier offer.
  void offer(Key key, std::vector<Motion> motions, std::size_t configuration) {
    offer_ = Offer{std::move(key), std::move(motions), configuration};
  }
  /// The motions offered in `configuration` and not yet taken, best first.
  std::vector<Motion> pending(std::size_t configuration) const {
    return applies(configuration) ? offer_->motions : std::vector<Motion>{};
  }
  /// The same, only if they were offered for `key`.
  std::vector<Motion> pending(const Key& key, std::size_t configuration) const {
    return applies(configuration) && offer_->key == key ? offer_->motions : std::vector<Motion>{};
  }
  /// The next offered motion of `key` in `configuration` that `usable` accepts (default: any),
  /// taken from the offer; nothing when none applies, and the offer is dropped.
  std::optional<Motion> take(const Key& key, std::size_t configuration,
                             const std::function<bool(const Motion&)>& usable = {}) {
    if (!applies(configuration) || !(offer_->key == key) || offer_->motions.empty() ||
        (usable && !usable(offer_->motions.front()))) {
      offer_.reset();
      return std::nullopt;
    }
    Motion next = std::move(offer_->motions.front());
    offer_->motions.erase(offer_->motions.begin());
    return next;
  }
  /// Every offered motion of `key` in `configuration`, best first (empty when none applies); the
  /// offer is used up.
  std::vector<Motion> takeAll(const Key& key, std::size_t configuration) {
    std::vector<Motion> all;
    if (applies(configuration) && offer_->key == key) all = std::move(offer_->motions);
    offer_.reset();
    return all;
  }
  /// The motions not taken still apply in `configuration` (an execution that changed nothing
  /// they depend on, e.g. a pick that closed on nothing and backed off to where they start).
  void carryTo(std::size_t configuration) {
    if (offer_) offer_->configuration = configuration;
  }
  void drop() { offer_.reset(); }
  bool offered() const { return offer_.has_value(); }

 private:
  struct Offer {
    Key key;
    std::vector<Motion> motions;  ///< best first; taken ones erased
    std::size_t configuration = 0;
  };
  bool applies(std::size_t configuration) const {
    return offer_ && offer_->configuration == configuration;
  }
  std::optional<Offer> offer_;
};

}  // namespace tamp::geometry
