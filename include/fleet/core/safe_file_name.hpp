#pragma once

// Names from input files (world names, robot names) used as file or directory names: never
// followed as paths.

#include <string>

namespace fleet {

/// A file-name-safe form of `name`: bytes outside [A-Za-z0-9._-] become '_', a leading '.'
/// becomes '_', at most 64 bytes are kept, and when any of that changed the name a '-' and
/// the first 8 hex digits of the name's SHA-256 are appended (so `x y` and `x_y` differ).
/// Names that are already safe are returned unchanged; the result is never empty, `.` or `..`.
std::string safeFileName(const std::string& name);

}  // namespace fleet
