#pragma once
// Counts heap allocations for allocation-free tests (DESIGN.md: allocation-free ticks).
// Include in exactly one source file of a test executable: it replaces malloc for the whole
// executable (glibc: __libc_malloc is the real allocator; operator new and Eigen's heap
// storage both go through malloc).

#include <atomic>
#include <cstdlib>

extern "C" void* __libc_malloc(size_t size);

namespace fc::test {
inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocations{0};

// Whether the wrapper sees an allocation: without it a test of "no allocation" could not fail.
bool WrapperSeesAllocations();
}  // namespace fc::test

extern "C" void* malloc(size_t size) {
  if (fc::test::g_counting.load(std::memory_order_relaxed)) ++fc::test::g_allocations;
  return __libc_malloc(size);
}

inline bool fc::test::WrapperSeesAllocations() {
  g_allocations = 0;
  g_counting = true;
  void* probe = std::malloc(64);
  g_counting = false;
  std::free(probe);
  return g_allocations.load() == 1;
}
