#include "app/arguments.hpp"

#include <algorithm>
#include <charconv>

#include "fleet/core/diagnostic.hpp"

namespace fleet::app {

void argumentError(const std::string& option, const std::string& message) {
  throw InputError(Diagnostic{{"fleet", 0, 0}, option, message});
}

std::vector<int> parseIntegers(const std::string& text, std::size_t count,
                               const std::string& option, const std::string& shape) {
  std::vector<int> values;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    int value = 0;
    const char* first = text.data() + begin;
    const char* last = text.data() + end;
    // one leading '+', as strtol takes it (from_chars does not)
    if (last - first >= 2 && first[0] == '+' && first[1] != '+' && first[1] != '-') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc{} || ptr != last || first == last)
      argumentError(option, "expected " + shape + " (integers), got \"" + text + "\"");
    values.push_back(value);
    begin = end + 1;
  }
  if (values.size() != count)
    argumentError(option, "expected " + shape + " (" + std::to_string(count) +
                              " integers), got \"" + text + "\"");
  return values;
}

Cell parseCellArgument(const std::string& text, const std::string& option) {
  const auto v = parseIntegers(text, 2, option, "X,Y");
  return {v[0], v[1]};
}

std::array<Cell, 2> parseRectArgument(const std::string& text, const std::string& option) {
  const auto v = parseIntegers(text, 4, option, "X0,Y0,X1,Y1");
  return {Cell{std::min(v[0], v[2]), std::min(v[1], v[3])},
          Cell{std::max(v[0], v[2]), std::max(v[1], v[3])}};
}

}  // namespace fleet::app
