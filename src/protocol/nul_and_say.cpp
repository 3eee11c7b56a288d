// strip_nuls and validate_say: the two text rules every side of the link shares (PROTOCOL.md 1.1, 7).
#include <string>

#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {

std::string_view strip_nuls(std::string_view datagram) {
  // The official simulator hands its parser the text up to the first NUL only (PROTOCOL.md 1.1).
  const auto nul = datagram.find('\0');
  return nul == std::string_view::npos ? datagram : datagram.substr(0, nul);
}

Status validate_say(std::string_view text) {
  if (text.size() > MaxSayLength) {
    return Error{"Say", "longer than " + std::to_string(MaxSayLength) + " characters (" +
                            std::to_string(text.size()) + "): the simulator would drop it"};
  }
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7E) {
      return Error{"Say", "not printable ASCII (byte " + std::to_string(byte) + ")"};
    }
  }
  if (text.find("]]>") != std::string_view::npos) {
    return Error{"Say", "contains \"]]>\", which would end the CDATA section early"};
  }
  return ok_status();
}

}  // namespace tbots::protocol
