// Verifies core/error.hpp and core/expected.hpp: the stable code strings (CONTRACT: the CLI and the
// server map them to exit codes and HTTP types), the message with its context, innermost first,
// and the subject a viewer highlights; Expected carries a value or an error, never both.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mortar/core/error.hpp"
#include "mortar/core/expected.hpp"

namespace mortar {
namespace {

TEST(Error, EveryCodeHasItsOwnStableName) {
  const std::pair<ErrorCode, const char*> names[] = {
      {ErrorCode::kUsage, "usage"},           {ErrorCode::kBadInput, "bad_input"},
      {ErrorCode::kNotFound, "not_found"},    {ErrorCode::kAmbiguous, "ambiguous"},
      {ErrorCode::kRejected, "rejected"},     {ErrorCode::kInfeasible, "infeasible"},
      {ErrorCode::kUnavailable, "unavailable"}, {ErrorCode::kInternal, "internal"},
  };
  std::set<std::string_view> seen;
  for (const auto& [code, name] : names) {
    EXPECT_EQ(to_string(code), name);
    EXPECT_TRUE(seen.insert(to_string(code)).second) << name << " is used twice";
  }
}

TEST(Error, FullMessageAddsTheContextInnermostFirst) {
  Error e(ErrorCode::kInfeasible, "brick_7 is out of reach");
  EXPECT_EQ(e.full_message(), "brick_7 is out of reach");  // no context, no brackets
  e.with_context("while placing brick_7 on Table_3").with_context("while building the wall");
  EXPECT_EQ(e.code(), ErrorCode::kInfeasible);
  EXPECT_EQ(e.message(), "brick_7 is out of reach");
  ASSERT_EQ(e.context().size(), 2u);
  EXPECT_EQ(e.context().front(), "while placing brick_7 on Table_3");
  EXPECT_EQ(e.full_message(),
            "brick_7 is out of reach (while placing brick_7 on Table_3; while building the wall)");
}

TEST(Error, SubjectNamesTheThingAtFault) {
  Error e(ErrorCode::kNotFound, "there is no Table_9");
  EXPECT_EQ(e.subject(), "");
  EXPECT_EQ(e.about("Table_9").subject(), "Table_9");
  EXPECT_EQ(e.full_message(), "there is no Table_9");  // the subject is not part of the sentence
}

TEST(Expected, HoldsAValueOrAnError) {
  Expected<int> good = 42;
  ASSERT_TRUE(good.has_value());
  EXPECT_EQ(*good, 42);
  Expected<int> bad = Error(ErrorCode::kBadInput, "objects[3].size: must be positive");
  ASSERT_FALSE(bad.has_value());
  EXPECT_FALSE(static_cast<bool>(bad));
  EXPECT_EQ(bad.error().code(), ErrorCode::kBadInput);
  EXPECT_EQ(bad.error().message(), "objects[3].size: must be positive");
}

}  // namespace
}  // namespace mortar
