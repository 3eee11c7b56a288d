#pragma once
// Large arrays whose pages are faulted in by one system call. The first touch of a fresh page costs ~13 us
// on the development VM (a trap per 4 KiB page), and an agent's grid and planner arrays are hundreds of
// pages, first touched within a few cycles of the start; madvise(MADV_POPULATE_WRITE) maps them at once.
#include <cstddef>
#include <vector>

namespace tbots {

/// Faults in the whole pages inside [data, data + bytes) for writing; does nothing where the system cannot
/// (before Linux 5.14, or not Linux): then they fault in one by one when first written, as before.
void populate_pages(void* data, std::size_t bytes);

/// v.reserve(n), a new buffer's pages faulted in first (populate_pages); the elements are kept.
template <class T>
void reserve_populated(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  std::vector<T> fresh;
  fresh.reserve(n);
  populate_pages(fresh.data(), n * sizeof(T));
  fresh.insert(fresh.end(), v.begin(), v.end());
  v.swap(fresh);
}

/// v.assign(n, value) into populated pages.
template <class T>
void assign_populated(std::vector<T>& v, std::size_t n, const T& value) {
  if (v.capacity() < n) v.clear();  // the old elements would only be copied to be overwritten
  reserve_populated(v, n);
  v.assign(n, value);
}

/// v.resize(n) into populated pages.
template <class T>
void resize_populated(std::vector<T>& v, std::size_t n) {
  reserve_populated(v, n);
  v.resize(n);
}

}  // namespace tbots
