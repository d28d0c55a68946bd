// The text rules every writer of CSV and XML here shares, so that a name from a user's file (a
// vehicle, an edge, a variant) cannot break a row or an attribute.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lab2road {

// One CSV field per RFC 4180: quoted when it holds a comma, a double quote, CR or LF (or starts or
// ends with a space, which readers trim), the quotes inside doubled; otherwise as it is.
std::string csv_field(std::string_view text);

// The fields of one CSV record as csv_field writes them (quotes removed, doubled quotes single).
std::vector<std::string> csv_record(std::string_view line);

// Text for an XML attribute value between double quotes: & < > " ' escaped, tab, LF and CR as
// character references (an attribute keeps them), other control characters (not allowed in XML 1.0)
// replaced by U+FFFD.
std::string xml_attribute(std::string_view text);

}  // namespace lab2road
