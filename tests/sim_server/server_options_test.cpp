#include "tbots/sim_server/server_options.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/temp_dir.hpp"

namespace tbots::sim_server {
namespace {

namespace fs = std::filesystem;

Result<ServerOptions> parse(std::vector<std::string> args) { return parse_server_options(args); }

TEST(ServerOptions, Defaults) {
  const auto o = parse({});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->seed, 1U);
  EXPECT_EQ(o->server.port, 6000);
  EXPECT_EQ(o->server.bind_address, "0.0.0.0");
  EXPECT_EQ(o->server.pacing, Pacing::Realtime);
  EXPECT_EQ(o->server.sync_timeout.count(), 1000);
  EXPECT_EQ(o->server.autostart, 0);
  EXPECT_EQ(o->server.linger, 20);
  EXPECT_EQ(o->server.idle_timeout.count(), 0);
  EXPECT_EQ(o->server.answer_spin.count(), 1000);
  EXPECT_EQ(o->gps_offset, GpsOffsetMode::Seed);
  EXPECT_FALSE(o->rules);
  EXPECT_FALSE(o->lab_file);
  EXPECT_TRUE(o->server.log_path.empty());
}

TEST(ServerOptions, EverythingSpelledOut) {
  const auto o = parse({"--seed", "42", "--lab", "l.xml", "--grid=g.xml", "--param", "p.xml", "--port", "0", "--bind",
                        "127.0.0.1", "--autostart", "5", "--log", "x.log", "--trace", "t.jsonl", "--result", "r.json",
                        "--linger", "3", "--idle-timeout", "500", "--max-wall-time", "9000", "--gps-offset",
                        "official", "--rules", "competitive", "--sync-patience", "0",
                        "--spin-us", "250"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->seed, 42U);
  EXPECT_EQ(o->server.seed, 42U);
  EXPECT_EQ(o->lab_file, "l.xml");
  EXPECT_EQ(o->grid_file, "g.xml");
  EXPECT_EQ(o->param_file, "p.xml");
  EXPECT_EQ(o->server.port, 0);
  EXPECT_EQ(o->server.bind_address, "127.0.0.1");
  EXPECT_EQ(o->server.autostart, 5);
  EXPECT_EQ(o->server.log_path, "x.log");
  EXPECT_EQ(o->server.trace_path, "t.jsonl");
  EXPECT_EQ(o->server.result_path, "r.json");
  EXPECT_EQ(o->server.linger, 3);
  EXPECT_EQ(o->server.idle_timeout.count(), 500);
  EXPECT_EQ(o->server.max_wall_time.count(), 9000);
  EXPECT_EQ(o->server.sync_patience, 0);
  EXPECT_EQ(o->server.answer_spin.count(), 250);
  EXPECT_EQ(o->gps_offset, GpsOffsetMode::Official);
  EXPECT_EQ(o->rules, Rules::Competitive);
}

TEST(ServerOptions, OfficialSingleDashSpellings) {
  const auto o = parse({"-lab", "l.xml", "-grid", "g.xml", "-param", "p.xml", "-port", "6100", "-log", "s.log", "-gps"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->lab_file, "l.xml");
  EXPECT_EQ(o->grid_file, "g.xml");
  EXPECT_EQ(o->param_file, "p.xml");
  EXPECT_EQ(o->server.port, 6100);
  EXPECT_EQ(o->server.log_path, "s.log");
  // Our own options have no single-dash form.
  EXPECT_FALSE(parse({"-seed", "3"}).ok());
  EXPECT_FALSE(parse({"-sync"}).ok());
}

TEST(ServerOptions, SyncTakesAnOptionalTimeout) {
  auto o = parse({"--sync"});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->server.pacing, Pacing::Sync);
  EXPECT_EQ(o->server.sync_timeout.count(), 1000);
  o = parse({"--sync", "250", "--seed", "2"});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->server.sync_timeout.count(), 250);
  EXPECT_EQ(o->seed, 2U);
  o = parse({"--sync=75"});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->server.sync_timeout.count(), 75);
  o = parse({"--sync", "--realtime"});  // the last pacing wins
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->server.pacing, Pacing::Realtime);
  EXPECT_FALSE(parse({"--sync=0"}).ok());
  EXPECT_FALSE(parse({"--sync=abc"}).ok());
}

TEST(ServerOptions, BadInputNamesTheOption) {
  struct Case {
    std::vector<std::string> args;
    std::string where;
  };
  const std::vector<Case> cases{
      {{"--port", "70000"}, "--port"},   {{"--port", "x"}, "--port"},          {{"--seed", "-1"}, "--seed"},
      {{"--bind", "localhost"}, "--bind"}, {{"--bind", "1.2.3"}, "--bind"},    {{"--rules", "coop"}, "--rules"},
      {{"--gps-offset", "zero"}, "--gps-offset"}, {{"--linger", "-2"}, "--linger"}, {{"--lab"}, "--lab"},
      {{"--nonsense"}, "--nonsense"},    {{"stray"}, "stray"},                 {{"--realtime=1"}, "--realtime"},
      {{"--idle-timeout", "1.5"}, "--idle-timeout"}, {{"--measures-loss", "1.5"}, "--measures-loss"},
      {{"--actions-loss=-0.1"}, "--actions-loss"}, {{"--actions-duplicate", "nan"}, "--actions-duplicate"},
      {{"--measures-duplicate", "0,5"}, "--measures-duplicate"}, {{"--actions-delay", "101"}, "--actions-delay"},
      {{"--actions-delay", "2.5"}, "--actions-delay"},
      {{"--spin-us", "100001"}, "--spin-us"},
      {{"--spin-us", "0.5"}, "--spin-us"},
  };
  for (const Case& c : cases) {
    const auto o = parse(c.args);
    ASSERT_FALSE(o.ok()) << c.args[0];
    EXPECT_EQ(o.error().where.rfind(c.where, 0), 0U) << o.error().message();
  }
}

TEST(ServerOptions, NetworkFaultsOverrideFieldByField) {
  const auto o = parse({"--measures-loss", "0.1", "--measures-duplicate=0.2", "--actions-loss", "0.3",
                        "--actions-duplicate", "0.4", "--actions-delay", "3", "--actions-loss", "0.35"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  NetworkFaults f;
  f.actions_delay = 9;
  for (const auto& apply : o->fault_overrides) apply(f);
  EXPECT_EQ(f.measures_loss, 0.1);
  EXPECT_EQ(f.measures_duplicate, 0.2);
  EXPECT_EQ(f.actions_loss, 0.35);  // the last one given wins
  EXPECT_EQ(f.actions_duplicate, 0.4);
  EXPECT_EQ(f.actions_delay, 3);
  EXPECT_TRUE(parse({}).value().fault_overrides.empty());
}

TEST(ServerOptions, Help) {
  const auto o = parse({"--help"});
  ASSERT_TRUE(o.ok());
  EXPECT_TRUE(o->help);
  EXPECT_NE(usage_text().find("--sync [TIMEOUT_MS]"), std::string::npos);
  for (const char* option : {"--measures-loss", "--measures-duplicate", "--actions-loss", "--actions-duplicate",
                             "--actions-delay"}) {
    EXPECT_NE(usage_text().find(option), std::string::npos) << option;
  }
}

using LoadWorldSetup = test::TempDirTest;

TEST_F(LoadWorldSetup, DefaultMazeWithoutPaths) {
  const auto o = parse({});
  ASSERT_TRUE(o.ok());
  const auto s = load_world_setup(*o, TBOTS_CONFIG_DIR);
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_FALSE(s->grid.positions.empty());
  EXPECT_FALSE(s->parameters.lab);  // the built-in maze is not named in the Reply
  EXPECT_FALSE(s->parameters.grid);
  EXPECT_EQ(s->parameters.n_requests_per_cycle, 4);  // V22 defaults
  EXPECT_EQ(s->parameters.n_beacons, static_cast<int>(s->lab.beacons.size()));
  EXPECT_FALSE(s->world_options.gps_offset);
}

TEST_F(LoadWorldSetup, ParamFileFirstThenSwitchesThenLabAndGrid) {
  const std::string lab = std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-lab.xml";
  const std::string grid2 = write("grid2.xml", "<Grid><Position X=\"1\" Y=\"1\"/><Position X=\"2\" Y=\"2\"/></Grid>");
  const std::string grid3 =
      write("grid3.xml", "<Grid><Position X=\"1\" Y=\"1\"/><Position X=\"2\" Y=\"2\"/><Position X=\"3\" Y=\"3\"/></Grid>");
  const std::string param = write("p.xml", "<Parameters SimTime=\"40\" Lab=\"" + lab + "\" Grid=\"" + grid2 + "\"/>");

  auto o = parse({"--param", param, "--rules", "competitive", "--gps-offset", "official"});
  ASSERT_TRUE(o.ok());
  auto s = load_world_setup(*o, "/nonexistent-config");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(s->parameters.sim_time, 40);
  EXPECT_EQ(s->parameters.rules, Rules::Competitive);
  EXPECT_EQ(s->grid.positions.size(), 2U);  // the param file's Grid=
  EXPECT_EQ(s->parameters.lab, lab);
  EXPECT_EQ(s->parameters.grid, grid2);
  ASSERT_TRUE(s->world_options.gps_offset);
  EXPECT_EQ(s->world_options.gps_offset->x, sim::OfficialGpsOffset.x);

  o = parse({"--param", param, "--grid", grid3});  // the command line wins over the param file
  ASSERT_TRUE(o.ok());
  s = load_world_setup(*o, "/nonexistent-config");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(s->grid.positions.size(), 3U);
  EXPECT_EQ(s->parameters.grid, grid3);
}

TEST_F(LoadWorldSetup, FaultOptionsOverrideTheParamFileAttribute) {
  const std::string param = write("faults.xml", "<Parameters MeasuresLoss=\"0.5\" ActionsDelay=\"2\"/>");
  auto o = parse({"--param", param, "--actions-delay", "4", "--actions-duplicate", "0.25"});
  ASSERT_TRUE(o.ok());
  const auto s = load_world_setup(*o, TBOTS_CONFIG_DIR);
  ASSERT_TRUE(s.ok()) << s.error().message();
  const NetworkFaults& f = s->parameters.network_faults;
  EXPECT_EQ(f.measures_loss, 0.5);       // the file's, not overridden
  EXPECT_EQ(f.actions_delay, 4);         // the option wins
  EXPECT_EQ(f.actions_duplicate, 0.25);  // the option alone
  EXPECT_EQ(f.actions_loss, 0.0);
}

TEST_F(LoadWorldSetup, BadFilesGiveFileLineElementAttribute) {
  const std::string bad_grid = write("bad_grid.xml", "<Grid>\n<Position X=\"1\" Y=\"oops\"/>\n</Grid>\n");
  auto o = parse({"--grid", bad_grid});
  ASSERT_TRUE(o.ok());
  auto s = load_world_setup(*o, TBOTS_CONFIG_DIR);
  ASSERT_FALSE(s.ok());
  const std::string msg = s.error().message();
  EXPECT_EQ(msg.rfind(bad_grid + ":2:", 0), 0U) << msg;
  EXPECT_NE(msg.find("@Y"), std::string::npos) << msg;

  o = parse({"--lab", (dir_ / "missing.xml").string()});
  ASSERT_TRUE(o.ok());
  s = load_world_setup(*o, TBOTS_CONFIG_DIR);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("missing.xml"), std::string::npos);

  const std::string bad_param = write("bad_param.xml", "<Parameters SimTime=\"-5\"/>");
  o = parse({"--param", bad_param});
  ASSERT_TRUE(o.ok());
  s = load_world_setup(*o, TBOTS_CONFIG_DIR);
  EXPECT_FALSE(s.ok());
}

TEST(SimServerConfig, TheAnswerSpinIsAtMostATenthOfASecond) {
  SimServerConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.answer_spin = std::chrono::microseconds(0);
  EXPECT_TRUE(c.validate().ok());
  c.answer_spin = std::chrono::milliseconds(100);
  EXPECT_TRUE(c.validate().ok());
  c.answer_spin = std::chrono::microseconds(100'001);
  ASSERT_FALSE(c.validate().ok());
  EXPECT_EQ(c.validate().error().where, "answer_spin");
  c.answer_spin = std::chrono::microseconds(-1);
  EXPECT_FALSE(c.validate().ok());
}

}  // namespace
}  // namespace tbots::sim_server
