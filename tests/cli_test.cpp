// The real `tracelab` program: what a user sees. Exit 0 and the files on
// success; exit 2 and one line on stderr naming the flag, file or line on bad
// input; warnings, not errors, for a missing MTL; and the bench's tables.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/image/image.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string shell_quoted(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Runs tracelab with these arguments in `dir`, capturing stdout, stderr and the exit code.
// env: words put before the program, e.g. "env -u DISPLAY".
CliResult run_tracelab(const tests::TempDir& dir, const std::vector<std::string>& args,
                       const std::string& env = "") {
  std::string command =
      "cd " + shell_quoted(dir.path().string()) + " && " + env + " " + shell_quoted(TRACELAB_EXE);
  for (const std::string& arg : args) command += " " + shell_quoted(arg);
  command += " >stdout.txt 2>stderr.txt";
  const int status = std::system(command.c_str());
  CliResult run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_file(dir.file("stdout.txt"));
  run.err = read_file(dir.file("stderr.txt"));
  return run;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Bad input: exit status 2 and exactly one line on stderr that says `what`.
void expect_input_error(const CliResult& run, const std::vector<std::string>& what) {
  EXPECT_EQ(run.exit_code, 2) << "stderr: " << run.err;
  ASSERT_FALSE(run.err.empty());
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "stderr: " << run.err;
  EXPECT_EQ(run.err.back(), '\n') << "stderr: " << run.err;
  for (const std::string& part : what)
    EXPECT_TRUE(contains(run.err, part)) << "stderr: " << run.err << "should mention " << part;
}

TEST(Cli, RenderWritesPngAndStats) {
  const tests::TempDir dir;
  const CliResult run = run_tracelab(
      dir, {"render", "--width", "32", "--height", "24", "-o", "frame.png", "--stats", "s.json"});
  ASSERT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  EXPECT_EQ(run.err, "") << "a clean render prints nothing on stderr";
  const std::string png = read_file(dir.file("frame.png"));
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string json = read_file(dir.file("s.json"));
  for (const char* key :
       {"scene", "triangles", "width", "height", "stage", "threads", "bvh_depth", "bvh_nodes",
        "bvh_leaves", "bvh_max_leaf_triangles", "bvh_bytes", "scene_bytes", "build_ms", "render_ms",
        "rays_primary", "rays_shadow", "rays_secondary", "mrays_per_s"})
    EXPECT_TRUE(contains(json, "\"" + std::string(key) + "\":")) << "no key " << key << " in\n"
                                                                 << json;
  EXPECT_TRUE(contains(json, "\"width\": 32,")) << json;
  EXPECT_TRUE(contains(json, "\"height\": 24,")) << json;
  EXPECT_TRUE(contains(json, "\"rays_primary\": 768,")) << json;
  EXPECT_TRUE(contains(json, "default.obj")) << "renders the bundled scene by default";
  EXPECT_EQ(json.front(), '{');
}

TEST(Cli, RejectsZeroThreads) {
  const tests::TempDir dir;
  expect_input_error(run_tracelab(dir, {"render", "--threads", "0"}), {"--threads"});
}

TEST(Cli, RejectsUnknownCommand) {
  const tests::TempDir dir;
  expect_input_error(run_tracelab(dir, {"bogus"}), {"unknown command 'bogus'", "render"});
}

constexpr const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

TEST(Cli, HelpNamesEveryCommand) {
  const tests::TempDir dir;
  const CliResult run = run_tracelab(dir, {"--help"});
  EXPECT_EQ(run.exit_code, 0);
  for (const char* command : {"view", "render", "bench"})
    EXPECT_TRUE(contains(run.out, command)) << run.out;
}

// `tracelab` alone opens the viewer on the bundled scene; with no display it
// says so and renders that scene to a PNG instead.
TEST(Cli, NoCommandWithoutDisplayRendersTheDefaultScene) {
  const tests::TempDir dir;
  const CliResult run = run_tracelab(dir, {}, kNoDisplay);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.err, "no display")) << run.err;
  const Image image = read_png(dir.file("tracelab.png"));
  EXPECT_EQ(image.width, 1024);
  EXPECT_EQ(image.height, 768);
}

TEST(Cli, ViewWithoutDisplayWritesTheFrameRenderWrites) {
  const tests::TempDir dir;
  const std::vector<std::string> flags = {tests::scene_path("tests/sphere.obj"),
                                          "--width",
                                          "64",
                                          "--height",
                                          "48",
                                          "--stage",
                                          "flat",
                                          "--threads",
                                          "2"};
  std::vector<std::string> view = {"view", "--frames", "2", "--screenshot", "view.png"};
  view.insert(view.end(), flags.begin(), flags.end());
  const CliResult run = run_tracelab(dir, view, kNoDisplay);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::vector<std::string> render = {"render", "-o", "render.png"};
  render.insert(render.end(), flags.begin(), flags.end());
  ASSERT_EQ(run_tracelab(dir, render).exit_code, 0);
  EXPECT_EQ(read_png(dir.file("view.png")), read_png(dir.file("render.png")));
}

TEST(Cli, ViewRejectsScreenshotWithoutFramesAndBadWindowSize) {
  const tests::TempDir dir;
  expect_input_error(run_tracelab(dir, {"view", "--screenshot", "x.png"}, kNoDisplay),
                     {"--screenshot", "--frames"});
  expect_input_error(run_tracelab(dir, {"view", "--window", "12x"}, kNoDisplay), {"--window"});
}

// With a display (CI runs these under xvfb-run): N scripted frames in a real
// window; the saved frame is what `render` renders at the window's image-area
// size, and the window shot shows it pixel for pixel right of the panel.
TEST(ViewerOnDisplay, ScreenshotEqualsRenderAndTheWindowShowsIt) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CI runs this under xvfb-run)";
  const tests::TempDir dir;
  const CliResult run = run_tracelab(dir, {"view", "--frames", "3", "--screenshot", "frame.png",
                                           "--window-shot", "window.png", "--threads", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "3 frames")) << run.out;
  const Image frame = read_png(dir.file("frame.png"));
  const Image window = read_png(dir.file("window.png"));
  EXPECT_EQ(window.width, 1280);
  EXPECT_EQ(window.height, 800);
  ASSERT_GT(frame.width, 100);
  ASSERT_EQ(frame.height, window.height);

  const CliResult render =
      run_tracelab(dir, {"render", "-o", "render.png", "--threads", "2", "--width",
                         std::to_string(frame.width), "--height", std::to_string(frame.height)});
  ASSERT_EQ(render.exit_code, 0) << render.err;
  EXPECT_EQ(count_differing_pixels(frame, read_png(dir.file("render.png"))), 0);

  const int panel = window.width - frame.width;
  long differing = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x)
      if (!std::equal(frame.pixel(x, y), frame.pixel(x, y) + 3, window.pixel(panel + x, y)))
        ++differing;
  EXPECT_EQ(differing, 0) << "the window's image area is not the traced frame";
  long bright_in_panel = 0;  // the panel's text
  for (int y = 0; y < window.height; ++y)
    for (int x = 0; x < panel; ++x)
      if (window.pixel(x, y)[0] > 200 && window.pixel(x, y)[1] > 200) ++bright_in_panel;
  EXPECT_GT(bright_in_panel, 2000);
}

TEST(ViewerOnDisplay, FixedResolutionScreenshotEqualsRender) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CI runs this under xvfb-run)";
  const tests::TempDir dir;
  const std::vector<std::string> flags = {"--width",     "320",     "--height",  "240",
                                          "--stage",     "octree",  "--threads", "2",
                                          "--eye",       "0,1,3.2", "--target",  "0,0.9,0",
                                          "--bvh-depth", "4",       "--build",   "parallel"};
  std::vector<std::string> view = {"view", "--frames", "2", "--screenshot", "view.png"};
  view.insert(view.end(), flags.begin(), flags.end());
  const CliResult run = run_tracelab(dir, view);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::vector<std::string> render = {"render", "-o", "render.png"};
  render.insert(render.end(), flags.begin(), flags.end());
  ASSERT_EQ(run_tracelab(dir, render).exit_code, 0);
  const Image shot = read_png(dir.file("view.png"));
  EXPECT_EQ(shot.width, 320);
  EXPECT_EQ(shot.height, 240);
  EXPECT_EQ(count_differing_pixels(shot, read_png(dir.file("render.png"))), 0);
}

// --accumulate: the N frames are passes of one frame; the screenshot is their
// mean, which differs from pass 0 (later passes jitter) but stays close to it.
TEST(ViewerOnDisplay, AccumulateSavesTheMeanOfThePasses) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CI runs this under xvfb-run)";
  const tests::TempDir dir;
  const std::vector<std::string> flags = {"--width", "64", "--height", "48", "--threads", "2"};
  std::vector<std::string> view = {"view",         "--frames",     "3",
                                   "--accumulate", "--screenshot", "view.png"};
  view.insert(view.end(), flags.begin(), flags.end());
  const CliResult run = run_tracelab(dir, view);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "3 spp in 3 passes")) << run.out;
  std::vector<std::string> render = {"render", "-o", "render.png"};
  render.insert(render.end(), flags.begin(), flags.end());
  ASSERT_EQ(run_tracelab(dir, render).exit_code, 0);
  const Image shot = read_png(dir.file("view.png"));
  const Image pass0 = read_png(dir.file("render.png"));
  ASSERT_EQ(shot.width, 64);
  const long differing = count_differing_pixels(shot, pass0);
  EXPECT_GT(differing, 0) << "the passes after the first added nothing";
  EXPECT_LT(differing, 64 * 48) << "the mean is not an image of the same frame";
}

TEST(Cli, RejectsNegativeWidth) {
  const tests::TempDir dir;
  expect_input_error(run_tracelab(dir, {"render", "--width", "-3"}), {"--width"});
}

TEST(Cli, RejectsUnknownStage) {
  const tests::TempDir dir;
  expect_input_error(run_tracelab(dir, {"render", "--stage", "nope"}), {"--stage", "unknown"});
}

TEST(Cli, RejectsMissingScene) {
  const tests::TempDir dir;
  const std::string path = dir.file("no-such-scene.obj");
  expect_input_error(run_tracelab(dir, {"render", path}), {path});
}

TEST(Cli, RejectsBrokenObjNamingFileAndLine) {
  const tests::TempDir dir;
  const std::string path = dir.write("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 2\nf 1 2 3\n");
  expect_input_error(run_tracelab(dir, {"render", path}), {path + ":4:"});
}

TEST(Cli, MissingMtlWarnsAndRenders) {
  const tests::TempDir dir;
  const std::string path = dir.write(
      "lonely.obj", "mtllib gone.mtl\nusemtl gold\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
  const CliResult run =
      run_tracelab(dir, {"render", path, "--width", "16", "--height", "12", "-o", "lonely.png"});
  EXPECT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  EXPECT_TRUE(contains(run.err, "warning")) << run.err;
  EXPECT_TRUE(contains(run.err, "gone.mtl")) << run.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("lonely.png")));
}

TEST(Cli, BenchChecksEveryStage) {
  const tests::TempDir dir;
  const CliResult run = run_tracelab(dir, {"bench", tests::scene_path("tests/cube.obj"), "--width",
                                           "16", "--height", "12", "--k", "1"});
  ASSERT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  const size_t ladder = run.out.find("Table 3.1");
  const size_t schedulers = run.out.find("## Schedulers");
  const size_t build = run.out.find("Table 3.2");
  ASSERT_NE(ladder, std::string::npos) << run.out;
  ASSERT_NE(schedulers, std::string::npos) << run.out;
  ASSERT_NE(build, std::string::npos) << run.out;
  ASSERT_LT(ladder, schedulers);
  ASSERT_LT(schedulers, build);
  std::istringstream lines(run.out.substr(ladder, schedulers - ladder));
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("| ", 0) == 0 && !contains(line, "| stage |")) rows.push_back(line);
  for (const StagePreset& stage : stage_presets()) {
    bool found = false;
    // Embree is not bit-exact: its row gives its difference instead.
    const bool exact = find_accel(stage.accel)->exact;
    for (const std::string& row : rows)
      if (row.rfind("| " + std::string(stage.name) + " |", 0) == 0) {
        found = true;
        EXPECT_TRUE(contains(row, exact ? "| identical |" : "(not exact)")) << row;
      }
    EXPECT_TRUE(found) << "no Table 3.1 row for " << stage.name << " in\n" << run.out;
  }
  // Every pooled scheduler at 1 and 2 threads.
  int scheduler_rows = 0;
  std::istringstream scheduler_lines(run.out.substr(schedulers, build - schedulers));
  for (std::string line; std::getline(scheduler_lines, line);)
    for (const SchedulerKind& kind : scheduler_kinds())
      if (kind.uses_threads && line.rfind("| " + std::string(kind.name) + " |", 0) == 0)
        ++scheduler_rows;
  int pooled = 0;
  for (const SchedulerKind& kind : scheduler_kinds()) pooled += kind.uses_threads;
  EXPECT_EQ(scheduler_rows, 2 * pooled) << run.out;
  // Sequential and parallel builds of octree, sah and wide: the same tree.
  int same_tree_rows = 0;
  std::istringstream build_lines(run.out.substr(build));
  for (std::string line; std::getline(build_lines, line);)
    if (contains(line, "| sequential |") || contains(line, "| parallel |")) {
      ++same_tree_rows;
      EXPECT_TRUE(contains(line, "| yes |")) << line;
    }
  EXPECT_EQ(same_tree_rows, 6) << run.out;
}

// Mrays/s per kind of ray: every kind of the frame's rays, every tree
// structure, the exact ones giving sah's answers bit for bit.
TEST(Cli, BenchRaysTableTimesEveryKind) {
  const tests::TempDir dir;
  const CliResult run = run_tracelab(dir, {"bench", "--tables", "rays", "--width", "48", "--height",
                                           "36", "--k", "1", "--threads", "2"});
  ASSERT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  ASSERT_TRUE(contains(run.out, "### Rays by kind")) << run.out;
  EXPECT_TRUE(contains(run.out, "1728 primary")) << run.out;  // 48 x 36, one per pixel
  std::vector<std::string> structures{"octree", "sah", "wide"};
  if (find_accel("embree")) structures.push_back("embree");
  for (const std::string& structure : structures) {
    const size_t row = run.out.find("\n| " + structure + " |");
    ASSERT_NE(row, std::string::npos) << structure << "\n" << run.out;
    const std::string line = run.out.substr(row + 1, run.out.find('\n', row + 1) - row - 1);
    if (structure != "embree") {
      EXPECT_TRUE(contains(line, "| same bits |")) << line;
    } else {
      EXPECT_TRUE(contains(line, "same triangle or answer")) << line;
    }
  }
}

// The growth table: the scene alone and with a generated sphere inside its
// box, one row per structure and scene, each figure beside issue 5's target.
// A small sphere and frame and k = 1 keep it quick; no time is asserted.
TEST(Cli, BenchGrowthTablePrintsEveryRow) {
  if (!tests::shared_scene_exists("CornellBox-Water.obj"))
    GTEST_SKIP()
        << "../shared/scenes/CornellBox-Water.obj is absent (the shared scenes are optional)";
  const tests::TempDir dir;
  const CliResult run =
      run_tracelab(dir, {"bench", tests::shared_scene_path("CornellBox-Water.obj"), "--tables",
                         "growth", "--growth-triangles", "5000", "--width", "64", "--height", "48",
                         "--k", "1", "--csv", "growth.csv"});
  ASSERT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  const size_t table = run.out.find("## Growth");
  ASSERT_NE(table, std::string::npos) << run.out;
  EXPECT_TRUE(contains(run.out, "7088 triangles")) << run.out;
  EXPECT_TRUE(contains(run.out, "Targets (issue 5")) << run.out;
  std::vector<std::string> structures{"sah", "wide"};
  if (find_accel("embree")) structures.push_back("embree");
  std::istringstream lines(run.out.substr(table));
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("| ", 0) == 0 && !contains(line, "| structure |")) rows.push_back(line);
  for (const std::string& structure : structures)
    for (const char* scene : {"| alone |", "| + sphere |"}) {
      int found = 0;
      for (const std::string& row : rows)
        if (row.rfind("| " + structure + " |", 0) == 0 && contains(row, scene)) {
          ++found;
          if (structure == "wide") {
            EXPECT_TRUE(contains(row, "| identical |")) << row;
          }
          if (structure != "embree") {
            EXPECT_TRUE(contains(row, "(target <= 64: ")) << row;
          }
        }
      EXPECT_EQ(found, 1) << structure << " " << scene << " in\n" << run.out;
    }
  for (const std::string& row : rows) {
    if (contains(row, "| + sphere |") && row.rfind("| embree |", 0) != 0) {
      EXPECT_TRUE(contains(row, "x (target <= 1.3: "))
          << "the growth ratio and its target: " << row;
    }
  }
  const std::string csv = read_file(dir.file("growth.csv"));
  EXPECT_TRUE(contains(csv, "growth-build,+ sphere,sah,parallel")) << csv;
  EXPECT_TRUE(contains(csv, "growth-primary,+ sphere,wide,tiles")) << csv;
}

}  // namespace
}  // namespace tracer
