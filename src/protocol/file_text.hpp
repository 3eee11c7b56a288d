#pragma once
// Whole-file reading for the loaders (untrusted input: failure is an Error, not an exception).
#include <string>

#include "tbots/core/result.hpp"

namespace tbots::protocol::detail {

/// The bytes of the file at path, or Error{path, "cannot open FILE"}.
Result<std::string> read_file_text(const std::string& path);

}  // namespace tbots::protocol::detail
