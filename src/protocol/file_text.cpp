#include "protocol/file_text.hpp"

#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>

namespace tbots::protocol::detail {

Result<std::string> read_file_text(const std::string& path) {
  std::error_code ec;
  // An ifstream opens a folder without complaint; reading it then throws (from istreambuf_iterator).
  if (std::filesystem::is_directory(path, ec)) return Error{"", "cannot read " + path + ": a folder, not a file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"", "cannot open " + path};
  try {
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) return Error{"", "cannot read " + path};
    return text;
  } catch (const std::ios_base::failure&) {
    return Error{"", "cannot read " + path};
  }
}

}  // namespace tbots::protocol::detail
