#include "io/output_text.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/csv_line.hpp"

namespace lab2road {
namespace {

TEST(CsvField, PlainTextIsUnchanged) {
  EXPECT_EQ(csv_field("edge_1.2-a"), "edge_1.2-a");
  EXPECT_EQ(csv_field(""), "");
}

TEST(CsvField, QuotesWhatWouldBreakARow) {
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(" padded"), "\" padded\"");
}

TEST(CsvField, EveryFieldReadsBackAsWritten) {
  const std::vector<std::string> names = {"a,b\"<x>&", "\"", ",,", "x\r\ny", " a ", "plain", ""};
  std::string line;
  for (const std::string& name : names) {
    if (!line.empty()) line += ',';
    line += csv_field(name);
  }
  EXPECT_EQ(csv_record(line), names) << line;
}

TEST(CsvField, ThePlainReaderSeesTheSameCellsForPlainNames) {
  // The repository's own CSV readers split on commas: names without specials must not change.
  const std::string line = csv_field("edge_7") + "," + csv_field("1.5");  // the cells view into it
  const auto cells = split_csv_line(line);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0], "edge_7");
}

TEST(CsvRecord, ReadsQuotedAndPlainFields) {
  EXPECT_EQ(csv_record("a,\"b,c\",\"d\"\"e\",\r"), (std::vector<std::string>{"a", "b,c", "d\"e", ""}));
  EXPECT_EQ(csv_record(""), (std::vector<std::string>{""}));
}

TEST(XmlAttribute, EscapesMarkupAndQuotes) {
  EXPECT_EQ(xml_attribute("a,b\"<x>&'"), "a,b&quot;&lt;x&gt;&amp;&apos;");
  EXPECT_EQ(xml_attribute("plain_id"), "plain_id");
}

TEST(XmlAttribute, KeepsWhitespaceAsReferencesAndReplacesOtherControls) {
  EXPECT_EQ(xml_attribute("a\tb\nc\rd"), "a&#9;b&#10;c&#13;d");
  EXPECT_EQ(xml_attribute(std::string("a\x01"
                                      "b",
                                      3)),
            "a\xef\xbf\xbd"
            "b");
}

TEST(XmlAttribute, NeverLeavesAQuoteOrAnAngleBracket) {
  std::string all;
  for (int c = 1; c < 128; ++c) all += static_cast<char>(c);
  const std::string escaped = xml_attribute(all);
  EXPECT_EQ(escaped.find_first_of("<>\"'"), std::string::npos) << escaped;
  for (std::size_t i = 0; i < escaped.size(); ++i) {
    if (escaped[i] == '&') {
      EXPECT_NE(escaped.find(';', i), std::string::npos) << "an entity without its ';'";
    }
  }
}

}  // namespace
}  // namespace lab2road
