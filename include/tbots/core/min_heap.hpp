#pragma once

// A binary min-heap in a std::vector of entries with an unsigned `key` member (smallest key on top).
//
// Why not std::push_heap / std::pop_heap: entries with equal keys leave in an order that depends on the
// library's sift algorithm, and a search's result depends on that order. These functions are that algorithm,
// written out (libstdc++'s: the hole goes down to a leaf along the smaller children, then the last entry
// rises from it), so that plans do not change with the standard library; and the child choice is arithmetic,
// not a branch — the branch is mispredicted half the time, and it was a third of A*'s time.

#include <cstddef>
#include <vector>

namespace tbots {

namespace detail {

// Moves the hole up past the parents with larger keys and puts the entry there.
template <class Entry>
void min_heap_rise(Entry* h, std::ptrdiff_t hole, const Entry& entry) {
  while (hole > 0) {
    const std::ptrdiff_t parent = (hole - 1) / 2;
    if (!(h[parent].key > entry.key)) break;
    h[hole] = h[parent];
    hole = parent;
  }
  h[hole] = entry;
}

}  // namespace detail

template <class Entry>
[[gnu::always_inline]] inline void min_heap_push(std::vector<Entry>& heap, const Entry& entry) {
  heap.push_back(entry);
  detail::min_heap_rise(heap.data(), static_cast<std::ptrdiff_t>(heap.size()) - 1, entry);
}

/// Precondition: !heap.empty().
template <class Entry>
Entry min_heap_pop(std::vector<Entry>& heap) {
  const Entry top = heap.front();
  const Entry last = heap.back();
  heap.pop_back();
  const auto len = static_cast<std::ptrdiff_t>(heap.size());
  if (len == 0) return top;
  Entry* h = heap.data();
  std::ptrdiff_t hole = 0;
  std::ptrdiff_t child = 0;
  while (child < (len - 1) / 2) {
    child = 2 * (child + 1);
    child -= static_cast<std::ptrdiff_t>(h[child].key > h[child - 1].key);  // the right one unless larger
    h[hole] = h[child];
    hole = child;
  }
  if ((len & 1) == 0 && child == (len - 2) / 2) {  // a last parent with only a left child
    child = 2 * (child + 1);
    h[hole] = h[child - 1];
    hole = child - 1;
  }
  detail::min_heap_rise(h, hole, last);
  return top;
}

}  // namespace tbots
