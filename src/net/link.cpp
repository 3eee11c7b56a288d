#include "tbots/net/link.hpp"

namespace tbots::net {

Status RegisterTimeouts::validate() const {
  if (retry.count() <= 0) return Error{"retry timeout", "must be positive"};
  if (total.count() <= 0) return Error{"total timeout", "must be positive"};
  if (retry > total) return Error{"retry timeout", "must not exceed the total timeout"};
  return ok_status();
}

}  // namespace tbots::net
