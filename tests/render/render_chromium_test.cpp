// The HTML replay in a real browser: headless Chromium loads the file, runs its script and dumps the DOM.
// Skips when no chromium is installed (Debian: apt-get install chromium; see docs/tools.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "integration/child_process.hpp"
#include "render/synthetic_trace.hpp"
#include "tbots/render/picture.hpp"
#include "tbots/render/trace.hpp"

namespace tbots::render {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> find_chromium() {
  if (const char* env = std::getenv("TBOTS_CHROMIUM"); env != nullptr && *env != '\0')
    return std::string(env);
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t pos = 0;
  while (pos <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', pos), dirs.size());
    const std::string dir = dirs.substr(pos, end - pos);
    for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
      const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
    pos = end + 1;
  }
  return std::nullopt;
}

class ChromiumReplay : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = find_chromium();
    if (!chromium_)
      GTEST_SKIP() << "chromium is not installed (apt-get install chromium): HTML replay not checked";
    dir_ = fs::temp_directory_path() / ("tbots-render-chromium-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Runs chromium headless and offline on the page; returns its stdout and stderr.
  tbots::testing::ChildResult run(const fs::path& page, const std::string& mode_arg) {
    return tbots::testing::run_child(
        {*chromium_, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage", "--enable-logging=stderr", "--v=0",
         "--user-data-dir=" + (dir_ / "profile").string(), mode_arg, "file://" + page.string()},
        std::chrono::seconds(60));
  }

  std::optional<std::string> chromium_;
  fs::path dir_;
};

TEST_F(ChromiumReplay, ScriptRunsWithoutErrorsAndDrawsEveryRobot) {
  Lab lab;
  lab.name = "chromium test </script> lab";
  lab.width = 28;
  lab.height = 14;
  lab.beacons.push_back(Beacon{{23.5, 6}, 2.0});
  lab.targets.push_back(Target{{23.5, 6}, 2.0});
  lab.walls.push_back(Wall{3.0, {{19, 3}, {19.5, 3}, {19.5, 11}, {19, 11}}});
  const auto trace = parse_trace(testing::synthetic_trace(5, 120), "synthetic");
  ASSERT_TRUE(trace.ok()) << trace.error().message();
  const fs::path page = dir_ / "replay.html";
  {
    std::ofstream out(page);
    out << render_html(lab, *trace, MatchInfo{});
  }
  const auto result = run(page, "--dump-dom");
  ASSERT_TRUE(result.started);
  ASSERT_FALSE(result.killed) << result.output;
  EXPECT_TRUE(result.exited && result.exit_code == 0) << result.output;
  EXPECT_NE(result.output.find("data-robots=\"5\""), std::string::npos) << result.output.substr(0, 2000);
  EXPECT_NE(result.output.find("data-frames=\"121\""), std::string::npos);
  EXPECT_NE(result.output.find("data-ready=\"1\""), std::string::npos);
  EXPECT_EQ(result.output.find("Uncaught"), std::string::npos) << result.output.substr(0, 4000);
  // The script built one disc per robot, coloured by the mode of frame 0 (no message yet: unknown).
  int discs = 0;
  for (std::size_t p = result.output.find("class=\"robot\""); p != std::string::npos;
       p = result.output.find("class=\"robot\"", p + 1)) {
    ++discs;
  }
  EXPECT_EQ(discs, 5);
  EXPECT_NE(result.output.find("cycle 0 / 120"), std::string::npos);
}

}  // namespace
}  // namespace tbots::render
