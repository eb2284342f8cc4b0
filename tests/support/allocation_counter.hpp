#pragma once
/// Counts calls to the global operator new in this test process, so that a test can assert that
/// a real-time path (update(), a loop iteration) performs no heap allocation:
///
///   AllocationCounter counter;
///   controller.update(input);
///   EXPECT_EQ(counter.allocations(), 0);

#include <cstddef>

namespace seaforce::testing {

/// Total number of operator new calls since the process started.
std::size_t allocation_count() noexcept;

class AllocationCounter {
 public:
  AllocationCounter() noexcept : start_(allocation_count()) {}
  [[nodiscard]] std::size_t allocations() const noexcept { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace seaforce::testing
