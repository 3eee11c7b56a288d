#include <gtest/gtest.h>

#include <filesystem>

#include "support/temp_dir.hpp"
#include "tbots_compete/options.hpp"
#include "tbots_compete/pairing.hpp"
#include "tbots_compete/runner.hpp"
#include "tbots_compete/stats.hpp"
#include "tbots_compete/summary.hpp"

namespace tbots::compete {
namespace {

namespace fs = std::filesystem;

// ---- pairing ----

TEST(Pairing, GridNamesForTheContestSpellings) {
  EXPECT_EQ(grid_names_for("CiberRTSS08_Leg1Lab.xml"),
            (std::vector<std::string>{"CiberRTSS08_Leg1Grid.xml", "CiberRTSS08_Leg1Grd.xml"}));
  EXPECT_EQ(grid_names_for("Ciber2011-final-lab.xml"),
            (std::vector<std::string>{"Ciber2011-final-grid.xml", "Ciber2011-final-grd.xml"}));
  EXPECT_EQ(grid_names_for("MAZE_LAB.XML"), (std::vector<std::string>{"MAZE_GRID.XML", "MAZE_GRD.XML"}));
  EXPECT_TRUE(grid_names_for("maze.xml").empty());
  EXPECT_TRUE(grid_names_for("Leg1Lab.txt").empty());
}

TEST(Pairing, MazeNames) {
  EXPECT_EQ(maze_name("CiberRTSS08_Leg1Lab.xml"), "CiberRTSS08_Leg1");
  EXPECT_EQ(maze_name("Ciber2011-final-lab.xml"), "Ciber2011-final");
  EXPECT_EQ(maze_name("Ciber2010_Lab.xml"), "Ciber2010");
  EXPECT_EQ(maze_name("tbots-default-lab.xml"), "tbots-default");
  EXPECT_EQ(maze_name("lab-small.xml"), "small");
  EXPECT_EQ(maze_name("a-lab-b.xml"), "a_b");
  EXPECT_EQ(maze_name("lab.xml"), "");
}

TEST(Pairing, PairsAFolderListing) {
  const FolderPairs p =
      pair_file_names({"CiberRTSS08_Leg2Grid.xml", "CiberRTSS08_Leg1Lab.xml", "README.md",
                       "CiberRTSS08_Leg1Grid.xml", "CiberRTSS08_Leg2Lab.xml", "Ciber2011-m1-lab.xml",
                       "Ciber2011-m1-grd.xml", "lonely-lab.xml", "orphan-grid.xml", "params.xml"});
  ASSERT_EQ(p.pairs.size(), 3U);
  EXPECT_EQ(p.pairs[0].lab, "Ciber2011-m1-lab.xml");
  EXPECT_EQ(p.pairs[0].grid, "Ciber2011-m1-grd.xml");
  EXPECT_EQ(p.pairs[1].lab, "CiberRTSS08_Leg1Lab.xml");
  EXPECT_EQ(p.pairs[1].grid, "CiberRTSS08_Leg1Grid.xml");
  EXPECT_EQ(p.pairs[2].lab, "CiberRTSS08_Leg2Lab.xml");
  EXPECT_EQ(p.pairs[2].grid, "CiberRTSS08_Leg2Grid.xml");
  EXPECT_EQ(p.unpaired, (std::vector<std::string>{"lonely-lab.xml", "orphan-grid.xml", "params.xml"}));
}

TEST(Pairing, PairsFileLinesCommentsAndErrors) {
  const auto ok = parse_pairs_file(
      "# mazes\nleg1/Lab.xml leg1/Grid.xml\n\n/abs/l.xml /abs/g.xml  named # x\n", "p.txt", "/base");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  ASSERT_EQ(ok->size(), 2U);
  EXPECT_EQ((*ok)[0], (MazeFiles{"leg1", "/base/leg1/Lab.xml", "/base/leg1/Grid.xml"}));
  EXPECT_EQ((*ok)[1], (MazeFiles{"named", "/abs/l.xml", "/abs/g.xml"}));
  const auto bad = parse_pairs_file("a.xml b.xml\nonly-one.xml\n", "p.txt", "");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "p.txt:2");
}

using TempDir = test::TempDirTest;

using CollectMazes = TempDir;

TEST_F(CollectMazes, FoldersRecursivelyExplicitPairsAndPairsFiles) {
  write("a/Leg1Lab.xml", "<Lab/>");
  write("a/Leg1Grid.xml", "<Grid/>");
  write("a/b/x-lab.xml", "<Lab/>");
  write("a/b/x-grd.xml", "<Grid/>");
  write("a/b/stray-lab.xml", "<Lab/>");
  write("pairs.txt", "a/Leg1Lab.xml a/Leg1Grid.xml\n");
  std::vector<std::string> warnings;
  const auto m = collect_mazes({(dir_ / "a").string(), (dir_ / "a/b/x-lab.xml").string(),
                                (dir_ / "a/b/x-grd.xml").string(), (dir_ / "pairs.txt").string()},
                               warnings);
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(m->size(), 4U);
  EXPECT_EQ((*m)[0].name, "Leg1");
  EXPECT_EQ((*m)[1].name, "x");
  EXPECT_EQ((*m)[2].name, "x-2");  // the same maze given twice gets a unique folder
  EXPECT_EQ((*m)[3].name, "Leg1-2");
  EXPECT_EQ(fs::path((*m)[3].grid), (dir_ / "a/Leg1Grid.xml").lexically_normal());
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_NE(warnings[0].find("stray-lab.xml"), std::string::npos);

  std::vector<std::string> w2;
  EXPECT_FALSE(collect_mazes({(dir_ / "a/Leg1Lab.xml").string()}, w2).ok());  // lab without its grid
  EXPECT_FALSE(collect_mazes({(dir_ / "missing").string()}, w2).ok());
  write("empty/readme.txt", "x");
  EXPECT_FALSE(collect_mazes({(dir_ / "empty").string()}, w2).ok());
}

// ---- options ----

TEST(Seeds, CountRangeAndList) {
  EXPECT_EQ(*parse_seeds("3"), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(*parse_seeds("5-7"), (std::vector<std::uint64_t>{5, 6, 7}));
  EXPECT_EQ(*parse_seeds("5..7"), (std::vector<std::uint64_t>{5, 6, 7}));
  EXPECT_EQ(*parse_seeds("9,2,4-5,2"), (std::vector<std::uint64_t>{9, 2, 4, 5}));
  EXPECT_EQ(*parse_seeds("0-1"), (std::vector<std::uint64_t>{0, 1}));
  for (const char* bad : {"", "0", "x", "7-5", "1,,2", "1-", "-3", "1..", "99999999999"}) {
    EXPECT_FALSE(parse_seeds(bad).ok()) << bad;
  }
}

TEST(Options, ParsesTheCommandLine) {
  const auto o =
      parse_compete_options({"a.xml", "b.xml", "--seeds", "1-4", "-j", "3", "--robots=3", "--param", "p.xml",
                             "--tbot-arg", "--log-level", "--tbot-arg", "info", "--no-render", "-j2"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->inputs, (std::vector<std::string>{"a.xml", "b.xml"}));
  EXPECT_EQ(o->seeds.size(), 4U);
  EXPECT_EQ(o->jobs, 2);
  EXPECT_EQ(o->robots, 3);
  EXPECT_EQ(o->param_file, "p.xml");
  EXPECT_EQ(o->tbot_args, (std::vector<std::string>{"--log-level", "info"}));
  EXPECT_FALSE(o->render);
  EXPECT_TRUE(parse_compete_options({"--summarize", "runs/x"}).ok());
  EXPECT_FALSE(parse_compete_options({}).ok());
  EXPECT_FALSE(parse_compete_options({"a", "--robots", "0"}).ok());
  EXPECT_FALSE(parse_compete_options({"a", "--bogus"}).ok());
  EXPECT_FALSE(parse_compete_options({"a", "--seeds"}).ok());
}

// ---- statistics ----

TEST(Stats, MedianPercentileMeanRatio) {
  EXPECT_EQ(median({}), std::nullopt);
  EXPECT_EQ(median({7}), 7.0);
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  // Linear interpolation: h = (n - 1) * 0.9.
  EXPECT_DOUBLE_EQ(*percentile({10, 20, 30, 40, 50, 60, 70, 80, 90, 100}, 90), 91.0);
  EXPECT_DOUBLE_EQ(*percentile({1, 2}, 90), 1.9);
  EXPECT_DOUBLE_EQ(*percentile({5}, 90), 5.0);
  EXPECT_DOUBLE_EQ(*percentile({3, 1, 2}, 0), 1.0);
  EXPECT_DOUBLE_EQ(*percentile({3, 1, 2}, 100), 3.0);
  EXPECT_EQ(mean({}), std::nullopt);
  EXPECT_DOUBLE_EQ(*mean({1, 2, 6}), 3.0);
  EXPECT_DOUBLE_EQ(*ratio(300.0, 150.0), 2.0);
  EXPECT_EQ(ratio(std::nullopt, 150.0), std::nullopt);
  EXPECT_EQ(ratio(300.0, 0.0), std::nullopt);
}

// ---- summary ----

MatchRecord ok_record(const std::string& maze, std::uint64_t seed, std::optional<Tick> all_in, int in,
                      long coll) {
  MatchRecord r;
  r.maze = maze;
  r.seed = seed;
  r.robots = 5;
  r.status = MatchStatus::Ok;
  r.has_result = true;
  r.all_in = all_in.has_value();
  r.all_in_cycle = all_in;
  r.robots_in = in;
  r.collisions = coll;
  r.score = 100 * in;
  r.folder = maze + "/" + std::to_string(seed);
  r.has_picture = true;
  r.has_replay = true;
  return r;
}

TEST(Summary, PerMazeFiguresCountErrorsAsFailures) {
  std::vector<MatchRecord> rs{ok_record("A", 1, 300, 5, 2), ok_record("A", 2, 500, 5, 0),
                              ok_record("A", 3, std::nullopt, 3, 4), ok_record("B", 1, 800, 5, 1)};
  MatchRecord timeout;
  timeout.maze = "A";
  timeout.seed = 4;
  timeout.status = MatchStatus::Timeout;
  timeout.message = "killed after 300 s";
  rs.push_back(timeout);
  const auto s = summarize(rs, OracleTable{{"A", 200}, {"B", std::nullopt}});
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[0].maze, "A");
  EXPECT_EQ(s[0].matches, 4);
  EXPECT_EQ(s[0].errors, 1);
  EXPECT_EQ(s[0].successes, 2);
  EXPECT_DOUBLE_EQ(s[0].success_rate, 0.5);
  EXPECT_DOUBLE_EQ(*s[0].mean_robots_in, 13.0 / 3.0);
  EXPECT_DOUBLE_EQ(*s[0].median_all_in, 400.0);
  EXPECT_DOUBLE_EQ(*s[0].p90_all_in, 480.0);
  EXPECT_DOUBLE_EQ(*s[0].mean_collisions, 2.0);
  EXPECT_EQ(s[0].oracle_cycles, 200);
  EXPECT_DOUBLE_EQ(*s[0].ratio_median_oracle, 2.0);
  EXPECT_EQ(s[1].ratio_median_oracle, std::nullopt);

  const std::string csv = summary_csv(s);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), SummaryCsvHeader);
  EXPECT_NE(csv.find("\nA,4,1,0.500,4.33,400.0,480.0,2.00,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",200,2.000\n"), std::string::npos) << csv;

  const auto json = render::parse_json(summary_json(s, rs));
  ASSERT_TRUE(json.ok()) << json.error().message();
  EXPECT_EQ(json->find("mazes")->as_array()->size(), 2U);
  EXPECT_EQ(json->find("matches")->as_array()->size(), 5U);
  EXPECT_EQ(json->find("mazes")->as_array()->at(0).find("ratio_median_oracle")->as_number(), 2.0);
  EXPECT_TRUE(json->find("mazes")->as_array()->at(1).find("oracle_cycles")->is_null());

  const std::string md = summary_markdown("run", s, rs);
  EXPECT_NE(md.find("[svg](A/1/picture.svg)"), std::string::npos);
  EXPECT_NE(md.find("[html](B/1/replay.html)"), std::string::npos);
  EXPECT_NE(md.find("timeout (killed after 300 s)"), std::string::npos);
  const std::string mcsv = matches_csv(rs);
  EXPECT_EQ(mcsv.substr(0, mcsv.find('\n')), MatchesCsvHeader);
  EXPECT_EQ(std::count(mcsv.begin(), mcsv.end(), '\n'), 6);
}

TEST(Summary, ReadsTheSimulatorResult) {
  const auto json = render::parse_json(
      R"({"lab":"x","seed":7,"final_cycle":1800,"team":{"all_in_target":true,"all_in_cycle":612},"robots":[)"
      R"({"slot":1,"entered_target_cycle":400,"collisions":1,"score":10},{"slot":2,"entered_target_cycle":null,"collisions":2,"score":20}],)"
      R"("end_reason":"sim_time"})");
  ASSERT_TRUE(json.ok());
  MatchRecord r;
  ASSERT_TRUE(read_result(*json, r).ok());
  EXPECT_TRUE(r.has_result);
  EXPECT_EQ(r.seed, 7U);
  EXPECT_EQ(r.all_in_cycle, 612);
  EXPECT_EQ(r.robots, 2);
  EXPECT_EQ(r.robots_in, 1);
  EXPECT_EQ(r.collisions, 3);
  EXPECT_EQ(r.score, 30);
  EXPECT_EQ(r.end_reason, "sim_time");
  MatchRecord bad;
  const auto missing = read_result(*render::parse_json(R"({"seed":1,"final_cycle":3,"robots":[]})"), bad);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().where, "team.all_in_target");
  EXPECT_FALSE(bad.has_result);
}

using RunFolder = TempDir;

TEST_F(RunFolder, ScanFindsMatchesWithAndWithoutMeta) {
  MatchMeta meta{"Leg1", "/l.xml", "/g.xml", 3, 5, MatchStatus::Ok, "", 1.5};
  write("Leg1/3/match.json", match_meta_json(meta));
  write(
      "Leg1/3/result.json",
      R"({"seed":3,"final_cycle":900,"team":{"all_in_target":true,"all_in_cycle":800},"robots":[{"collisions":0,"score":1,"entered_target_cycle":5}]})");
  write("Leg1/3/picture.svg", "<svg/>");
  // A distributed run's folder: only result.json; the maze is the folder above.
  write("Leg2/9/result.json",
        R"({"seed":9,"final_cycle":900,"team":{"all_in_target":false,"all_in_cycle":null},"robots":[]})");
  MatchMeta failed{"Leg2", "/l2.xml", "/g2.xml", 1, 5, MatchStatus::Timeout, "killed", 300};
  write("Leg2/1/match.json", match_meta_json(failed));
  write("Leg2/2/result.json", "{broken");
  std::vector<std::string> warnings;
  const auto found = scan_run_folder(dir_.string(), warnings);
  ASSERT_EQ(found.size(), 4U);
  EXPECT_EQ(found[0].record.maze, "Leg1");
  EXPECT_TRUE(found[0].record.has_result);
  EXPECT_TRUE(found[0].record.has_picture);
  EXPECT_FALSE(found[0].record.has_replay);
  EXPECT_EQ(found[0].record.folder, "Leg1/3");
  ASSERT_TRUE(found[0].meta.has_value());
  EXPECT_EQ(found[0].meta->lab, "/l.xml");
  EXPECT_EQ(found[1].record.seed, 1U);
  EXPECT_EQ(found[1].record.status, MatchStatus::Timeout);
  EXPECT_FALSE(found[1].record.has_result);
  EXPECT_EQ(found[2].record.status, MatchStatus::Failed);  // Leg2/2: broken JSON
  EXPECT_EQ(found[3].record.maze, "Leg2");
  EXPECT_EQ(found[3].record.seed, 9U);
  EXPECT_TRUE(found[3].record.has_result);
  EXPECT_FALSE(found[3].meta.has_value());
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_NE(warnings[0].find("Leg2/2/result.json"), std::string::npos);
}

TEST(MatchMeta, RoundTrip) {
  const MatchMeta m{"maze \"q\"", "/a b/l.xml", "g.xml", 12, 4, MatchStatus::Timeout, "why", 2.25};
  const auto json = render::parse_json(match_meta_json(m));
  ASSERT_TRUE(json.ok());
  const auto back = parse_match_meta(*json);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->maze, m.maze);
  EXPECT_EQ(back->lab, m.lab);
  EXPECT_EQ(back->seed, 12U);
  EXPECT_EQ(back->robots, 4);
  EXPECT_EQ(back->status, MatchStatus::Timeout);
  EXPECT_DOUBLE_EQ(back->wall_seconds, 2.25);
}

// ---- runner pieces ----

TEST(Runner, ListeningPortAndCommandLines) {
  EXPECT_EQ(parse_listening_port("tbots-sim: listening on 127.0.0.1:53329 (sync, lab 'x', seed 3)\n"), 53329);
  EXPECT_EQ(parse_listening_port("tbots-sim: listening on 0.0.0.0:6000\n"), 6000);
  EXPECT_EQ(parse_listening_port("tbots-sim: listening on 127.0.0.1:"), std::nullopt);
  EXPECT_EQ(parse_listening_port("tbots-sim: cannot bind"), std::nullopt);
  EXPECT_EQ(parse_listening_port(""), std::nullopt);

  RunnerConfig c;
  c.sim_exe = "/x/tbots-sim";
  c.tbot_exe = "/x/tbot";
  c.param_file = "p.xml";
  c.tbot_config = "t.cfg";
  ASSERT_TRUE(c.validate().ok());
  MatchJob j;
  j.maze = MazeFiles{"m", "l.xml", "g.xml"};
  j.seed = 4;
  j.robots = 3;
  j.folder = "run/m/4";
  const auto sim = sim_command(c, j);
  const std::string joined = [&] {
    std::string s;
    for (const auto& a : sim) s += a + " ";
    return s;
  }();
  EXPECT_EQ(sim[0], "/x/tbots-sim");
  EXPECT_NE(joined.find("--port 0 "), std::string::npos);
  EXPECT_NE(joined.find("--sync --autostart 3 --seed 4 --lab l.xml --grid g.xml --param p.xml "),
            std::string::npos);
  EXPECT_NE(joined.find("--result run/m/4/result.json --trace run/m/4/trace.jsonl --log run/m/4/sim.log"),
            std::string::npos);
  EXPECT_EQ(tbot_command(c, j, 2, 5000),
            (std::vector<std::string>{"/x/tbot", "--host", "127.0.0.1", "--port", "5000", "--pos", "2",
                                      "--robname", "tbot2", "--end-cycles", "1", "--sched", "batch", "--config",
                                      "t.cfg"}));
  RunnerConfig bad = c;
  bad.robots = 0;
  EXPECT_FALSE(bad.validate().ok());
}

}  // namespace
}  // namespace tbots::compete
