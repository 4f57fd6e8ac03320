// The real `tracelab` program: what a user sees. Exit 0 and the files on
// success; exit 2 and one line on stderr naming the flag, file or line on bad
// input; warnings, not errors, for a missing MTL; and the bench's tables.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app/viewer/image_difference.h"
#include "tests/test_scenes.h"
#include "tracer/image/exr_image.h"
#include "tracer/image/image.h"
#include "tracer/image/tone_mapping.h"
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
       {"scene",      "triangles",       "width",        "height",      "stage",
        "threads",    "bvh_depth",       "bvh_nodes",    "bvh_leaves",  "bvh_max_leaf_triangles",
        "bvh_bytes",  "scene_bytes",     "build_ms",     "render_ms",   "cpu_ms",
        "cores",      "cpu_utilisation", "rays_primary", "rays_shadow", "rays_secondary",
        "mrays_per_s"})
    EXPECT_TRUE(contains(json, "\"" + std::string(key) + "\":")) << "no key " << key << " in\n"
                                                                 << json;
  EXPECT_TRUE(contains(json, "\"width\": 32,")) << json;
  EXPECT_TRUE(contains(json, "\"height\": 24,")) << json;
  EXPECT_TRUE(contains(json, "\"rays_primary\": 768,")) << json;
  EXPECT_TRUE(contains(json, "default.obj")) << "renders the bundled scene by default";
  EXPECT_EQ(json.front(), '{');
}

// JSON whose braces and brackets pair up outside its strings: a loose check
// that it parses, without a JSON library.
bool balanced_json(const std::string& json) {
  std::string open;
  bool in_string = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c == '{' || c == '[') open += c;
    if (c == '}' || c == ']') {
      if (open.empty() || open.back() != (c == '}' ? '{' : '[')) return false;
      open.pop_back();
    }
  }
  return open.empty() && !in_string;
}

// The glass sphere of the default view: primary, shadow, reflection and
// refraction rays, each shown, and again per structure.
TEST(Cli, InspectPrintsTheRayTreeAndWritesJson) {
  const tests::TempDir dir;
  const CliResult run = run_tracelab(dir, {"inspect", "--pixel", "700,500", "--json", "t.json"});
  ASSERT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  EXPECT_EQ(run.err, "");
  for (const char* part : {"ray tree", "primary", "shadow", "reflection", "refraction",
                           "glassSphere", "pixel      700,500 of 1024x768", "total", "agree"})
    EXPECT_TRUE(contains(run.out, part)) << "no '" << part << "' in\n" << run.out;
  const std::string json = read_file(dir.file("t.json"));
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(json.front(), '{');
  EXPECT_TRUE(balanced_json(json)) << json;
  for (const char* key :
       {"scene", "pixel", "accel", "rays", "kind", "depth", "parent", "origin", "direction",
        "hit_triangle", "t", "shape", "material", "structures", "boxes", "triangles", "occluded"})
    EXPECT_TRUE(contains(json, "\"" + std::string(key) + "\":")) << "no key " << key;
  EXPECT_TRUE(contains(json, "\"pixel\": [700, 500]")) << json.substr(0, 400);
  EXPECT_TRUE(contains(json, "\"accel\": \"octree\"")) << json.substr(0, 400);
  EXPECT_TRUE(contains(json, "\"kind\": \"refraction\"")) << "the glass sphere refracts";
  for (const AccelKind& kind : accel_kinds())
    EXPECT_TRUE(contains(json, "\"" + std::string(kind.name) + "\": {\"boxes\":")) << kind.name;
}

TEST(Cli, InspectTakesTheRenderFlags) {
  const tests::TempDir dir;
  const CliResult run =
      run_tracelab(dir, {"inspect", tests::scene_path("tests/sphere.obj"), "--pixel", "3,2",
                         "--width", "8", "--height", "6", "--stage", "wide", "--spp", "2"});
  ASSERT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  EXPECT_TRUE(contains(run.out, "3,2 of 8x6, 2 samples")) << run.out;
  EXPECT_TRUE(contains(run.out, "stage      wide (wide + tiles)")) << run.out;
  expect_input_error(run_tracelab(dir, {"inspect", "--pixel", "1,1", "--stage", "bogus"}),
                     {"--stage", "bogus"});
}

TEST(Cli, InspectRejectsBadPixels) {
  const tests::TempDir dir;
  for (const char* pixel : {"1024,0", "0,768", "5", "1.5,2", "nan,3", "3,nan", "a,b", "1,2,3", ",",
                            "1,", "99999999999,1", "+1,2", " 1,2", "1,2\nx", "inf,0"}) {
    SCOPED_TRACE(std::string("--pixel '") + pixel + "'");
    expect_input_error(run_tracelab(dir, {"inspect", "--pixel", pixel, "--width", "1024"}),
                       {"--pixel"});
  }
  expect_input_error(run_tracelab(dir, {"inspect", "--pixel=-1,5"}), {"--pixel", "outside"});
  expect_input_error(run_tracelab(dir, {"inspect", "--pixel", "4,3", "--width", "4"}),
                     {"--pixel 4,3 is outside the 4x768 image"});
  expect_input_error(run_tracelab(dir, {"inspect"}), {"--pixel"});
}

// view's --inspect parses as inspect's --pixel does, naming its own flag;
// --overlay-depth takes A..B.
TEST(Cli, ViewRejectsBadInspectAndOverlayDepth) {
  const tests::TempDir dir;
  for (const char* pixel : {"5", "1.5,2", "a,b", "1,2,3", ",", "1,", "+1,2", " 1,2", "inf,0"}) {
    SCOPED_TRACE(std::string("--inspect '") + pixel + "'");
    expect_input_error(run_tracelab(dir, {"view", "--frames", "1", "--inspect", pixel}),
                       {"--inspect", "expected two integers X,Y"});
  }
  expect_input_error(run_tracelab(dir, {"view", "--frames", "1", "--inspect", "64,3", "--width",
                                        "64", "--height", "48"}),
                     {"--inspect 64,3 is outside the 64x48 image"});
  expect_input_error(run_tracelab(dir, {"view", "--inspect", "1,1"}), {"--inspect", "--frames"});
  // Following the window, the size is not known yet; a negative pixel is in no image.
  expect_input_error(run_tracelab(dir, {"view", "--frames", "1", "--inspect=-1,2"}),
                     {"--inspect -1,2 is outside any image"});
  for (const char* depth :
       {"3", "1..", "..2", "a..b", "3..1", "=-1..2", "0..65", "0...2", "1.5..2", "0..2x"}) {
    SCOPED_TRACE(std::string("--overlay-depth '") + depth + "'");
    const std::string flag = depth[0] == '=' ? std::string("--overlay-depth") + depth : "";
    std::vector<std::string> args = {"view", "--frames", "1"};
    if (flag.empty()) {
      args.push_back("--overlay-depth");
      args.push_back(depth);
    } else {
      args.push_back(flag);
    }
    expect_input_error(run_tracelab(dir, args), {"--overlay-depth", "A..B"});
  }
}

TEST(Cli, OpensGltfAndPlyAndRefusesBrokenOnesWithExitTwo) {
  const tests::TempDir dir;
  const std::string ply = dir.write(
      "tri.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const CliResult run = run_tracelab(dir, {"render", ply, "--width", "8", "--height", "6"});
  EXPECT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  std::string huge = read_file(ply);
  huge.replace(huge.find("vertex 3"), 8, "vertex 1099511627776");
  expect_input_error(run_tracelab(dir, {"render", dir.write("huge.ply", huge)}),
                     {"huge.ply:3:", "vertices"});
  std::string glb("glTF\2\0\0\0\x18\0\0\0\xff\xff\xff\xffJSON{}  ", 24);
  expect_input_error(run_tracelab(dir, {"render", dir.write("huge.glb", glb)}),
                     {"huge.glb", "claims 4294967295 bytes"});
  expect_input_error(run_tracelab(dir, {"render", dir.write("scene.stl", "solid")}),
                     {"scene.stl", "unknown scene format '.stl'", ".gltf"});
  expect_input_error(run_tracelab(dir, {"render", dir.file("missing.glb")}),
                     {"missing.glb", "no such file"});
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
  for (const char* command : {"view", "render", "bench", "compare", "inspect"})
    EXPECT_TRUE(contains(run.out, command)) << run.out;
}

// The viewer's image follows the window unless a size is given: its help
// must not claim render's 1024x768, which render's help still gives.
TEST(Cli, ViewHelpSaysTheImageFollowsTheWindow) {
  const tests::TempDir dir;
  const CliResult view = run_tracelab(dir, {"view", "--help"});
  EXPECT_EQ(view.exit_code, 0);
  const size_t width = view.out.find("--width");
  ASSERT_NE(width, std::string::npos) << view.out;
  const std::string line = view.out.substr(width, view.out.find('\n', width) - width);
  EXPECT_TRUE(contains(line, "follows the window")) << line;
  EXPECT_FALSE(contains(line, "=1024")) << line;
  const CliResult render = run_tracelab(dir, {"render", "--help"});
  EXPECT_TRUE(contains(render.out, "--width INT=1024")) << render.out;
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
  EXPECT_TRUE(contains(run.out, "saved " + dir.file("frame.png")))
      << "not the whole path: " << run.out;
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

// --inspect and --overlay-depth in a real window: the marker's green sits on
// the inspected pixel and the overlay's depth colours are on the image; a
// run without them shows neither colour.
long count_colour(const Image& image, int x0, int y0, int x1, int y1, const uint8_t (&rgb)[3]) {
  long n = 0;
  for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x)
      if (std::equal(rgb, rgb + 3, image.pixel(x, y))) ++n;
  return n;
}

TEST(ViewerOnDisplay, InspectMarksThePixelAndOverlayDrawsTheBoxes) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CI runs this under xvfb-run)";
  const tests::TempDir dir;
  const std::vector<std::string> flags = {"--frames", "1",        "--width",   "320",
                                          "--height", "240",      "--threads", "2",
                                          "--stage",  "sah-tiles"};
  std::vector<std::string> with = {"view", "--inspect",     "100,200", "--overlay-depth",
                                   "0..2", "--window-shot", "with.png"};
  with.insert(with.end(), flags.begin(), flags.end());
  const CliResult run = run_tracelab(dir, with);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::vector<std::string> without = {"view", "--window-shot", "without.png"};
  without.insert(without.end(), flags.begin(), flags.end());
  ASSERT_EQ(run_tracelab(dir, without).exit_code, 0);
  const Image shot = read_png(dir.file("with.png"));
  const Image plain = read_png(dir.file("without.png"));
  // The 320x240 frame letterboxed into the 890x800 image area right of the panel.
  const int area_x = 390, area_width = 1280 - 390;
  const int rect_height = area_width * 240 / 320, rect_y = (800 - rect_height) / 2;
  const int cx = area_x + int((100 + 0.5) * area_width / 320);
  const int cy = rect_y + int((200 + 0.5) * rect_height / 240);  // below the Inspector
  const uint8_t green[3] = {0, 255, 0};
  EXPECT_GT(count_colour(shot, cx - 16, cy - 16, cx + 17, cy + 17, green), 20)
      << "no marker around (" << cx << ", " << cy << ")";
  EXPECT_EQ(count_colour(plain, area_x, 0, 1280, 800, green), 0);
  // depth_colour(d, 0, 2) for d = 0, 1, 2: blue, green-yellow, red. A child
  // drawn over its parent's shared face hides the parent's colour there, so
  // count them together.
  const uint8_t depths[3][3] = {{40, 110, 255}, {148, 225, 70}, {255, 50, 40}};
  long with_boxes = 0, without_boxes = 0;
  for (const auto& colour : depths) {
    with_boxes += count_colour(shot, area_x, 0, 1280, 800, colour);
    without_boxes += count_colour(plain, area_x, 0, 1280, 800, colour);
  }
  EXPECT_GT(with_boxes, 300);
  EXPECT_EQ(without_boxes, 0);
  EXPECT_GT(count_colour(shot, area_x, 0, 1280, 800, depths[2]), 100) << "the deepest boxes";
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

// `compare --diff-image`: where two images differ, as the false-colour PNG,
// on the scale printed.
TEST(Cli, CompareWritesTheDifferenceImageOnItsScale) {
  const tests::TempDir dir;
  Image a(10, 6);
  for (size_t i = 0; i < a.rgba.size(); ++i) a.rgba[i] = uint8_t(i % 4 == 3 ? 255 : 30 + i % 97);
  Image b = a;
  b.pixel(7, 2)[2] = uint8_t(a.pixel(7, 2)[2] + 51);  // 0.2 in display values
  write_png(a, dir.file("a.png"));
  write_png(b, dir.file("b.png"));
  const auto pixel = [](const Image& image, int x, int y) {
    return std::array<uint8_t, 3>{image.pixel(x, y)[0], image.pixel(x, y)[1], image.pixel(x, y)[2]};
  };

  CliResult run = run_tracelab(dir, {"compare", "a.png", "b.png", "--diff-image", "d.png"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "diff scale  0.200000 (max")) << run.out;
  Image d = read_png(dir.file("d.png"));
  ASSERT_EQ(d.width, 10);
  ASSERT_EQ(d.height, 6);
  EXPECT_EQ(pixel(d, 7, 2), tracelab::ramp_colour(1.0f));
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 10; ++x)
      if (x != 7 || y != 2) {
        EXPECT_EQ(pixel(d, x, y), tracelab::ramp_colour(0.0f)) << x << "," << y;
      }

  run = run_tracelab(dir,
                     {"compare", "a.png", "b.png", "--diff-image", "d.png", "--diff-scale", "0.4"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "diff scale  0.400000 (0.4")) << run.out;
  d = read_png(dir.file("d.png"));
  EXPECT_EQ(pixel(d, 7, 2), tracelab::ramp_colour(0.5f));

  // One pixel of 60 is above the 99th percentile: the scale is the smallest one.
  run = run_tracelab(dir,
                     {"compare", "a.png", "b.png", "--diff-image", "d.png", "--diff-scale", "p99"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "(p99")) << run.out;
}

TEST(Cli, CompareRejectsBadDiffFlags) {
  const tests::TempDir dir;
  write_png(Image(4, 4), dir.file("a.png"));
  write_png(Image(4, 5), dir.file("tall.png"));
  for (const char* scale : {"0", "-1", "1.5", "abc", "nan", ""})
    expect_input_error(run_tracelab(dir, {"compare", "a.png", "a.png", "--diff-image", "d.png",
                                          "--diff-scale", scale}),
                       {"--diff-scale"});
  expect_input_error(run_tracelab(dir, {"compare", "a.png", "a.png", "--diff-scale", "max"}),
                     {"--diff-scale", "--diff-image"});
  expect_input_error(run_tracelab(dir, {"compare", "a.png", "tall.png", "--diff-image", "d.png"}),
                     {"differ in size"});
  EXPECT_FALSE(std::filesystem::exists(dir.file("d.png")));
}

TEST(Cli, ViewRejectsCompareWithoutFramesAndUnknownModes) {
  const tests::TempDir dir;
  expect_input_error(run_tracelab(dir, {"view", "--compare", "split"}, kNoDisplay),
                     {"--compare", "--frames"});
  expect_input_error(
      run_tracelab(dir, {"view", "--frames", "1", "--compare", "sideways"}, kNoDisplay),
      {"--compare", "sideways"});
}

// --compare in a scripted run against the reference `render --reference`
// cached for this view: split shows the frame left of the divider and the
// reference right of it, pixel for pixel; diff shows their false-colour
// difference, as `compare --diff-image` writes it (within the rounding of
// the reference to 8 bits there).
TEST(ViewerOnDisplay, CompareShowsTheFrameAgainstItsCachedReference) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CI runs this under xvfb-run)";
  const tests::TempDir dir;
  const std::string env = "env TRACELAB_CACHE_DIR=" + shell_quoted(dir.file("cache"));
  // The window's image area is 640 - 320 (the panel) by 360: the frame fills it exactly.
  const std::vector<std::string> flags = {
      tests::scene_path("tests/cube.obj"), "--width", "320", "--height", "360", "--threads", "2"};
  const auto with_flags = [&](std::vector<std::string> args) {
    args.insert(args.end(), flags.begin(), flags.end());
    return args;
  };
  ASSERT_EQ(
      run_tracelab(dir, with_flags({"render", "--reference", "-o", "ref.png"}), env).exit_code, 0);
  CliResult run =
      run_tracelab(dir,
                   with_flags({"view", "--frames", "1", "--window", "640x360", "--compare", "split",
                               "--screenshot", "a.png", "--window-shot", "split.png"}),
                   env);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "compared with reference (256 spp, complete)")) << run.out;
  run = run_tracelab(dir,
                     with_flags({"view", "--frames", "1", "--window", "640x360", "--compare",
                                 "diff", "--window-shot", "diff.png"}),
                     env);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_EQ(run_tracelab(dir, {"compare", "a.png", "ref.png", "--diff-image", "d.png"}).exit_code,
            0);

  const Image a = read_png(dir.file("a.png"));
  const Image reference = read_png(dir.file("ref.png"));
  const Image split = read_png(dir.file("split.png"));
  ASSERT_EQ(a.width, 320);
  ASSERT_EQ(split.width, 640);
  ASSERT_EQ(split.height, 360);
  ASSERT_GT(count_differing_pixels(a, reference), 0) << "a 1 spp frame equals its reference";
  constexpr int kLabelRows = 30, kPanel = 320, kDivider = 160;
  long wrong_left = 0, wrong_right = 0;
  for (int y = kLabelRows; y < 360; ++y)
    for (int x = 0; x < 320; ++x) {
      if (std::abs(x - kDivider) <= 2) continue;
      const Image& want = x < kDivider ? a : reference;
      if (!std::equal(want.pixel(x, y), want.pixel(x, y) + 3, split.pixel(kPanel + x, y)))
        ++(x < kDivider ? wrong_left : wrong_right);
    }
  EXPECT_EQ(wrong_left, 0) << "left of the divider is not the frame";
  EXPECT_EQ(wrong_right, 0) << "right of the divider is not the cached reference";

  const Image diff = read_png(dir.file("diff.png"));
  const Image expected = read_png(dir.file("d.png"));
  long far = 0, total = 0;
  for (int y = kLabelRows; y < 360; ++y)
    for (int x = 0; x < 320; ++x, ++total)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(diff.pixel(kPanel + x, y)[c]) - int(expected.pixel(x, y)[c])) > 8) {
          ++far;
          break;
        }
  EXPECT_LT(far, total / 100) << "the window's difference is not the frame's against its reference";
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

// The frame table through the CLI: its --tables name, --stages as its
// columns and the grouping line read off the recording.
TEST(Cli, BenchFrameTableSplitsTheFrame) {
  const tests::TempDir dir;
  const CliResult run =
      run_tracelab(dir, {"bench", "--tables", "frame", "--stages", "wide", "--width", "24",
                         "--height", "16", "--k", "1", "--csv", "frame.csv"});
  ASSERT_EQ(run.exit_code, 0) << "stderr: " << run.err;
  EXPECT_TRUE(contains(run.out, "### Where the frame's time goes")) << run.out;
  EXPECT_TRUE(contains(run.out, "| phase | wide ms | share |")) << run.out;
  EXPECT_TRUE(contains(run.out, "- wide (wide, tiles): primary ")) << run.out;
  EXPECT_TRUE(contains(read_file(dir.file("frame.csv")), "frame-shading,wide,wide,tiles,"));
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

// --- The hostile-input catalogue (issue 12) -------------------------------------
// Each case: what a hostile user or disk does, the exit status tracelab must
// give, and words its message must say. Never a signal, never a hang (each
// run is bounded by `timeout`), nothing on disk lost. With
// TRACELAB_CATALOGUE=FILE the table is also written there as Markdown
// (docs/hostile-inputs.md is made so: scripts/hostile_inputs_table.sh).
struct HostileCase {
  std::string name;
  std::function<void(const tests::TempDir&)> setup;
  std::vector<std::string> args;
  int exit_code;
  std::vector<std::string> words;                           // in stderr
  std::function<std::string(const tests::TempDir&)> check;  // "" or what is wrong on disk
};

std::string three_vertices(const std::string& third) {
  return "v 0 0 0\nv 1 0 0\nv " + third + "\nf 1 2 3\n";
}

std::vector<HostileCase> hostile_cases() {
  const auto write = [](std::string name, std::string text) {
    return [name, text](const tests::TempDir& dir) { dir.write(name, text); };
  };
  const auto shell = [](std::string command) {
    return [command](const tests::TempDir& dir) {
      const std::string line = "cd " + shell_quoted(dir.path().string()) + " && " + command;
      ASSERT_EQ(std::system(line.c_str()), 0) << line;
    };
  };
  const auto render = [](std::vector<std::string> more) {
    std::vector<std::string> args{"render", "--width", "16", "--height", "12"};
    args.insert(args.end(), more.begin(), more.end());
    if (std::find(more.begin(), more.end(), "-o") == more.end()) {
      args.push_back("-o");
      args.push_back("out.png");
    }
    return args;
  };
  std::string polygon;
  for (int i = 0; i < 100000; ++i)
    polygon += "v " + std::to_string(std::cos(i * 6.283185307 / 100000)) + " " +
               std::to_string(std::sin(i * 6.283185307 / 100000)) + " 0\n";
  polygon += "f";
  for (int i = 1; i <= 100000; ++i) polygon += " " + std::to_string(i);
  polygon += "\n";
  const std::string triangle = three_vertices("0 1 0");
  // Fixed garbage (a 64-bit LCG), so docs/hostile-inputs.md is the same on every run.
  std::string random_bytes(20000, '\0');
  uint64_t state = 0x9E3779B97F4A7C15ull;
  for (char& byte : random_bytes) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    byte = char(state >> 56);
  }
  std::string million_copies = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 1'000'000; ++i) million_copies += "f 1 2 3\n";
  return {
      {"random bytes as a scene",
       write("s.obj", random_bytes),
       render({"s.obj"}),
       2,
       {"s.obj:", "binary data"},
       nullptr},
      {"empty file as a scene",
       write("s.obj", ""),
       render({"s.obj"}),
       2,
       {"no triangles in s.obj"},
       nullptr},
      {"a directory as a scene",
       shell("mkdir d"),
       render({"d"}),
       2,
       {"d: is a directory"},
       nullptr},
      {"a FIFO as a scene", shell("mkfifo f"), render({"f"}), 2, {"f: is a FIFO"}, nullptr},
      {"/dev/null as a scene", nullptr, render({"/dev/null"}), 2, {"character device"}, nullptr},
      {"a symlink loop as a scene",
       shell("ln -s b a && ln -s a b"),
       render({"a"}),
       2,
       {"a: cannot open", "symbolic links"},
       nullptr},
      {"a 9000-character path",
       nullptr,
       render({std::string(9000, 'x') + ".obj"}),
       2,
       {"File name too long"},
       nullptr},
      {"a byte-order mark",
       write("s.obj", "\xEF\xBB\xBF" + triangle),
       render({"s.obj"}),
       0,
       {},
       nullptr},
      {"lone CR line endings",
       write("s.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r"),
       render({"s.obj"}),
       0,
       {},
       nullptr},
      {"a NaN vertex",
       write("s.obj", three_vertices("0 1 nan")),
       render({"s.obj"}),
       2,
       {"s.obj:3:", "NaN or infinite"},
       nullptr},
      {"face index -2^63",
       write("s.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n"),
       render({"s.obj"}),
       2,
       {"s.obj:4:", "out of range"},
       nullptr},
      {"a vertex at 1e20",
       write("s.obj", three_vertices("0 1 1e20")),
       render({"s.obj"}),
       2,
       {"s.obj:3:", "beyond +-1e12"},
       nullptr},
      {"a scene 1e-25 across",
       write("s.obj", "v 0 0 0\nv 1e-25 0 0\nv 0 1e-25 0\nf 1 2 3\n"),
       render({"s.obj"}),
       2,
       {"s.obj:", "across"},
       nullptr},
      {"a convex 100,000-vertex polygon",
       write("s.obj", polygon),
       render({"s.obj"}),
       0,
       {},
       nullptr},
      {"mtllib naming a FIFO",
       shell("mkfifo m.mtl"),
       render({"fifo.obj"}),
       0,
       {"m.mtl", "is a FIFO"},
       nullptr},
      {"mtllib naming /dev/zero",
       shell("ln -s /dev/zero z.mtl"),
       render({"z.obj"}),
       0,
       {"z.mtl", "character device"},
       nullptr},
      {"absurd material values",
       write("s.obj", "mtllib bad.mtl\nusemtl a\n" + triangle),
       render({"s.obj"}),
       0,
       {"bad.mtl:2:", "Kd", "bad.mtl:4:", "Ke value 'inf'", "Ni 0"},
       nullptr},
      {"--fov 1e-30", nullptr, render({"--fov", "1e-30"}), 2, {"--fov"}, nullptr},
      {"--eye at 1e20 (embree)",
       nullptr,
       render({"--stage", "embree", "--eye", "0,1,1e20", "--target", "0,1,0"}),
       2,
       {"1e+20", "4e12"},
       nullptr},
      {"a scene 1e12 across, default view",
       write("s.obj", "v 0 0 0\nv 1e12 0 0\nv 0 1e12 0\nf 1 2 3\n"),
       render({"s.obj"}),
       0,
       {},
       nullptr},
      {"a million copies of one triangle",
       write("s.obj", million_copies),
       render({"s.obj", "--stage", "octree"}),
       0,
       {},
       nullptr},
      {"a GLB whose JSON chunk claims 4 GB",
       write("s.glb", std::string("glTF\2\0\0\0\x18\0\0\0\xff\xff\xff\xffJSON{}  ", 24)),
       render({"s.glb"}),
       2,
       {"s.glb", "claims 4294967295 bytes"},
       nullptr},
      {"a glTF whose buffer names /dev/zero",
       [write](const tests::TempDir& dir) {
         write("s.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 8, )"
                         R"("uri": "z.bin"}]})")(dir);
         ASSERT_EQ(std::system(("ln -s /dev/zero " + dir.file("z.bin")).c_str()), 0);
       },
       render({"s.gltf"}),
       2,
       {"z.bin", "character device"},
       nullptr},
      {"a glTF accessor of 2^31 vertices in a 36-byte buffer",
       write("s.gltf",
             R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],)"
             R"( "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "accessors": )"
             R"([{"bufferView": 0, "componentType": 5126, "count": 2147483648, "type": "VEC3"}],)"
             R"( "bufferViews": [{"buffer": 0, "byteLength": 36}], "buffers": [{"byteLength": )"
             R"(36, "uri": "data:application/octet-stream;base64,)"
             R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})"),
       render({"s.gltf"}),
       2,
       {"s.gltf", "2147483648 elements do not fit"},
       nullptr},
      {"a PLY header claiming 2^40 vertices",
       write("s.ply",
             "ply\nformat binary_little_endian 1.0\nelement vertex 1099511627776\n"
             "property float x\nproperty float y\nproperty float z\nend_header\n"),
       render({"s.ply"}),
       2,
       {"s.ply:3:", "1099511627776 vertices"},
       nullptr},
      {"a PLY face whose list claims 3 billion corners (Assimp sized it first)",
       write("s.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
             "property float y\nproperty float z\nelement face 1\n"
             "property list uint int vertex_indices\nend_header\n"
             "0 0 0\n1 0 0\n0 1 0\n3111111111 0 1 2\n"),
       render({"s.ply"}),
       2,
       {"s.ply:13:", "a list of 3111111111 values, but the line holds 3 more"},
       nullptr},
      {"a PLY face index out of range",
       write("s.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
             "property float y\nproperty float z\nelement face 1\n"
             "property list uchar int vertex_indices\nend_header\n"
             "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
       render({"s.ply"}),
       2,
       {"s.ply", "vertex index 3 is out of range"},
       nullptr},
      {"a scene of unknown format (.stl)",
       write("s.stl", "solid"),
       render({"s.stl"}),
       2,
       {"s.stl", "unknown scene format"},
       nullptr},
      {"--light at 1e30",
       nullptr,
       render({"--light", "1e30,0,0"}),
       2,
       {"--light", "4e12"},
       nullptr},
      {"--light of intensity 1e38",
       nullptr,
       render({"--light", "0,2,2,1e38"}),
       2,
       {"--light", "intensity"},
       nullptr},
      {"-o /dev/null",
       nullptr,
       render({"-o", "/dev/null"}),
       0,
       {},
       [](const tests::TempDir&) {
         return std::filesystem::is_character_file("/dev/null") ? "" : "/dev/null replaced";
       }},
      {"-o a directory",
       shell("mkdir out.png"),
       render({}),
       1,
       {"out.png: is a directory"},
       nullptr},
      {"-o a FIFO with no reader",
       shell("rm -f out.png && mkfifo out.png"),
       render({}),
       1,
       {"out.png: is a FIFO with no reader"},
       nullptr},
      {"-o /dev/full",
       nullptr,
       render({"-o", "/dev/full"}),
       1,
       {"/dev/full", "No space left"},
       nullptr},
      {"--stats to a directory",
       shell("mkdir s.json"),
       render({"--stats", "s.json"}),
       1,
       {"s.json: is a directory"},
       nullptr},
      {"-o a symlink",
       shell("echo old > target.png && ln -s target.png out.png"),
       render({}),
       0,
       {},
       [](const tests::TempDir& dir) {
         if (!std::filesystem::is_symlink(dir.file("out.png"))) return std::string("link gone");
         return read_file(dir.file("target.png")).substr(1, 3) == "PNG"
                    ? std::string()
                    : std::string("target not written");
       }},
      {"-o a file of mode 600",
       shell("echo x > out.png && chmod 600 out.png"),
       render({}),
       0,
       {},
       [](const tests::TempDir& dir) {
         const auto perms = std::filesystem::status(dir.file("out.png")).permissions();
         return perms == (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write)
                    ? std::string()
                    : std::string("mode changed");
       }},
      {"compare: a PFM header claiming 32768x32768",
       shell("printf 'PF\\n32768 32768\\n-1.0\\n0123456789abcdef' > a.pfm"),
       {"compare", "a.pfm", "a.pfm"},
       2,
       {"a.pfm", "each edge may be 1 to 16384"},
       nullptr},
      {"compare: a 36-byte PFM claiming 16000x16000",
       shell("printf 'PF\\n16000 16000\\n-1.0\\n0123456789abcdef' > a.pfm"),
       {"compare", "a.pfm", "a.pfm"},
       2,
       {"a.pfm", "PFM header says 16000x16000"},
       nullptr},
      {"compare: a directory",
       shell("mkdir d"),
       {"compare", "d", "d"},
       2,
       {"is a directory"},
       nullptr},
      {"compare: an EXR cut inside its header",
       shell("printf 'v/1\\001\\002\\000\\000\\000chan' > a.exr"),
       {"compare", "a.exr", "a.exr"},
       2,
       {"a.exr", "not a readable EXR", "inside a name"},
       nullptr},
      {"compare: text named .exr",
       shell("echo hello > a.exr"),
       {"compare", "a.exr", "a.exr"},
       2,
       {"a.exr", "not an EXR image"},
       nullptr},
      {"-o a directory named .exr",
       shell("mkdir out.exr"),
       render({"-o", "out.exr"}),
       1,
       {"out.exr: is a directory"},
       nullptr},
      {"--exposure nan",
       nullptr,
       render({"--exposure", "nan"}),
       2,
       {"--exposure 'nan'", "-20 to 20"},
       nullptr},
      {"--tonemap unknown",
       nullptr,
       render({"--tonemap", "aces2"}),
       2,
       {"--tonemap 'aces2'", "none, filmic"},
       nullptr},
  };
}

TEST(HostileInput, CatalogueExitsAndSaysWhy) {
  const char* catalogue_path = std::getenv("TRACELAB_CATALOGUE");
  std::ostringstream table;
  table << "| case | command | exit | message |\n|---|---|---:|---|\n";
  int cases = 0;
  for (HostileCase& c : hostile_cases()) {
    SCOPED_TRACE(c.name);
    const tests::TempDir dir;
    dir.write("bad.mtl", "newmtl a\nKd -1 0.5 nan\nKs 1e30 0 0\nKe inf 0 0\nNi 0\nillum 99\n");
    dir.write("z.obj", "mtllib z.mtl\n" + three_vertices("0 1 0"));
    dir.write("fifo.obj", "mtllib m.mtl\n" + three_vertices("0 1 0"));
    if (c.setup) c.setup(dir);
    const CliResult run = run_tracelab(dir, c.args, "timeout -s KILL 60");
    ++cases;
    EXPECT_EQ(run.exit_code, c.exit_code) << "stderr: " << run.err;
    for (const std::string& word : c.words)
      EXPECT_TRUE(contains(run.err, word)) << "stderr: " << run.err << "should say: " << word;
    if (c.exit_code != 0) {
      EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line: " << run.err;
    }
    if (c.check) {
      EXPECT_EQ(c.check(dir), "");
    }
    std::string command = "tracelab";
    for (const std::string& arg : c.args)
      command += " " + (arg.size() > 40 ? arg.substr(0, 12) + "..." : arg);
    std::string message = run.err.empty() ? "(nothing)" : run.err;
    while (!message.empty() && message.back() == '\n') message.pop_back();
    for (char& ch : message)
      if (ch == '\n') ch = ' ';
    if (message.size() > 220) message = message.substr(0, 220) + "...";
    for (const std::string& from : {std::string("|")})
      for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + 2))
        message.replace(at, 1, "\\|");
    table << "| " << c.name << " | `" << command << "` | " << run.exit_code << " | " << message
          << " |\n";
  }
  if (catalogue_path) {
    std::ofstream out(catalogue_path);
    out << "# Hostile inputs: what tracelab answers\n\n"
        << "Made by `scripts/hostile_inputs_table.sh` from the cases of "
        << "`HostileInput.CatalogueExitsAndSaysWhy` (tests/cli_test.cpp), which assert each "
        << "exit status and the words of each message; run in a temporary folder.\n\n"
        << table.str() << "\n"
        << cases << " cases.\n";
  }
}

// A full disk: a tmpfs of 32 KB (needs root, as CI runs; skipped otherwise).
// The good file stays as it was, the exit status is 1, no temporary is left.
TEST(HostileInput, FullDiskKeepsTheOldFile) {
  const tests::TempDir dir;
  const std::string disk = dir.file("disk");
  std::filesystem::create_directory(disk);
  if (std::system(
          ("mount -t tmpfs -o size=32k tmpfs " + shell_quoted(disk) + " 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const CliResult first =
      run_tracelab(dir, {"render", "--width", "32", "--height", "24", "-o", "disk/good.png"});
  const std::string good = read_file(dir.file("disk/good.png"));
  const CliResult full = run_tracelab(dir, {"render", "--width", "400", "--height", "300", "-o",
                                            "disk/good.png", "--stats", "disk/s.json"});
  const std::string after = read_file(dir.file("disk/good.png"));
  size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(disk)) ++entries;
  std::system(("umount " + shell_quoted(disk)).c_str());
  EXPECT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_TRUE(contains(full.err, "No space left on device")) << full.err;
  EXPECT_EQ(after, good) << "the good file was replaced";
  EXPECT_EQ(entries, 1u) << "a temporary file was left on the full disk";
}

// Named views: --view picks one from --view-file (or a built-in) as the
// camera, exactly as the same --eye/--target/--up/--fov would.
TEST(Cli, RenderViewFromTheViewFileIsThatCamera) {
  const tests::TempDir dir;
  dir.write("views.txt",
            "# mine\neye=0.5,1.2,3 target=0,0.9,0 up=0,1,0 fov=50 name=left of centre\n");
  const std::vector<std::string> size = {"--width", "48", "--height", "36"};
  std::vector<std::string> by_name = {"render",    "-o",     "named.png",     "--view-file",
                                      "views.txt", "--view", "left of centre"};
  std::vector<std::string> by_flags = {"render",   "-o",      "flags.png", "--eye", "0.5,1.2,3",
                                       "--target", "0,0.9,0", "--fov",     "50"};
  by_name.insert(by_name.end(), size.begin(), size.end());
  by_flags.insert(by_flags.end(), size.begin(), size.end());
  ASSERT_EQ(run_tracelab(dir, by_name).exit_code, 0);
  ASSERT_EQ(run_tracelab(dir, by_flags).exit_code, 0);
  EXPECT_EQ(read_png(dir.file("named.png")), read_png(dir.file("flags.png")));
  const CliResult builtin = run_tracelab(dir, {"render", "-o", "b.png", "--width", "16", "--height",
                                               "12", "--view", "report: CornellBox-Water"});
  EXPECT_EQ(builtin.exit_code, 0) << builtin.err;
}

TEST(Cli, BadViewFileIsOneErrorNamingFileAndLine) {
  const tests::TempDir dir;
  const std::string good = "eye=0,0,1 target=0,0,0 up=0,1,0 fov=45 name=ok\n";
  dir.write("broken.txt", good + "eye=0,0,1 target=0,0,0\n");
  dir.write("nan.txt", "eye=nan,0,1 target=0,0,0 up=0,1,0 fov=45 name=x\n");
  dir.write("huge.txt", good + "eye=0,0,1 target=1e30,0,0 up=0,1,0 fov=45 name=x\n");
  dir.write("binary.txt", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  std::filesystem::create_directory(dir.file("folder"));
  const struct {
    std::vector<std::string> args;
    std::vector<std::string> says;
  } cases[] = {
      {{"--view-file", "missing.txt", "--view", "ok"}, {"missing.txt", "no such file"}},
      {{"--view-file", "folder", "--view", "ok"}, {"folder", "directory"}},
      {{"--view-file", "broken.txt", "--view", "ok"}, {"broken.txt:2", "up="}},
      {{"--view-file", "nan.txt", "--view", "x"}, {"nan.txt:1", "not a finite"}},
      {{"--view-file", "huge.txt", "--view", "ok"}, {"huge.txt:2", "beyond"}},
      {{"--view-file", "binary.txt", "--view", "ok"}, {"binary.txt:1", "not a text line"}},
      {{"--view-file", "broken.txt"}, {"broken.txt:2"}},
      {{"--view", "nowhere"}, {"--view 'nowhere'", "report: CornellBox-Water"}},
      {{"--view", "report: CornellBox-Water", "--eye", "0,0,3", "--target", "0,0,0"},
       {"--view", "--eye"}},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"render", "-o", "x.png", "--width", "8", "--height", "8"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    SCOPED_TRACE(args.back());
    expect_input_error(run_tracelab(dir, args), c.says);
  }
  expect_input_error(run_tracelab(dir, {"view", "--view-file", "nan.txt"}, kNoDisplay),
                     {"nan.txt:1"});
}

// What a user sees first in the viewer: lit, shaded surfaces (not a grey
// rectangle or a flat silhouette), for a bundled mesh without emitters and
// the shared scenes of issue 13 when they are there.
TEST(ViewerOnDisplay, FirstFrameShowsLitShadedSurfaces) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CI runs this under xvfb-run)";
  std::vector<std::string> scenes = {tests::scene_path("tests/sphere.obj")};
  for (const char* name : {"CornellBox-Water.obj", "sponza.obj", "dragon.obj"})
    if (tests::shared_scene_exists(name)) scenes.push_back(tests::shared_scene_path(name));
  const tests::TempDir dir;
  for (const std::string& scene : scenes) {
    SCOPED_TRACE(scene);
    const CliResult run =
        run_tracelab(dir, {"view", scene, "--frames", "1", "--screenshot", "first.png", "--width",
                           "320", "--height", "240", "--threads", "2"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(tests::shading_problem(read_png(dir.file("first.png"))), "");
  }
}

// --- EXR and tone mapping (issue 16) -----------------------------------------

const std::vector<std::string> kSmallFrame = {"--width", "40", "--height", "30", "--threads", "2"};

CliResult render_to(const tests::TempDir& dir, const std::string& output,
                    const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"render", "-o", output};
  args.insert(args.end(), kSmallFrame.begin(), kSmallFrame.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return run_tracelab(dir, args);
}

bool same_bits(const FloatImage& a, const FloatImage& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(glm::vec3)) == 0;
}

// -o x.exr holds the frame's linear radiance: the PFM's floats bit for bit,
// and the PNG's bytes are its encoding.
TEST(Cli, RenderExrIsTheFrameFloatImage) {
  const tests::TempDir dir;
  for (const char* name : {"f.exr", "f.pfm", "f.png"}) ASSERT_EQ(render_to(dir, name).exit_code, 0);
  const FloatImage exr = read_exr(dir.file("f.exr"));
  EXPECT_EQ(exr.width, 40);
  EXPECT_TRUE(same_bits(exr, read_pfm(dir.file("f.pfm"))));
  EXPECT_EQ(tone_map(exr, ToneMapping{}), read_png(dir.file("f.png")));
}

// The defaults spelled out change no byte; other settings give exactly
// tone_map of the frame's radiance.
TEST(Cli, RenderToneFlagsMapTheFloatImage) {
  const tests::TempDir dir;
  ASSERT_EQ(render_to(dir, "f.exr").exit_code, 0);
  ASSERT_EQ(render_to(dir, "plain.png").exit_code, 0);
  ASSERT_EQ(
      render_to(dir, "defaults.png", {"--exposure", "0", "--tonemap", "none", "--gamma", "2.2"})
          .exit_code,
      0);
  EXPECT_EQ(read_file(dir.file("plain.png")), read_file(dir.file("defaults.png")));
  const FloatImage linear = read_exr(dir.file("f.exr"));
  const ToneMapping tone{1.5f, ToneCurve::filmic, 1.8f};
  ASSERT_EQ(
      render_to(dir, "toned.png", {"--exposure", "1.5", "--tonemap", "filmic", "--gamma", "1.8"})
          .exit_code,
      0);
  const Image toned = read_png(dir.file("toned.png"));
  EXPECT_EQ(toned, tone_map(linear, tone));
  EXPECT_GT(count_differing_pixels(toned, read_png(dir.file("plain.png"))), 0);
}

TEST(Cli, BadToneValuesNameTheirFlag) {
  const tests::TempDir dir;
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> says;
  };
  const Case cases[] = {
      {{"--exposure", "nan"}, {"--exposure 'nan'", "-20 to 20"}},
      {{"--exposure", "1e30"}, {"--exposure '1e30'"}},
      {{"--exposure", "-inf"}, {"--exposure"}},
      {{"--exposure", "2stops"}, {"--exposure '2stops'"}},
      {{"--tonemap", "reinhard"}, {"--tonemap 'reinhard'", "none, filmic"}},
      {{"--gamma", "0"}, {"--gamma '0'", "0.2 to 5"}},
      {{"--gamma", "nan"}, {"--gamma"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args[1]);
    expect_input_error(render_to(dir, "x.png", c.args), c.says);
  }
  expect_input_error(run_tracelab(dir, {"view", "--tonemap", "x"}, kNoDisplay), {"--tonemap"});
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
}

TEST(Cli, CompareReadsExr) {
  const tests::TempDir dir;
  for (const char* name : {"f.exr", "f.pfm", "f.png"}) ASSERT_EQ(render_to(dir, name).exit_code, 0);
  const CliResult same = run_tracelab(dir, {"compare", "f.exr", "f.pfm"});
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_TRUE(contains(same.out, "psnr        inf (identical)")) << same.out;
  const CliResult png = run_tracelab(dir, {"compare", "f.png", "f.exr"});
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_TRUE(contains(png.out, "differing   0 of 1200")) << png.out;
}

// Hostile EXR files through the CLI: one line naming the file, exit 2.
TEST(Cli, HostileExrFilesAreRefused) {
  const tests::TempDir dir;
  ASSERT_EQ(render_to(dir, "good.exr").exit_code, 0);
  const std::string good = read_file(dir.file("good.exr"));
  dir.write("cut.exr", good.substr(0, good.size() / 2));
  dir.write("empty.exr", "");
  dir.write("text.exr", "this is not an image\n");
  std::string huge = good;
  huge.replace(huge.find("dataWindow") + 21, 16,
               std::string("\0\0\0\0\0\0\0\0\xff\xff\0\0\xff\xff\0\0", 16));  // 65536 x 65536
  dir.write("huge.exr", huge);
  std::filesystem::create_directory(dir.file("folder.exr"));
  for (const char* name : {"cut.exr", "empty.exr", "text.exr", "huge.exr", "folder.exr"}) {
    SCOPED_TRACE(name);
    expect_input_error(run_tracelab(dir, {"compare", name, "good.exr"}), {name});
  }
  expect_input_error(run_tracelab(dir, {"compare", "huge.exr", "good.exr"}),
                     {"65536x65536", "16384"});
}

// An EXR output that cannot be written: one line, non-zero, nothing left.
TEST(Cli, UnwritableExrOutputsFailCleanly) {
  const tests::TempDir dir;
  std::filesystem::create_directory(dir.file("folder.exr"));
  std::filesystem::create_symlink("/dev/full", dir.file("full.exr"));
  for (const char* name : {"folder.exr", "full.exr", "missing/dir/f.exr"}) {
    SCOPED_TRACE(name);
    const CliResult run = render_to(dir, name);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(contains(run.err, name)) << run.err;
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("folder.exr")));
}

// The viewer's screenshot with tone settings is the PNG `render` writes with
// the same flags (both map the frame's radiance with tracer::ToneMapper).
TEST(ViewerOnDisplay, ToneMappedScreenshotEqualsRender) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CI runs this under xvfb-run)";
  const tests::TempDir dir;
  const std::vector<std::string> tone = {"--exposure", "-1.5",    "--tonemap",
                                         "filmic",     "--gamma", "2"};
  std::vector<std::string> view = {"view", "--frames", "2", "--screenshot", "view.png"};
  view.insert(view.end(), kSmallFrame.begin(), kSmallFrame.end());
  view.insert(view.end(), tone.begin(), tone.end());
  const CliResult run = run_tracelab(dir, view);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_EQ(render_to(dir, "render.png", tone).exit_code, 0);
  ASSERT_EQ(render_to(dir, "plain.png").exit_code, 0);
  const Image shot = read_png(dir.file("view.png"));
  EXPECT_EQ(shot, read_png(dir.file("render.png")));
  EXPECT_GT(count_differing_pixels(shot, read_png(dir.file("plain.png"))), 0);
}

}  // namespace
}  // namespace tracer
