#include "phase/frame_spacing.hpp"

#include <algorithm>

namespace granvdw {

std::vector<std::size_t> spaced_frames(std::span<const std::int64_t> steps, std::size_t first,
                                       std::int64_t spacing, std::size_t count) {
  std::vector<std::size_t> picked;
  if (count == 0 || first >= steps.size()) return picked;
  std::size_t i = steps.size() - 1;
  picked.push_back(i);
  while (picked.size() < count) {
    const std::int64_t limit = steps[picked.back()] - spacing;
    // The latest frame at or before `limit`, not before `first`.
    const auto it = std::upper_bound(steps.begin() + static_cast<std::ptrdiff_t>(first),
                                     steps.begin() + static_cast<std::ptrdiff_t>(picked.back()), limit);
    if (it == steps.begin() + static_cast<std::ptrdiff_t>(first)) break;
    i = static_cast<std::size_t>(it - steps.begin()) - 1;
    picked.push_back(i);
  }
  std::reverse(picked.begin(), picked.end());
  return picked;
}

}  // namespace granvdw
