// Verifies the one diagnostics type: errors and warnings with the field or object they are about,
// ok() true with warnings only, the lines a user reads ("file:field: message").
#include <gtest/gtest.h>

#include "mortar/core/diagnostics.hpp"

namespace mortar {
namespace {

TEST(Diagnostics, ErrorsAndWarningsWithWhatTheyAreAbout) {
  Diagnostics d;
  EXPECT_TRUE(d.ok());
  d.warn("settings.program_name", "the program is called 'p_9lives'");
  EXPECT_TRUE(d.ok());
  EXPECT_FALSE(d.empty());
  d.add("objects[3].size", "must be a list of 3 numbers");
  EXPECT_FALSE(d.ok());
  EXPECT_EQ(d.errors(), std::vector<std::string>{"must be a list of 3 numbers"});
  EXPECT_EQ(d.warnings(), std::vector<std::string>{"the program is called 'p_9lives'"});
  ASSERT_EQ(d.items().size(), 2u);
  EXPECT_EQ(d.items()[0].severity, Diagnostic::Severity::kWarning);
  EXPECT_EQ(to_string(d.items()[1].severity), "error");
  EXPECT_EQ(d.lines("scene.json")[1], "scene.json:objects[3].size: must be a list of 3 numbers");
}

}  // namespace
}  // namespace mortar
