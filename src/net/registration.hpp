#pragma once
// The registration rule shared by every link (PROTOCOL.md 1.3): a second registration for the same slot
// is Refused from yet another port, so retry only after a silent attempt, keep the FIRST Ok, and treat a
// refusal of a retry as possibly late news (an Ok to an earlier attempt may still be on its way).
#include <cstdint>
#include <optional>
#include <string>

#include "tbots/core/result.hpp"
#include "tbots/net/link.hpp"

namespace tbots::net::detail {

/// Attempts that fit in the total time: ceil(total / retry), at least 1.
inline int registration_attempts(const RegisterTimeouts& timeouts) {
  const auto retry = timeouts.retry.count();
  const auto total = timeouts.total.count();
  if (retry <= 0) return 1;
  const auto n = (total + retry - 1) / retry;
  return n < 1 ? 1 : static_cast<int>(n);
}

/// Runs the attempts. `send_registration()` sends one datagram; `next(attempt)` returns the next packet
/// (with .bytes and .sender) received before that attempt's deadline, or nullopt; `accept(sender)` locks
/// the peer. Returns the accepted (or, failing that, the first refused) reply, or an Error.
template <typename SendFn, typename NextFn, typename AcceptFn>
Result<Datagram> run_registration(const RegisterTimeouts& timeouts, const ReplyClassifier& classify,
                                  LinkCounters& counters, const std::string& server_text,
                                  SendFn&& send_registration, NextFn&& next, AcceptFn&& accept) {
  const int attempts = registration_attempts(timeouts);
  std::optional<Datagram> refused;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    send_registration();
    ++counters.registrations_sent;
    while (auto packet = next(attempt)) {
      switch (classify(packet->bytes)) {
        case ReplyVerdict::Accepted:
          accept(packet->sender);
          return std::move(packet->bytes);
        case ReplyVerdict::Refused:
          if (refused) {
            ++counters.foreign_ignored;
          } else {
            refused = std::move(packet->bytes);
          }
          // Only one registration out: this refusal is the answer to it.
          if (attempt == 0) return std::move(*refused);
          break;
        case ReplyVerdict::NotAReply:
          ++counters.foreign_ignored;
          break;
      }
    }
    // A reply (a refusal) came: another registration would only be refused too.
    if (refused) return std::move(*refused);
  }
  return Error{"registration", "no reply from " + server_text + " within " +
                                   std::to_string(timeouts.total.count()) + " ms (" +
                                   std::to_string(attempts) + " registrations sent)"};
}

}  // namespace tbots::net::detail
