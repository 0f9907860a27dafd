#pragma once

// Parsing of command-line values such as `X,Y` and `X0,Y0,X1,Y1`; errors are InputErrors
// naming the option.

#include <array>
#include <string>
#include <vector>

#include "fleet/core/cell.hpp"

namespace fleet::app {

/// Parses `count` comma-separated integers for `option`; throws InputError naming the option.
std::vector<int> parseIntegers(const std::string& text, std::size_t count,
                               const std::string& option, const std::string& shape);
/// Parses `X,Y` given to `option`.
Cell parseCellArgument(const std::string& text, const std::string& option);
/// Parses an inclusive rectangle `X0,Y0,X1,Y1` given to `option` (corners in either order).
std::array<Cell, 2> parseRectArgument(const std::string& text, const std::string& option);
/// Throws an InputError `option: message` (no file position: it is a command-line argument).
[[noreturn]] void argumentError(const std::string& option, const std::string& message);

}  // namespace fleet::app
