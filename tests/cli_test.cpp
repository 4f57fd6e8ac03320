// The real `tracelab` program: what a user sees. Exit 0 and the files on
// success; exit 2 and one line on stderr naming the flag, file or line on bad
// input; warnings, not errors, for a missing MTL; and the bench's tables.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "tests/test_scenes.h"
#include "tracer/stage_table.h"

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
CliResult run_tracelab(const tests::TempDir& dir, const std::vector<std::string>& args) {
  std::string command =
      "cd " + shell_quoted(dir.path().string()) + " && " + shell_quoted(TRACELAB_EXE);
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

TEST(Cli, NoCommandPrintsHelp) {
  const tests::TempDir dir;
  const CliResult run = run_tracelab(dir, {});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(contains(run.out, "render")) << run.out;
  EXPECT_TRUE(contains(run.out, "bench")) << run.out;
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
  const size_t build = run.out.find("Table 3.2");
  ASSERT_NE(ladder, std::string::npos) << run.out;
  ASSERT_NE(build, std::string::npos) << run.out;
  ASSERT_LT(ladder, build);
  std::istringstream lines(run.out.substr(ladder, build - ladder));
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("| ", 0) == 0 && !contains(line, "| stage |")) rows.push_back(line);
  for (const StagePreset& stage : stage_presets()) {
    bool found = false;
    for (const std::string& row : rows)
      if (row.rfind("| " + std::string(stage.name) + " |", 0) == 0) {
        found = true;
        EXPECT_TRUE(contains(row, "| identical |")) << row;
      }
    EXPECT_TRUE(found) << "no Table 3.1 row for " << stage.name << " in\n" << run.out;
  }
  int same_tree_rows = 0;
  std::istringstream build_lines(run.out.substr(build));
  for (std::string line; std::getline(build_lines, line);)
    if (line.rfind("| sequential |", 0) == 0 || line.rfind("| parallel |", 0) == 0) {
      ++same_tree_rows;
      EXPECT_TRUE(contains(line, "| yes |")) << line;
    }
  EXPECT_EQ(same_tree_rows, 2) << run.out;
}

}  // namespace
}  // namespace tracer
