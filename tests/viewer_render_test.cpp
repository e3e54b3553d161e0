// The viewer's window and pictures, end to end under xvfb-run (Xvfb with Mesa's software
// OpenGL): each named camera's picture of the default scene with a little food has the asked
// size and shows the arm (and, from the top, the food) where it should be; the HUD draws; a
// key log driven through the viewer records a key log whose headless replay has the viewer's
// trace hash; no display and bad options are clear errors.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdint>
#include <regex>

#include <unistd.h>

#include "test_util.hpp"

namespace feedsim {
namespace {

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // top row first
  // Pixels in the box [x0, x1) x [y0, y1) (fractions of the size) for which `pick(r, g, b)` holds.
  template <typename Pick>
  int count(double x0, double y0, double x1, double y1, Pick pick) const {
    int n = 0;
    for (int y = static_cast<int>(y0 * height); y < static_cast<int>(y1 * height); ++y)
      for (int x = static_cast<int>(x0 * width); x < static_cast<int>(x1 * width); ++x) {
        const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
        n += pick(p[0], p[1], p[2]) ? 1 : 0;
      }
    return n;
  }
};

Picture readPng(const std::string& path) {
  Picture pic;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return pic;
  image.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr)) return pic;
  pic.width = static_cast<int>(image.width);
  pic.height = static_cast<int>(image.height);
  pic.rgb = std::move(buffer);
  return pic;
}

// The arm's carbon links: dark and grey (nothing else in the scene is both).
bool armColour(int r, int g, int b) { return std::max({r, g, b}) < 90 && std::max({r, g, b}) - std::min({r, g, b}) < 20; }
// The food on the plate: orange.
bool foodColour(int r, int g, int b) { return r > 100 && r > 1.45 * g && g > b + 25; }

// xvfb-run on a free display from one that depends on the process: tests running at once (ctest -j)
// do not race for the same display number.
std::string xvfb() {
  return "xvfb-run -a -n " + std::to_string(200 + getpid() % 700) + " -s '-screen 0 640x480x24' ";
}

test::CommandResult view(const std::string& args) { return test::shell(xvfb() + FEEDSIM_BIN_DIR "/feedsim view " + args); }

std::string traceHash(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("trace sha256 ([0-9a-f]{64})")) ? m[1].str() : "";
}

class ViewerRender : public ::testing::Test {
 protected:
  void SetUp() override {
    if (test::shell("command -v xvfb-run").exit_code != 0)
      FAIL() << "xvfb-run is missing: tools/setup.sh installs xvfb (make test runs it)";
  }
};

TEST_F(ViewerRender, EachNamedCameraShowsTheArmAndTheTopOneTheFood) {
  const std::string dir = test::tempDir();
  for (const std::string camera : {"side", "top", "user"}) {
    const std::string png = dir + "/" + camera + ".png";
    const auto r = view("--set food.volume_ml=30 --frames 3 --ticks-per-frame 1 --size 320x240 --no-hud --quiet --camera " +
                        camera + " --screenshot " + png);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Picture pic = readPng(png);
    ASSERT_EQ(pic.width, 320) << camera;
    ASSERT_EQ(pic.height, 240) << camera;
    // the arm where each camera sees it: the middle from the side, the lower right from above
    // (the arm stands at the plate's right, -y), the upper right from the user's eyes
    const double x0 = camera == "side" ? 0.3 : 0.6, y0 = camera == "top" ? 0.6 : camera == "side" ? 0.3 : 0.0;
    const double x1 = camera == "side" ? 0.8 : 1.0, y1 = camera == "user" ? 0.5 : camera == "side" ? 0.8 : 1.0;
    const int arm = pic.count(x0, y0, x1, y1, armColour);
    EXPECT_GT(arm, camera == "top" ? 100 : 400) << camera << ": arm-coloured pixels where the arm is";
    EXPECT_LT(pic.count(0, 0, 1, 1, armColour), 320 * 240 / 2) << camera << ": more than half the picture is arm-coloured";
    const int food = pic.count(0.25, 0.2, 0.75, 0.8, foodColour);
    if (camera == "top") {
      EXPECT_GT(food, 300) << "food-coloured pixels over the plate";
      EXPECT_LT(pic.count(0, 0, 0.4, 0.4, armColour), 20) << "arm-coloured pixels at the plate's far left";
    }
  }
}

TEST_F(ViewerRender, TheHudDrawsOverThePicture) {
  const std::string dir = test::tempDir();
  const std::string plain = dir + "/plain.png", hud = dir + "/hud.png";
  ASSERT_EQ(view("--frames 2 --size 480x360 --quiet --no-hud --screenshot " + plain).exit_code, 0);
  const auto r = view("--frames 2 --size 480x360 --quiet --screenshot " + hud);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Picture a = readPng(plain), b = readPng(hud);
  ASSERT_EQ(b.width, 480);
  int differ_hud = 0;  // pixels changed in the bottom left third, where the HUD is
  for (int y = a.height * 3 / 4; y < a.height; ++y)
    for (int x = 0; x < a.width / 3; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 3;
      differ_hud += (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2]) ? 1 : 0;
    }
  EXPECT_GT(differ_hud, 1000) << "the HUD drew nothing";
}

// A key log played by the viewer (Record held, a jog, Eat) with --record and --trace: the recorded
// log replays headless to the trace hash the viewer printed, and its trace file has that hash.
TEST_F(ViewerRender, RecordedKeysReplayToTheViewersTrace) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/in.keys", "0.1 jog+x down\n0.6 jog+x up\n0.7 record down\n0.8 record up\n0.9 eat down\n1.5 eat up\n");
  const auto r = view(dir + "/in.keys --frames 120 --size 200x150 --no-hud --record " + dir + "/out.keys --trace " + dir + "/view.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string hash = traceHash(r.out);
  ASSERT_FALSE(hash.empty()) << r.out;
  const std::string keys = test::readFile(dir + "/out.keys");
  EXPECT_NE(keys.find("# duration: 2.39999"), std::string::npos) << keys;  // 120 frames of 2 ticks (a sum of 0.01 s)
  EXPECT_NE(keys.find("jog+x down"), std::string::npos) << keys;
  const auto replay = test::run("feedsim", "replay " + dir + "/out.keys --no-progress");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(traceHash(replay.out), hash);
  const auto sum = test::shell("sha256sum " + dir + "/view.csv");
  EXPECT_EQ(sum.out.substr(0, 64), hash);
}

TEST_F(ViewerRender, NoDisplayAndBadOptionsAreClearErrors) {
  const auto r = test::shell("env -u DISPLAY -u WAYLAND_DISPLAY " FEEDSIM_BIN_DIR "/feedsim view --frames 1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("feedsim: error: cannot open a window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  const auto camera = test::run("feedsim", "view --camera front");
  EXPECT_EQ(camera.exit_code, 1);
  EXPECT_NE(camera.err.find("--camera: expected side, top or user (got 'front')"), std::string::npos) << camera.err;
  const auto shot = test::run("feedsim", "view --screenshot x.png");
  EXPECT_EQ(shot.exit_code, 1);
  EXPECT_NE(shot.err.find("--screenshot needs --frames N"), std::string::npos) << shot.err;
  const auto keys = test::run("feedsim", "view --set viewer.keys.eta='\"E\"' --frames 1");
  EXPECT_EQ(keys.exit_code, 1);
  EXPECT_NE(keys.err.find("viewer.keys.eta: unknown action"), std::string::npos) << keys.err;
  const std::string dir = test::tempDir();
  const auto neither = test::run("feedsim", "view " + test::writeFile(dir + "/x.lua", "local x = \n"));
  EXPECT_EQ(neither.exit_code, 1);
  EXPECT_NE(neither.err.find("is neither a scene"), std::string::npos) << neither.err;
}

}  // namespace
}  // namespace feedsim
