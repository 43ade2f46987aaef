// Whole-file text output that readers never see half-written.
#pragma once
#include <string>

namespace sphlua {

// Writes `text` to `<path>.tmp.<pid>` and renames it over `path` (atomic on
// POSIX within one file system), so a reader sees the old or the new file,
// never a torn one. Throws std::runtime_error naming the path on failure.
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace sphlua
