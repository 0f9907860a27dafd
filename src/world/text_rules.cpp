#include "fleet/world/text_rules.hpp"

#include "fleet/world/limits.hpp"

namespace fleet {

std::optional<std::size_t> invalidUtf8At(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    if (b < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    char32_t cp = 0;
    char32_t least = 0;
    if ((b & 0xe0) == 0xc0) {
      length = 2, cp = b & 0x1f, least = 0x80;
    } else if ((b & 0xf0) == 0xe0) {
      length = 3, cp = b & 0x0f, least = 0x800;
    } else if ((b & 0xf8) == 0xf0) {
      length = 4, cp = b & 0x07, least = 0x10000;
    } else {
      return i;  // a continuation byte or 0xf8..0xff where a sequence should start
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xc0) != 0x80) return i;
      cp = (cp << 6) | (byte(i + k) & 0x3f);
    }
    if (cp < least || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return i;
    i += length;
  }
  return std::nullopt;
}

std::size_t codePointCount(std::string_view text) {
  std::size_t n = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xc0) != 0x80) ++n;
  return n;
}

std::optional<std::string> nameProblem(std::string_view name) {
  if (name.empty()) return "must not be empty";
  if (invalidUtf8At(name)) return "is not valid UTF-8";
  if (codePointCount(name) > limits::kMaxNameLength)
    return "is " + std::to_string(codePointCount(name)) + " characters long, longer than " +
           std::to_string(limits::kMaxNameLength) + " characters";
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return "must not contain control characters";
  return std::nullopt;
}

std::optional<std::string> worldNameProblem(std::string_view name) {
  if (std::optional<std::string> problem = nameProblem(name)) return problem;
  if (name.find('/') != std::string_view::npos || name.find('\\') != std::string_view::npos)
    return "must not contain '/' or '\\' (the name names output files and directories)";
  if (name == "." || name == "..")
    return "must not be \".\" or \"..\" (the name names output files and directories)";
  return std::nullopt;
}

}  // namespace fleet
