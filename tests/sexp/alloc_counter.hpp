#pragma once
// Counts calls of the global operator new in the binary that links alloc_counter.cpp (tests and
// benchmarks that prove a code path does not allocate).

#include <cstddef>

namespace strider::testing {

std::size_t allocation_count();

}  // namespace strider::testing
