// The allocation counter counts every form of operator new made inside its scope, and nothing
// when the scope does not allocate (the allocation-free tests rely on both).
#include "allocation_counter.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <new>
#include <vector>

namespace strider::testing {
namespace {

TEST(AllocationCounter, NothingAllocatedCountsZero) {
  const AllocationCounter counter;
  int sum = 0;
  for (int i = 0; i < 100; ++i) sum += i;
  EXPECT_EQ(sum, 4950);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(AllocationCounter, ANewExpressionInTheScopeIsCounted) {
  const AllocationCounter counter;
  int* volatile p = new int(3);  // volatile: the allocation cannot be elided
  const std::size_t counted = counter.count();
  delete p;
  EXPECT_EQ(counted, 1u);
}

TEST(AllocationCounter, AVectorAndAUniquePtrAreCounted) {
  const AllocationCounter counter;
  std::vector<double> v(1000, 1.0);
  auto u = std::make_unique<std::vector<double>>(v);
  const std::size_t counted = counter.count();
  EXPECT_EQ(u->size(), 1000u);
  EXPECT_GE(counted, 3u);  // v's buffer, the new vector object, its buffer
}

TEST(AllocationCounter, EveryFormOfOperatorNewIsCounted) {
  constexpr std::align_val_t kAlign{64};
  const AllocationCounter counter;
  void* plain = ::operator new(16);  // calls, not new-expressions: never elided
  void* array = ::operator new[](16);
  void* aligned = ::operator new(16, kAlign);
  void* aligned_array = ::operator new[](16, kAlign);
  void* nothrow = ::operator new(16, std::nothrow);
  void* nothrow_array = ::operator new[](16, std::nothrow);
  void* aligned_nothrow = ::operator new(16, kAlign, std::nothrow);
  const std::size_t counted = counter.count();
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned) % 64, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned_array) % 64, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned_nothrow) % 64, 0u);
  EXPECT_NE(nothrow, nullptr);
  EXPECT_NE(nothrow_array, nullptr);
  ::operator delete(plain);
  ::operator delete[](array);
  ::operator delete(aligned, kAlign);
  ::operator delete[](aligned_array, kAlign);
  ::operator delete(nothrow, std::nothrow);
  ::operator delete[](nothrow_array, std::nothrow);
  ::operator delete(aligned_nothrow, kAlign, std::nothrow);
  EXPECT_EQ(counted, 7u);
}

TEST(AllocationCounter, CountsOnlySinceItsConstruction) {
  auto before = std::make_unique<int>(1);  // outside the scope below
  const AllocationCounter counter;
  EXPECT_EQ(counter.count(), 0u);
  auto inside = std::make_unique<int>(2);
  EXPECT_EQ(counter.count(), 1u);
  EXPECT_EQ(*before + *inside, 3);
}

}  // namespace
}  // namespace strider::testing
