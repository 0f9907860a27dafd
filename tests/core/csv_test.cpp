#include "fleet/core/csv.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fleet {
namespace {

using Fields = std::vector<std::string>;

TEST(Csv, PlainTextIsAFieldAsIs) {
  EXPECT_EQ(csvField("Jay"), "Jay");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("a b;c'd"), "a b;c'd");
}

TEST(Csv, CommasQuotesAndLineBreaksAreQuoted) {
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField("cr\r"), "\"cr\r\"");
}

TEST(Csv, SplitReadsBackWhatFieldWrote) {
  const Fields fields = {"plain", "a,b", "say \"hi\"", "", "x\ny", "\""};
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csvField(fields[i]);
  EXPECT_EQ(splitCsvLine(line), fields);
}

TEST(Csv, SplitKeepsEmptyFieldsAndRejectsAnUnterminatedQuote) {
  EXPECT_EQ(splitCsvLine(""), (Fields{""}));
  EXPECT_EQ(splitCsvLine(",,"), (Fields{"", "", ""}));
  EXPECT_EQ(splitCsvLine("a,\"b"), std::nullopt);
  EXPECT_EQ(splitCsvLine("\"a\"\"\""), (Fields{"a\""}));
}

}  // namespace
}  // namespace fleet
