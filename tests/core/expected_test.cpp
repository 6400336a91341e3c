// Verifies Expected<T> and Status: a value or an error, never both, moved out without copies,
// and the error's words and code kept as they were made.
#include "mortar/core/expected.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace mortar {
namespace {

Expected<int> half_of(int n) {
  if (n % 2 != 0) return Error(ErrorCode::kBadInput, std::to_string(n) + " is odd.");
  return n / 2;
}

TEST(Expected, HoldsTheValueWhenThereIsOne) {
  const auto h = half_of(10);
  ASSERT_TRUE(h.has_value());
  EXPECT_TRUE(static_cast<bool>(h));
  EXPECT_EQ(*h, 5);
  EXPECT_EQ(h.value(), 5);
}

TEST(Expected, HoldsTheErrorWithItsCodeAndWords) {
  const auto h = half_of(7);
  ASSERT_FALSE(h.has_value());
  EXPECT_FALSE(static_cast<bool>(h));
  EXPECT_EQ(h.error().code(), ErrorCode::kBadInput);
  EXPECT_EQ(h.error().message(), "7 is odd.");
}

TEST(Expected, AMoveOnlyValueComesOutByMove) {
  Expected<std::unique_ptr<int>> e(std::make_unique<int>(42));
  ASSERT_TRUE(e);
  std::unique_ptr<int> p = std::move(e).value();
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(*p, 42);
}

TEST(Expected, ArrowReachesTheValuesMembers) {
  Expected<std::string> s(std::string("brick"));
  EXPECT_EQ(s->size(), 5u);
  s->append("s");
  EXPECT_EQ(*s, "bricks");
}

TEST(Status, OkOrAnError) {
  const Status ok = Ok{};
  EXPECT_TRUE(ok);
  const Status bad = Error(ErrorCode::kInfeasible, "It does not fit.");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code(), ErrorCode::kInfeasible);
  EXPECT_EQ(bad.error().message(), "It does not fit.");
}

}  // namespace
}  // namespace mortar
