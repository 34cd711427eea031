// SPDX-License-Identifier: MIT
#pragma once
// The global operator new and delete replaced for a test program that
// watches the heap: every allocation is counted, and one can be made to
// fail. Include it in exactly one source file of the program (replacement
// functions are defined once per program).
#include <atomic>
#include <cstdlib>
#include <new>

namespace pdem::testing {
// Allocations through operator new since the program started.
inline std::atomic<long> allocations{0};
// Allocations left before one fails with std::bad_alloc; negative: none fails.
inline std::atomic<long> allocations_left{-1};
}  // namespace pdem::testing

// Out of line: inlined, GCC 12 pairs the malloc in new with a free in a
// delete elsewhere and warns of a mismatch (-Wmismatched-new-delete).
[[gnu::noinline]] void* operator new(std::size_t bytes) {
  ++pdem::testing::allocations;
  if (pdem::testing::allocations_left.load() >= 0 && pdem::testing::allocations_left.fetch_sub(1) == 0)
    throw std::bad_alloc();
  if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t bytes) { return operator new(bytes); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
