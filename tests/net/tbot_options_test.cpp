// The tbot command-line parser: defaults, both spellings, host:port, errors that name the argument.
#include "tbots/agent_loop/tbot_options.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <thread>
#include <vector>

#include "tbots/agent_loop/scheduling.hpp"

namespace tbots::agent_loop {
namespace {

using namespace std::chrono_literals;

Result<TbotOptions> parse(std::vector<std::string_view> args) {
  return parse_tbot_options(args);
}

TEST(TbotOptions, Defaults) {
  auto o = parse({});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->host, "127.0.0.1");
  EXPECT_EQ(o->port, 6000);
  EXPECT_EQ(o->pos, 1);
  EXPECT_EQ(o->robname, "tbot1");
  EXPECT_FALSE(o->config_path);
  EXPECT_EQ(o->log_level, LogLevel::Warn);
  EXPECT_EQ(o->timeout, 5000ms);
  EXPECT_EQ(o->end_cycles, 20);
  EXPECT_EQ(o->scheduling, Scheduling::Normal);
  EXPECT_EQ(o->spin, 1000us);
  EXPECT_FALSE(o->help);
}

TEST(TbotOptions, DefaultNameFollowsThePosition) {
  auto o = parse({"--pos", "3"});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->pos, 3);
  EXPECT_EQ(o->robname, "tbot3");
  auto named = parse({"--robname", "r", "--pos", "4"});
  ASSERT_TRUE(named.ok());
  EXPECT_EQ(named->robname, "r");
}

TEST(TbotOptions, EveryLongOption) {
  auto o = parse({"--host", "sim.local", "--port", "6100", "--pos", "0", "--robname", "coop", "--config",
                  "cfg.json", "--log-level", "debug", "--timeout", "300", "--end-cycles", "3", "--sched",
                  "batch", "--spin-us", "0"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->host, "sim.local");
  EXPECT_EQ(o->port, 6100);
  EXPECT_EQ(o->pos, 0);
  EXPECT_EQ(o->robname, "coop");
  EXPECT_EQ(o->config_path, std::optional<std::string>("cfg.json"));
  EXPECT_EQ(o->log_level, LogLevel::Debug);
  EXPECT_EQ(o->timeout, 300ms);
  EXPECT_EQ(o->end_cycles, 3);
  EXPECT_EQ(o->scheduling, Scheduling::Batch);
  EXPECT_EQ(o->spin, 0us);
  auto back = parse({"--sched", "batch", "--sched=normal"});
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->scheduling, Scheduling::Normal);
}

TEST(TbotOptions, OfficialSingleDashSpellings) {
  auto o = parse({"-host", "10.0.0.2", "-port", "6001", "-pos", "5", "-robname", "R5"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->host, "10.0.0.2");
  EXPECT_EQ(o->port, 6001);
  EXPECT_EQ(o->pos, 5);
  EXPECT_EQ(o->robname, "R5");
}

TEST(TbotOptions, HostWithPortAndEqualsForm) {
  auto o = parse({"--host=localhost:6100"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->host, "localhost");
  EXPECT_EQ(o->port, 6100);
  auto later_port_wins = parse({"-host", "h:7000", "--port", "6200"});
  ASSERT_TRUE(later_port_wins.ok());
  EXPECT_EQ(later_port_wins->port, 6200);
  auto later_host_wins = parse({"--port", "6200", "--host", "h:7000"});
  ASSERT_TRUE(later_host_wins.ok());
  EXPECT_EQ(later_host_wins->port, 7000);
}

TEST(TbotOptions, Help) {
  auto o = parse({"--help"});
  ASSERT_TRUE(o.ok());
  EXPECT_TRUE(o->help);
  EXPECT_NE(tbot_usage().find("usage: tbot"), std::string::npos);
}

TEST(TbotOptions, ErrorsNameTheArgument) {
  struct Case {
    std::vector<std::string_view> args;
    std::string_view where;
  };
  const std::vector<Case> cases{
      {{"--bogus"}, "--bogus"},
      {{"stray"}, "stray"},
      {{"--port"}, "--port"},
      {{"--port", "0"}, "--port"},
      {{"--port", "65536"}, "--port"},
      {{"--port", "60x"}, "--port"},
      {{"--pos", "-1"}, "--pos"},
      {{"--pos", ""}, "--pos"},
      {{"--host", ""}, "--host"},
      {{"--host", ":6000"}, "--host"},
      {{"--host", "h:"}, "--host"},
      {{"--host", "h:99999"}, "--host"},
      {{"--robname", ""}, "--robname"},
      {{"--log-level", "verbose"}, "--log-level"},
      {{"--timeout", "0"}, "--timeout"},
      {{"--timeout", "1.5"}, "--timeout"},
      {{"--end-cycles", "0"}, "--end-cycles"},
      {{"--sched", "fifo"}, "--sched"},
      {{"--sched"}, "--sched"},
      {{"--spin-us", "-1"}, "--spin-us"},
      {{"--spin-us", "100001"}, "--spin-us"},
      {{"-config", "x"}, "-config"},  // only the official options have a single-dash spelling
      {{"-timeout", "5"}, "-timeout"},
  };
  for (const auto& c : cases) {
    auto o = parse(c.args);
    ASSERT_FALSE(o.ok()) << c.args.front();
    EXPECT_EQ(o.error().where, c.where) << o.error().message();
    EXPECT_FALSE(o.error().what.empty());
  }
}

// In a thread of its own: the policy is per thread, and the test's other threads keep theirs.
TEST(Scheduling, BatchSetsThePolicyOfTheCallingThread) {
  const int inherited = ::sched_getscheduler(0);
  ASSERT_NE(inherited, SCHED_BATCH) << "the test itself runs as SCHED_BATCH: nothing to see";
  int normal_policy = -1;
  int batch_policy = -1;
  bool normal_applied = false;
  bool batch_applied = false;
  std::thread([&] {
    normal_applied = apply_scheduling(Scheduling::Normal).ok();
    normal_policy = ::sched_getscheduler(0);
    batch_applied = apply_scheduling(Scheduling::Batch).ok();
    batch_policy = ::sched_getscheduler(0);
  }).join();
  EXPECT_TRUE(normal_applied);
  EXPECT_EQ(normal_policy, inherited);  // Normal changes nothing
  ASSERT_TRUE(batch_applied);
  EXPECT_EQ(batch_policy, SCHED_BATCH);
  EXPECT_EQ(::sched_getscheduler(0), inherited);
  EXPECT_STREQ(to_string(Scheduling::Batch), "batch");
  EXPECT_STREQ(to_string(Scheduling::Normal), "normal");
}

TEST(TbotOptions, RegistrationRetryIsBoundedByTheTimeout) {
  EXPECT_EQ(registration_retry(5000ms), 1000ms);
  EXPECT_EQ(registration_retry(300ms), 100ms);
  EXPECT_EQ(registration_retry(1500ms), 500ms);
  EXPECT_EQ(registration_retry(50ms), 50ms);
}

}  // namespace
}  // namespace tbots::agent_loop
