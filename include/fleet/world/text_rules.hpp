#pragma once

// Rules for the text of a world: every string is valid UTF-8, and names (of the world and of
// robots) are short, printable and never a path.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace fleet {

/// The byte offset of the first invalid UTF-8 sequence in `text` (overlong forms, surrogates
/// and code points above U+10FFFF are invalid), or nothing when all of it is valid.
std::optional<std::size_t> invalidUtf8At(std::string_view text);

/// The number of code points of valid UTF-8 `text`.
std::size_t codePointCount(std::string_view text);

/// Why `name` cannot name a world or a robot (empty, longer than limits::kMaxNameLength
/// characters, a control character U+0000-U+001F or U+007F), or nothing when it can.
std::optional<std::string> nameProblem(std::string_view name);

/// Why `name` cannot name a world (nameProblem, or a '/' or '\', or "." or ".."), or nothing.
std::optional<std::string> worldNameProblem(std::string_view name);

}  // namespace fleet
