#include "particles/contact/warm_start.hpp"

#include "particles/parallel.hpp"

#include <algorithm>
#include <utility>

namespace frazil::particles::contact {

void MultiplierCache::store(std::span<const std::uint64_t> keys, std::span<const Real> lambda) {
  entries_.clear();
  for (std::size_t c = 0; c < keys.size(); ++c)
    if (lambda[c] > 0) entries_.emplace_back(keys[c], lambda[c]);
  std::sort(entries_.begin(), entries_.end());
}

void MultiplierCache::restore(std::vector<Entry> entries) {
  entries_ = std::move(entries);
  std::sort(entries_.begin(), entries_.end());
}

Index MultiplierCache::lookup(std::span<const std::uint64_t> keys, std::span<Real> lambda) const {
  return parallel_reduce(
      static_cast<std::ptrdiff_t>(keys.size()), Index(0),
      [&](std::ptrdiff_t c) {
        auto it = std::lower_bound(entries_.begin(), entries_.end(), keys[c],
                                   [](const auto& e, std::uint64_t k) { return e.first < k; });
        const bool hit = it != entries_.end() && it->first == keys[c];
        lambda[c] = hit ? it->second : 0;
        return Index(hit ? 1 : 0);
      },
      [](Index x, Index y) { return x + y; });
}

}  // namespace frazil::particles::contact
