#include "frame_selection.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

// An optional integer: empty text means "not given".
std::optional<std::int64_t> parse_bound(std::string_view text, const std::string& where) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size())
    fail(where, "\"" + std::string(text) + "\" is not an integer");
  return v;
}

}  // namespace

std::vector<std::size_t> select_frames(std::string_view spec, std::size_t n_frames) {
  const std::string where = "--frames " + std::string(spec);
  const auto n = static_cast<std::int64_t>(n_frames);
  const std::size_t colon = spec.find(':');

  if (colon == std::string_view::npos) {
    const auto index = parse_bound(spec, where);
    if (!index) fail(where, "empty frame selection");
    const std::int64_t i = *index < 0 ? *index + n : *index;
    if (i < 0 || i >= n)
      fail(where, "frame " + std::to_string(*index) + " does not exist (the file has " + std::to_string(n_frames) +
                      " complete frames)");
    return {static_cast<std::size_t>(i)};
  }

  const std::string_view rest = spec.substr(colon + 1);
  const std::size_t colon2 = rest.find(':');
  if (colon2 != std::string_view::npos && rest.substr(colon2 + 1).find(':') != std::string_view::npos)
    fail(where, "a slice has at most three parts, start:stop:step");
  const auto start = parse_bound(spec.substr(0, colon), where);
  const auto stop = parse_bound(rest.substr(0, colon2), where);
  const auto step_given = colon2 == std::string_view::npos ? std::nullopt : parse_bound(rest.substr(colon2 + 1), where);
  const std::int64_t step = step_given.value_or(1);
  if (step == 0) fail(where, "the slice step must not be zero");

  // Python's slice.indices(): negative bounds count from the end, then clamp
  // to [0, n] for a positive step and to [-1, n - 1] for a negative one.
  const auto resolve = [&](std::optional<std::int64_t> b, std::int64_t if_missing) {
    if (!b) return if_missing;
    std::int64_t v = *b < 0 ? *b + n : *b;
    if (step > 0) return std::clamp<std::int64_t>(v, 0, n);
    return std::clamp<std::int64_t>(v, -1, n - 1);
  };
  const std::int64_t first = resolve(start, step > 0 ? 0 : n - 1);
  const std::int64_t last = resolve(stop, step > 0 ? n : -1);

  std::vector<std::size_t> frames;
  for (std::int64_t i = first; step > 0 ? i < last : i > last; i += step) frames.push_back(static_cast<std::size_t>(i));
  if (frames.empty()) fail(where, "selects no frames (the file has " + std::to_string(n_frames) + " complete frames)");
  return frames;
}

}  // namespace granvdw
