#pragma once

// CSV fields per RFC 4180, as every CSV output of Fleet writes and reads them (results.csv,
// timings.csv, trace.csv).

#include <optional>
#include <string>
#include <vector>

namespace fleet {

/// One CSV field: `text` as is, or quoted (`"` doubled) when it holds a comma, a quote, a CR
/// or a LF.
std::string csvField(const std::string& text);
/// Splits one CSV line (RFC 4180 quoting); nullopt for an unterminated quote.
std::optional<std::vector<std::string>> splitCsvLine(const std::string& line);

}  // namespace fleet
