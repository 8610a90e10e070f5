#pragma once
// Counts the calls of the global operator new (every form: plain, array, aligned, nothrow) in a
// test program, so that a test can assert that a code path (a tick, a parse) does not allocate.
// The replacement allocation functions live in allocation_counter.cpp; link the target
// strider::test_allocation_counter (an object library, so each test program gets them exactly
// once). Usage:
//
//   const strider::testing::AllocationCounter counter;
//   engine.tick(input, output);
//   EXPECT_EQ(counter.count(), 0u);

#include <cstddef>

namespace strider::testing {

// Calls of the global operator new since the program started (thread-safe).
std::size_t heap_allocation_count();

// The allocations made since this instance was constructed (by any thread).
class AllocationCounter {
 public:
  AllocationCounter() : start_(heap_allocation_count()) {}
  std::size_t count() const { return heap_allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace strider::testing
