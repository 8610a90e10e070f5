#pragma once
// Counts calls of the global operator new in a test binary (the replacement lives in
// alloc_counter.cpp, linked into every test that proves a code path does not allocate).

#include <cstddef>

namespace strider::testing {

std::size_t heap_allocation_count();

// Allocations made while an instance is alive.
class AllocationCounter {
 public:
  AllocationCounter() : start_(heap_allocation_count()) {}
  std::size_t count() const { return heap_allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace strider::testing
