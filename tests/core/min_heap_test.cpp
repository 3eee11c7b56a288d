#include "tbots/core/min_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "tbots/core/rng.hpp"

namespace tbots {
namespace {

struct Entry {
  std::uint64_t key;
  int id;
};

// Pushes and pops in a seeded mix with many equal keys; returns the ids in pop order.
template <class Push, class Pop>
std::vector<int> run_mix(std::uint64_t seed, Push push, Pop pop) {
  Rng rng(seed);
  std::vector<Entry> heap;
  std::vector<int> order;
  int next_id = 0;
  for (int k = 0; k < 5000; ++k) {
    if (heap.empty() || rng.uniform01() < 0.55) {
      push(heap, Entry{rng.next_u64() % 40, next_id++});
    } else {
      order.push_back(pop(heap).id);
    }
  }
  while (!heap.empty()) order.push_back(pop(heap).id);
  return order;
}

TEST(MinHeap, PopsInKeyOrder) {
  Rng rng(3);
  std::vector<Entry> heap;
  std::vector<std::uint64_t> keys;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t key = rng.next_u64() % 100;
    keys.push_back(key);
    min_heap_push(heap, Entry{key, i});
  }
  std::sort(keys.begin(), keys.end());
  for (const std::uint64_t key : keys) {
    ASSERT_FALSE(heap.empty());
    EXPECT_EQ(min_heap_pop(heap).key, key);
  }
  EXPECT_TRUE(heap.empty());
}

TEST(MinHeap, EqualKeysLeaveInTheSiftOrder) {
  // Four equal keys pushed 0..3: on a tie the hole goes down the right child, and the last entry fills it.
  std::vector<Entry> heap;
  for (int i = 0; i < 4; ++i) min_heap_push(heap, Entry{7, i});
  std::vector<int> order;
  while (!heap.empty()) order.push_back(min_heap_pop(heap).id);
  EXPECT_EQ(order, (std::vector<int>{0, 2, 1, 3}));
}

#if defined(__GLIBCXX__)
TEST(MinHeap, SameOrderAsLibstdcxxHeapAlgorithms) {
  const auto after = [](const Entry& a, const Entry& b) { return a.key > b.key; };
  for (const std::uint64_t seed : {1U, 2U, 3U, 4U}) {
    const auto ours = run_mix(
        seed, [](std::vector<Entry>& h, Entry e) { min_heap_push(h, e); },
        [](std::vector<Entry>& h) { return min_heap_pop(h); });
    const auto theirs = run_mix(
        seed,
        [&](std::vector<Entry>& h, Entry e) {
          h.push_back(e);
          std::push_heap(h.begin(), h.end(), after);
        },
        [&](std::vector<Entry>& h) {
          std::pop_heap(h.begin(), h.end(), after);
          const Entry top = h.back();
          h.pop_back();
          return top;
        });
    EXPECT_EQ(ours, theirs) << "seed " << seed;
  }
}
#endif

}  // namespace
}  // namespace tbots
