#include "chunks.hpp"

#include <algorithm>

namespace granvdw {
namespace {

std::uint64_t pack(std::size_t front, std::size_t end) {
  return static_cast<std::uint64_t>(front) << 32 | static_cast<std::uint64_t>(end);
}

// A claim's size out of `left` particles: whole chunks, then halves where
// another thread may want a share.
std::size_t portion(std::size_t left, std::size_t threads) {
  return std::min(left, threads > 1 ? std::clamp(left / 2, kTailChunk, kStepChunk) : kStepChunk);
}

}  // namespace

void ThreadRanges::prepare(std::size_t n, int threads) {
  const auto t = static_cast<std::size_t>(threads);
  if (n != n_ || t != threads_) {
    n_ = n;
    threads_ = t;
    cut_.resize(t + 1);
    for (std::size_t k = 0; k <= t; ++k) cut_[k] = n * k / t;
    left_ = std::make_unique<Left[]>(t);
    seconds_.assign(t, 0.0);
    done_.assign(t, 0);
    speed_.clear();
  }
  for (std::size_t k = 0; k < t; ++k) left_[k].word.store(pack(cut_[k], cut_[k + 1]), std::memory_order_relaxed);
}

// The next chunk from the front of the thread's own range, else from the
// back of the ranges before it (the nearest first). Only the claim itself is
// shared: the region's barriers order the data.
bool ThreadRanges::claim(std::size_t thread, Chunk& c) {
  for (std::size_t k = 0; k < threads_; ++k) {
    const std::size_t r = (thread + threads_ - k) % threads_;
    const bool own = k == 0;
    std::atomic<std::uint64_t>& word = left_[r].word;
    std::uint64_t now = word.load(std::memory_order_relaxed);
    for (;;) {
      const std::size_t front = now >> 32, end = now & 0xffffffffu;
      if (front >= end) break;
      const std::size_t take = portion(end - front, threads_);
      c = own ? Chunk{front, front + take} : Chunk{end - take, end};
      const std::uint64_t next = own ? pack(front + take, end) : pack(front, end - take);
      if (word.compare_exchange_weak(now, next, std::memory_order_relaxed)) return true;
    }
  }
  return false;
}

// Cuts the ranges in proportion to each thread's speed (particles per
// second), averaged over the last ten calls or so: one call's time jitters by
// ~10 %, and cuts chasing it would move the ranges at every step.
void ThreadRanges::rebalance() {
  const std::size_t threads = threads_;
  if (threads < 2) return;
  if (speed_.size() != threads) speed_.assign(threads, 0.0);
  double total = 0;
  for (std::size_t t = 0; t < threads; ++t) {
    if (!(seconds_[t] > 0) || done_[t] == 0) return;  // nothing to learn from
    const double speed = static_cast<double>(done_[t]) / seconds_[t];
    speed_[t] = speed_[t] > 0 ? 0.9 * speed_[t] + 0.1 * speed : speed;
    total += speed_[t];
  }
  double share = 0;
  for (std::size_t t = 1; t < threads; ++t) {
    share += speed_[t - 1] / total;
    const auto cut = static_cast<std::size_t>(share * static_cast<double>(n_)) / 8 * 8;
    cut_[t] = std::clamp(cut, cut_[t - 1], n_);
  }
}

}  // namespace granvdw
