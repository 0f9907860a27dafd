#pragma once

// The version of the JSON documents Fleet writes; docs/outputs.md describes them field by
// field.

namespace fleet {

/// `schema_version`, the first key of every JSON document Fleet writes (summary.json,
/// paths.json, coordination.json, schedule.json, timings.json, manifest.json, `fleet plan
/// --json`, best.json, sweep.json). Bump it (and docs/outputs.md) when a key is removed or
/// renamed or a value changes type, unit or meaning, so that a reader of the old layout would
/// misread the new one; adding a key, or a value a reader already had to expect, does not.
inline constexpr int kOutputSchemaVersion = 1;

}  // namespace fleet
