// kanegen runtime: whole files or nothing: text written to a temporary file beside the target and
// renamed over it, so a failed run never leaves a partial file.
#pragma once

#include <string>

namespace kanegen {

// throws std::runtime_error "path: cannot write" (the temporary file is removed)
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace kanegen
