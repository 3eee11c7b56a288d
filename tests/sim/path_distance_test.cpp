// LabGeometry::path_distance (the score's path lengths) on every official maze and the default maze: the
// lazy A* over the visibility graph gives the lengths the full-graph Dijkstra it replaced gave (their sums
// over seeded point pairs, recorded with that implementation), whatever the cache holds, in both directions.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/official_lab_files.hpp"
#include "tbots/core/rng.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim/lab_geometry.hpp"

namespace tbots::sim {
namespace {

struct PairSums {
  int reachable;
  int unreachable;
  double sum;
};

/// 40 seeded pairs of points where a robot fits, and the sum of their path lengths.
PairSums sums_on(const Lab& lab, std::uint64_t seed, bool reversed, const LabGeometry& g) {
  Rng rng(seed);
  std::vector<Vec2> points;
  while (points.size() < 80) {
    const Vec2 p{rng.uniform(0.5, lab.width - 0.5), rng.uniform(0.5, lab.height - 0.5)};
    if (g.robot_reachable(p, p)) points.push_back(p);
  }
  PairSums s{0, 0, 0.0};
  for (std::size_t k = 0; k + 1 < points.size(); k += 2) {
    const auto d =
        reversed ? g.path_distance(points[k + 1], points[k]) : g.path_distance(points[k], points[k + 1]);
    if (d) {
      ++s.reachable;
      s.sum += *d;
    } else {
      ++s.unreachable;
    }
  }
  return s;
}

/// The official mazes, then ours.
std::vector<std::filesystem::path> lab_files() {
  std::vector<std::filesystem::path> files = testing::official_lab_files();
  files.push_back(std::filesystem::path(TBOTS_CONFIG_DIR) / "labs/tbots-default-lab.xml");
  return files;
}

// Recorded with the full-graph Dijkstra (session 9's code), lab seed = position in this list.
const std::map<std::string, PairSums> Recorded = {
    {"CiberRTSS06_FinalLab.xml", {40, 0, 669.336117467}},
    {"CiberRTSS06_Stage1Lab.xml", {40, 0, 480.044888057}},
    {"CiberRTSS06_Stage2Lab.xml", {40, 0, 725.021044503}},
    {"CiberRTSS07_FinalLab.xml", {39, 1, 510.874085537}},
    {"CiberRTSS07_Stage1Lab.xml", {40, 0, 440.576153516}},
    {"CiberRTSS07_Stage2Lab.xml", {40, 0, 522.875425840}},
    {"CiberRTSS08_Leg1Lab.xml", {40, 0, 510.898778301}},
    {"CiberRTSS08_Leg2Lab.xml", {40, 0, 672.168252295}},
    {"Ciber2009_Manga1Lab.xml", {40, 0, 598.425825742}},
    {"Ciber2009_Manga2Lab.xml", {40, 0, 603.812969775}},
    {"Ciber2010_Lab.xml", {38, 2, 444.129957233}},
    {"Ciber2011-final-lab.xml", {39, 1, 503.679624265}},
    {"Ciber2011-m1-lab.xml", {40, 0, 519.933230919}},
    {"Ciber2011-m2-lab.xml", {40, 0, 650.867549199}},
    {"Ciber2012-final-lab.xml", {40, 0, 511.884319540}},
    {"Ciber2012-m1-lab.xml", {40, 0, 490.484581874}},
    {"Ciber2013-final-lab.xml", {40, 0, 583.157981201}},
    {"Ciber2013-m1-lab.xml", {40, 0, 464.516778754}},
    {"Ciber2013-m2-lab.xml", {40, 0, 680.339816613}},
    {"Ciber2014-m1-lab.xml", {40, 0, 461.301492272}},
    {"tbots-default-lab.xml", {40, 0, 467.911151082}},
};

TEST(PathDistance, SameLengthsAsTheFullGraphOnEveryMaze) {
  const auto files = lab_files();
  if (files.size() < 10) GTEST_SKIP() << "../shared/labs is missing; only the default maze would be checked";
  std::uint64_t seed = 1;
  for (const auto& file : files) {
    const auto lab = protocol::load_lab(file.string());
    ASSERT_TRUE(lab.ok()) << file.string();
    const std::string name = file.filename().string();
    const auto want = Recorded.find(name);
    ASSERT_NE(want, Recorded.end()) << name;
    const LabGeometry fresh(*lab);
    const PairSums forward = sums_on(*lab, seed, false, fresh);
    EXPECT_EQ(forward.reachable, want->second.reachable) << name;
    EXPECT_EQ(forward.unreachable, want->second.unreachable) << name;
    EXPECT_NEAR(forward.sum, want->second.sum, 1e-6) << name;
    // The same geometry again (its edge cache filled), and the way back: the same lengths.
    const PairSums again = sums_on(*lab, seed, false, fresh);
    EXPECT_EQ(again.sum, forward.sum) << name;
    const PairSums back = sums_on(*lab, seed, true, fresh);
    EXPECT_EQ(back.reachable, forward.reachable) << name;
    EXPECT_NEAR(back.sum, forward.sum, 1e-6) << name;
    ++seed;
  }
}

}  // namespace
}  // namespace tbots::sim
