#include "protocol/file_text.hpp"

#include <fstream>
#include <iterator>

namespace tbots::protocol::detail {

Result<std::string> read_file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"", "cannot open " + path};
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error{"", "cannot read " + path};
  return text;
}

}  // namespace tbots::protocol::detail
