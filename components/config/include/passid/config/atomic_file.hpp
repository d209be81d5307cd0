// Writes a result file whole or not at all: a reader never finds it cut short or empty.
#pragma once

#include <string>

namespace passid::config {

/// Writes `text` to `path` through a temporary file beside it (flushed, fsync'ed, renamed over
/// `path`). On any failure (a full disk, a missing folder) the temporary file is removed, `path`
/// is left as it was, and std::runtime_error names the path and the system's reason.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace passid::config
