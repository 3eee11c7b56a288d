#include "tbots/agent_loop/scheduling.hpp"

#include <sched.h>

#include <cerrno>
#include <system_error>

namespace tbots::agent_loop {

Status apply_scheduling(Scheduling scheduling) {
  if (scheduling == Scheduling::Normal) return ok_status();
  const sched_param parameter{};  // priority 0: the only one SCHED_BATCH has
  if (::sched_setscheduler(0, SCHED_BATCH, &parameter) != 0) {
    return Error{"sched_setscheduler(SCHED_BATCH)", std::system_category().message(errno)};
  }
  return ok_status();
}

const char* to_string(Scheduling scheduling) {
  switch (scheduling) {
    case Scheduling::Normal:
      return "normal";
    case Scheduling::Batch:
      return "batch";
  }
  return "normal";
}

}  // namespace tbots::agent_loop
