#pragma once
// Event queues keyed by (time, particle): every particle owns exactly one entry (its earliest predicted event).
// Ties are broken by particle index, so the order of events is a function of the times alone and does not
// depend on the queue's internal layout (needed for bit-identical restarts).
//
// Calendar mode: a Paul-type calendar queue (G. Paul, J. Comput. Phys. 221 (2007) 615): nb buckets of width dt
// form a "year" window; events beyond it wait in an overflow array that is redistributed once per year. Each
// bucket is an intrusive singly-linked list (O(1) insert, deletion by a walk over the bucket's few events). The
// overflow array has O(1) swap-removal, so the scans at year boundaries make independent reads (prefetched
// ahead) instead of chasing links. The current bucket is scanned for its minimum (it holds a few events by the
// choice of dt). Heap mode: an indexed binary heap, O(log N).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "huge_pages.hpp"

namespace roughcool::sim::detail {

class EventQueue {
 public:
  static constexpr std::int64_t never = std::numeric_limits<std::int64_t>::max() / 4;

  void reset(std::size_t n, bool heap, double t0, double dt) {
    heap_mode_ = heap;
    node_.assign(n, Node{});
    if (heap_mode_) {
      heap_.clear();
      pos_.assign(n, -1);
      return;
    }
    nb_ = 1;
    while (nb_ < n) nb_ <<= 1;
    mask_ = nb_ - 1;
    head_.assign(nb_, -1);
    t0_ = t0;
    inv_dt_ = (dt > 0 && std::isfinite(dt)) ? 1.0 / dt : 1.0;
    cur_ = 0;
    in_window_ = 0;
    overflow_.clear();
  }

  double key(std::int32_t i) const { return node_[i].key; }

  /// Inserts i with time t, or moves it there.
  void update(std::int32_t i, double t) {
    if (heap_mode_) {
      node_[i].key = t;
      if (pos_[i] < 0) {
        pos_[i] = static_cast<std::int32_t>(heap_.size());
        heap_.push_back(i);
        sift_up(pos_[i]);
      } else {
        sift_up(pos_[i]);
        sift_down(pos_[i]);
      }
      return;
    }
    if (node_[i].where != nowhere) unlink(i);
    node_[i].key = t;
    link(i);
  }

  /// Particle with the smallest (time, index); -1 if no finite event exists.
  std::int32_t top() {
    if (heap_mode_) {
      if (heap_.empty() || !std::isfinite(node_[heap_[0]].key)) return -1;
      return heap_[0];
    }
    for (;;) {
      if (in_window_ == 0) {
        // Jump to the year of the earliest overflow event.
        std::int64_t kmin = never;
        for (std::size_t p = 0; p < overflow_.size(); ++p) {
          prefetch_overflow(p);
          kmin = std::min(kmin, node_[overflow_[p]].bucket);
        }
        if (kmin >= never) return -1;
        cur_ = kmin - (kmin & static_cast<std::int64_t>(mask_));
        redistribute();
        continue;
      }
      std::int32_t i = head_[cur_ & static_cast<std::int64_t>(mask_)];
      if (i < 0) {
        ++cur_;
        if ((cur_ & static_cast<std::int64_t>(mask_)) == 0) redistribute();
        continue;
      }
      std::int32_t best = i;
      for (i = node_[i].next; i >= 0; i = node_[i].next)
        if (node_[i].key < node_[best].key || (node_[i].key == node_[best].key && i < best)) best = i;
      return best;
    }
  }

  /// Likely owners of the events after i (a guess for prefetching, calendar mode only): i's successor in its
  /// bucket and the first events of the next two buckets; -1 where there is none.
  std::array<std::int32_t, 3> likely_next(std::int32_t i) const {
    if (heap_mode_ || node_[i].where != in_bucket) return {-1, -1, -1};
    return {node_[i].next, head_[(cur_ + 1) & static_cast<std::int64_t>(mask_)],
            head_[(cur_ + 2) & static_cast<std::int64_t>(mask_)]};
  }

  std::size_t memory_bytes() const {
    return node_.capacity() * sizeof(Node) + head_.capacity() * 4 + overflow_.capacity() * 4 +
           heap_.capacity() * 4 + pos_.capacity() * 4;
  }

 private:
  static constexpr std::uint8_t nowhere = 0, in_bucket = 1, in_overflow = 2;

  std::int64_t bucket_of(double t) const {
    if (!(t < std::numeric_limits<double>::infinity())) return never;
    const double x = (t - t0_) * inv_dt_;
    if (!(x < static_cast<double>(never))) return never;
    return std::max(cur_, static_cast<std::int64_t>(x));  // x >= 0 (no event lies before t0): truncation is floor
  }

  // Buckets hold a few events each and are singly linked: an insertion then writes no neighbour's node (a cache
  // miss each in large systems), and a deletion finds its predecessor by a walk from the head, over nodes that
  // top() has usually just read.
  void push_front_bucket(std::int32_t i, std::int32_t* h) {
    node_[i].next = *h;
    *h = i;
  }
  void push_overflow(std::int32_t i) {
    node_[i].where = in_overflow;
    node_[i].place = static_cast<std::int32_t>(overflow_.size());
    overflow_.push_back(i);
  }
  // The scans over overflow_ read the nodes of its entries in turn: each is fetched 16 entries ahead.
  // A removal swaps the last entry into the vacated place, so the last entry's node is fetched as well.
  void prefetch_overflow(std::size_t p) const {
    if (p + 16 < overflow_.size()) __builtin_prefetch(&node_[overflow_[p + 16]]);
    if (!overflow_.empty()) __builtin_prefetch(&node_[overflow_.back()]);
  }
  void remove_overflow_at(std::size_t p) {
    overflow_[p] = overflow_.back();
    node_[overflow_[p]].place = static_cast<std::int32_t>(p);
    overflow_.pop_back();
  }

  void link(std::int32_t i) {
    const std::int64_t k = bucket_of(node_[i].key);
    node_[i].bucket = k;
    if (k < cur_ + static_cast<std::int64_t>(nb_)) {
      node_[i].where = in_bucket;
      ++in_window_;
      push_front_bucket(i, &head_[k & static_cast<std::int64_t>(mask_)]);
    } else {
      push_overflow(i);
    }
  }

  void unlink(std::int32_t i) {
    if (node_[i].where == in_bucket) {
      std::int32_t* link = &head_[node_[i].bucket & static_cast<std::int64_t>(mask_)];
      while (*link != i) link = &node_[*link].next;
      *link = node_[i].next;
      --in_window_;
    } else {
      remove_overflow_at(static_cast<std::size_t>(node_[i].place));
    }
    node_[i].where = nowhere;
  }

  // At a year boundary all overflow events lie at or beyond it; move those inside the new year's window.
  void redistribute() {
    const std::int64_t end = cur_ + static_cast<std::int64_t>(nb_);
    for (std::size_t p = 0; p < overflow_.size();) {
      prefetch_overflow(p);
      const std::int32_t i = overflow_[p];
      const std::int64_t k = node_[i].bucket;
      if (k < end) {
        remove_overflow_at(p);  // brings the last entry to p: p is examined again
        node_[i].where = in_bucket;
        ++in_window_;
        push_front_bucket(i, &head_[k & static_cast<std::int64_t>(mask_)]);
      } else {
        ++p;
      }
    }
  }

  bool less(std::int32_t a, std::int32_t b) const { return node_[a].key < node_[b].key || (node_[a].key == node_[b].key && a < b); }
  void sift_up(std::int32_t p) {
    const std::int32_t x = heap_[p];
    while (p > 0) {
      const std::int32_t parent = (p - 1) / 2;
      if (!less(x, heap_[parent])) break;
      heap_[p] = heap_[parent];
      pos_[heap_[p]] = p;
      p = parent;
    }
    heap_[p] = x;
    pos_[x] = p;
  }
  void sift_down(std::int32_t p) {
    const std::int32_t n = static_cast<std::int32_t>(heap_.size());
    const std::int32_t x = heap_[p];
    for (;;) {
      std::int32_t c = 2 * p + 1;
      if (c >= n) break;
      if (c + 1 < n && less(heap_[c + 1], heap_[c])) ++c;
      if (!less(heap_[c], x)) break;
      heap_[p] = heap_[c];
      pos_[heap_[p]] = p;
      p = c;
    }
    heap_[p] = x;
    pos_[x] = p;
  }

  bool heap_mode_ = false;
  struct Node {
    double key = std::numeric_limits<double>::infinity();
    std::int64_t bucket = 0;
    std::int32_t next = -1;   // successor in the bucket
    std::int32_t place = -1;  // index in overflow_ while there
    std::uint8_t where = 0;
  };
  big_vector<Node> node_;  // one 32-byte node per particle
  // calendar
  big_vector<std::int32_t> head_;
  // Events beyond the year's window; node.place is the index of each. A plain vector: it is read in order, and
  // its size follows the event times rather than N.
  std::vector<std::int32_t> overflow_;
  std::size_t nb_ = 1, mask_ = 0, in_window_ = 0;
  std::int64_t cur_ = 0;
  double t0_ = 0, inv_dt_ = 1;
  // heap
  std::vector<std::int32_t> heap_, pos_;
};

}  // namespace roughcool::sim::detail
