#include <gtest/gtest.h>

#include <filesystem>

#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots::protocol {
namespace {

TEST(ParametersFile, SubsetOverlaysTheBase) {
  SimParameters base;
  base.sim_time = 999;
  const auto p = parse_parameters(R"(<Parameters SimTime="40"/>)", "p.xml", base);
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->sim_time, 40);
  EXPECT_EQ(p->cycle_time, base.cycle_time);
  EXPECT_EQ(p->n_requests_per_cycle, 4);
}

TEST(ParametersFile, OfficialSpellings) {
  auto p =
      parse_parameters(R"(<Parameters NRequestsPerCycle="2" collisionLatency="3" GPS="Off" BeaconSensor="On"
      CompassSensor="Off" ObstacleRequestable="Off" BeaconAperture="1.5708" Lab="a.xml" Grid="b.xml"/>)",
                       "p.xml", SimParameters{});
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->n_requests_per_cycle, 2);
  EXPECT_EQ(p->collision_latency, 3);
  EXPECT_FALSE(p->gps);
  EXPECT_EQ(p->beacon_sensor, true);
  EXPECT_EQ(p->compass_sensor, false);
  EXPECT_FALSE(p->obstacle_requestable);
  EXPECT_EQ(p->beacon_aperture, 1.5708);
  EXPECT_EQ(p->lab, "a.xml");
  EXPECT_EQ(p->grid, "b.xml");
  p = parse_parameters(R"(<Parameters CollisionLatency="5"/>)", "p.xml", SimParameters{});
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->collision_latency, 5);
}

TEST(ParametersFile, Extensions) {
  const auto p = parse_parameters(R"(<Parameters Rules="Competitive" BeaconRange="1e10" MessageLoss="0.25"
      MessageLatency="2" MessageBytesPerCycle="40"/>)",
                                  "p.xml", SimParameters{});
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->rules, Rules::Competitive);
  EXPECT_EQ(p->beacon_range, 1e10);
  EXPECT_EQ(p->message_loss, 0.25);
  EXPECT_EQ(p->message_latency, 2);
  EXPECT_EQ(p->message_bytes_per_cycle, 40);
  EXPECT_FALSE(p->network_faults.any());
}

TEST(ParametersFile, NetworkFaults) {
  const auto p = parse_parameters(R"(<Parameters MeasuresLoss="0.1" MeasuresDuplicate="0.2" ActionsLoss="0.3"
      ActionsDuplicate="0.4" ActionsDelay="3"/>)",
                                  "p.xml", SimParameters{});
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->network_faults.measures_loss, 0.1);
  EXPECT_EQ(p->network_faults.measures_duplicate, 0.2);
  EXPECT_EQ(p->network_faults.actions_loss, 0.3);
  EXPECT_EQ(p->network_faults.actions_duplicate, 0.4);
  EXPECT_EQ(p->network_faults.actions_delay, 3);
  // Never written into a Reply: its bytes stay the official ones.
  EXPECT_EQ(encode_reply(Reply{ReplyStatus::Ok, *p}).find("Measures"), std::string::npos);
}

TEST(ParametersFile, Errors) {
  struct Case {
    const char* text;
    const char* where;
    const char* what;
  };
  for (const Case& c : {
           Case{"<Parameters\n SimTime=\"abc\"/>", "p.xml:1: Parameters@SimTime", "not an integer: 'abc'"},
           Case{"\n<Parameters GPSLinNoise=\"0,5\"/>", "p.xml:2: Parameters@GPSLinNoise",
                "not a number: '0,5'"},
           Case{"<Parameters GPS=\"Yes\"/>", "p.xml:1: Parameters@GPS", "expected On or Off, got 'Yes'"},
           Case{"<Parameters RequestsPerCycle=\"4\"/>", "p.xml:1: Parameters@RequestsPerCycle",
                "unknown attribute (did you mean NRequestsPerCycle?)"},
           Case{"<Parameters Foo=\"1\"/>", "p.xml:1: Parameters@Foo", "unknown attribute"},
           Case{"<Parameters collisionLatency=\"1\" CollisionLatency=\"2\"/>",
                "p.xml:1: Parameters@CollisionLatency", "given twice (also as collisionLatency)"},
           Case{"<Parameters Rules=\"Coop\"/>", "p.xml:1: Parameters@Rules",
                "expected Cooperative or Competitive, got 'Coop'"},
           Case{"<Parameters MessageLoss=\"2\"/>", "p.xml:1: Parameters@MessageLoss", "must be in [0, 1]"},
           Case{"<Parameters BeaconLatency=\"-1\"/>", "p.xml:1: Parameters@BeaconLatency",
                "must be in [0, 100]"},
           Case{"<Parameters\n\n MeasuresLoss=\"1.5\"/>", "p.xml:1: Parameters@MeasuresLoss", "must be in [0, 1]"},
           Case{"<Parameters ActionsLoss=\"often\"/>", "p.xml:1: Parameters@ActionsLoss", "not a number: 'often'"},
           Case{"<Parameters ActionsDelay=\"101\"/>", "p.xml:1: Parameters@ActionsDelay", "must be in [0, 100]"},
           Case{"<Parameters ActionsDelay=\"1.5\"/>", "p.xml:1: Parameters@ActionsDelay", "not an integer: '1.5'"},
           Case{"<Parameters MeasuresDuplicate=\"\"/>", "p.xml:1: Parameters@MeasuresDuplicate",
                "not a number: ''"},
           Case{"<Lab/>", "p.xml:1: Lab", "the root element must be Parameters, not 'Lab'"},
       }) {
    const auto p = parse_parameters(c.text, "p.xml", SimParameters{});
    ASSERT_FALSE(p.ok()) << c.text;
    EXPECT_EQ(p.error().where, c.where) << c.text;
    EXPECT_EQ(p.error().what, c.what) << c.text;
  }
  EXPECT_EQ(load_parameters("/nonexistent/p.xml", SimParameters{}).error().message(),
            "cannot open /nonexistent/p.xml");
}

TEST(ParametersFile, ProjectV22FileEqualsTheBuiltInDefaults) {
  const std::filesystem::path file = std::filesystem::path(TBOTS_CONFIG_DIR) / "params-v22.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  SimParameters competitive;
  competitive.sim_time = 1;
  competitive.gps = false;
  competitive.n_requests_per_cycle = 0;
  const auto p = load_parameters(file.string(), competitive);
  ASSERT_TRUE(p.ok()) << p.error().message();
  const SimParameters v22;
  EXPECT_EQ(p->sim_time, v22.sim_time);
  EXPECT_EQ(p->gps, v22.gps);
  EXPECT_EQ(p->n_requests_per_cycle, v22.n_requests_per_cycle);
  EXPECT_EQ(p->compass_latency, v22.compass_latency);
  EXPECT_EQ(p->beacon_aperture, v22.beacon_aperture);
}

}  // namespace
}  // namespace tbots::protocol
