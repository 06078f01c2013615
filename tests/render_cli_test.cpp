// fishsim render and view, run as a user would: headless PNG (size, the fish where expected, a
// golden image), video (frame count), the trajectory plot, a texture file, the draw switches,
// bad input (exit 2, nothing written), and the viewer under xvfb-run; a school (every fish drawn,
// framed whole, every path plotted, the level of detail, the viewer with many fish).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "exec_util.h"
#include "fish/render/image.h"

namespace fish::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSrc = FISH_SOURCE_DIR;
const std::string kCruise = kSrc + "/config/scenarios/tu_cruise.yaml";
const std::string kGolden = kSrc + "/tests/golden/render/cruise_side_t5.png";
// lighthill_school.yaml cut down to stay fast: 20 fish (or `count`) swimming for 2 s.
std::string School(int count = 20) {
  return kSrc +
         "/config/scenarios/lighthill_school.yaml --set school.count=" + std::to_string(count) +
         " --set simulation.duration=2";
}

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fishsim_render_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  ExecResult Run(const std::string& args) const { return Exec(args, dir_); }
  // Files in the scratch folder other than captured stderr.
  int FileCount() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename().string().rfind("stderr_", 0) != 0) ++n;
    return n;
  }
  fs::path dir_;
};

// Largest colour difference of a pixel from a reference, 0-255.
int Diff(const render::Image& im, int x, int y, const std::uint8_t* ref) {
  const std::uint8_t* p = im.at(x, y);
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{p[c]} - int{ref[c]}));
  return d;
}

// Fraction of pixels in [x0,x1) x [y0,y1) that differ from the same row's leftmost pixel (the
// background gradient) by more than 40.
double ForegroundFraction(const render::Image& im, int x0, int x1, int y0, int y1) {
  int n = 0, fg = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) fg += Diff(im, x, y, im.at(0, y)) > 40;
  return static_cast<double>(fg) / n;
}

TEST_F(RenderCli, PngHeadlessShowsTheFishInTheMiddle) {
  const ExecResult r =
      Run("render " + kCruise + " --png " + P("f.png") + " --time 5 --size 320x180 --no-floor");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("t = 5 s"), std::string::npos) << r.out;
  auto im = render::LoadImage(P("f.png"));
  ASSERT_TRUE(im.ok()) << im.error().message;
  EXPECT_EQ(im.value().width, 320);
  EXPECT_EQ(im.value().height, 180);
  // The side view keeps the centre of mass in the middle: the fish fills much of the middle
  // band and none of the picture's top and bottom strips.
  EXPECT_GT(ForegroundFraction(im.value(), 120, 200, 84, 96), 0.7);
  EXPECT_LT(ForegroundFraction(im.value(), 0, 320, 0, 20), 0.01);
  EXPECT_LT(ForegroundFraction(im.value(), 0, 320, 160, 180), 0.01);
  EXPECT_FALSE(fs::exists(P("f.png.tmp")));
}

// render and view run in the display module (tools/fishsim/display_commands.h): every argument
// reaches it as typed, `--` and a scenario after it included; `--help` lists render's own
// options, and `fishsim --help` still lists both commands.
TEST_F(RenderCli, TheDisplayModuleTakesEveryArgumentAsTyped) {
  const ExecResult r = Run("render --size=64x48 --png " + P("f.png") + " --quiet -- " + kCruise +
                           " --set simulation.duration=0.1");
  EXPECT_NE(r.status, 0) << "after --, --set is a positional";
  const ExecResult ok = Run("render --size=64x48 --png " + P("f.png") +
                            " --set simulation.duration=0.1 --quiet -- " + kCruise);
  ASSERT_EQ(ok.status, 0) << ok.err;
  auto im = render::LoadImage(P("f.png"));
  ASSERT_TRUE(im.ok());
  EXPECT_EQ(im.value().width, 64);
  EXPECT_EQ(im.value().height, 48);
  const ExecResult dashes = Run("render -- " + kCruise);  // the module's own refusal
  EXPECT_EQ(dashes.status, 2);
  EXPECT_NE(dashes.err.find("nothing to write"), std::string::npos) << dashes.err;
  const ExecResult help = Run("render --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--png"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--tessellation"), std::string::npos) << help.out;
  const ExecResult top = Run("--help");
  EXPECT_NE(top.out.find("render"), std::string::npos);
  EXPECT_NE(top.out.find("view"), std::string::npos);
  const ExecResult bad = Run("view --no-such-option " + kCruise);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("fishsim view: "), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("(see fishsim view --help)"), std::string::npos) << bad.err;
}

TEST_F(RenderCli, PngMatchesTheGoldenImage) {
  // tests/golden/render/cruise_side_t5.png: regenerate with tools/update_goldens.sh
  // (docs/testing.md).
  const ExecResult r =
      Run("render " + kCruise + " --png " + P("f.png") + " --time 5 --size 320x180");
  ASSERT_EQ(r.status, 0) << r.err;
  auto got = render::LoadImage(P("f.png"));
  auto want = render::LoadImage(kGolden);
  ASSERT_TRUE(got.ok() && want.ok()) << kGolden;
  ASSERT_EQ(got.value().width, want.value().width);
  ASSERT_EQ(got.value().height, want.value().height);
  // Rasterisation may differ by a pixel along edges between Mesa builds: compare the mean
  // difference and the share of pixels that differ visibly.
  double sum = 0;
  int off = 0;
  const int n = got.value().width * got.value().height;
  for (int y = 0; y < got.value().height; ++y)
    for (int x = 0; x < got.value().width; ++x) {
      const int d = Diff(got.value(), x, y, want.value().at(x, y));
      sum += d;
      off += d > 48;
    }
  EXPECT_LT(sum / n, 2.0);
  EXPECT_LT(static_cast<double>(off) / n, 0.01);
}

TEST_F(RenderCli, DrawSwitchesChangeThePicture) {
  const std::string base = "render " + kCruise + " --time 3 --size 200x120 --no-floor --png ";
  ASSERT_EQ(Run(base + P("a.png")).status, 0);
  for (const char* flag : {"--wireframe", "--no-fins", "--nodes", "--no-texture", "--trail",
                           "--view top", "--view front", "--view follow"}) {
    const ExecResult r = Run(base + P("b.png") + " " + flag);
    ASSERT_EQ(r.status, 0) << flag << ": " << r.err;
    EXPECT_NE(Slurp(P("a.png")), Slurp(P("b.png"))) << flag << " changed nothing";
  }
}

TEST_F(RenderCli, TextureFileIsMappedOntoTheSkin) {
  ASSERT_TRUE(render::WritePng(P("red.png"), render::Image::Filled(64, 32, 3, 220, 20, 20)).ok());
  const ExecResult r = Run("render " + kCruise + " --time 2 --size 320x180 --no-floor --texture " +
                           P("red.png") + " --png " + P("f.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const render::Image im = render::LoadImage(P("f.png")).value();
  // The middle of the body is lit red: red well above green and blue.
  const std::uint8_t* p = im.at(160, 92);
  EXPECT_GT(int{p[0]}, int{p[1]} + 40) << int{p[0]} << " " << int{p[1]} << " " << int{p[2]};
  EXPECT_GT(int{p[0]}, int{p[2]} + 40);
}

TEST_F(RenderCli, VideoHasOneFramePerStepOfOneOverFps) {
  const ExecResult r = Run("render " + kCruise + " --video " + P("v.mp4") +
                           " --duration 1 --fps 10 --size 160x90 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("11 frames"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(P("v.mp4")));
  EXPECT_FALSE(fs::exists(P("v.mp4.tmp")));
  const std::string probe =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 " +
      P("v.mp4") + " > " + P("probe.txt");
  ASSERT_EQ(std::system(probe.c_str()), 0);
  EXPECT_EQ(Slurp(P("probe.txt")), "160,90,11\n");
}

// Ctrl-C (SIGINT to fishsim's whole process group, as a terminal sends it) or SIGTERM while a
// video is made: exit 130 / 143, and the video is a valid MP4 of exactly the frames made so far
// (ffprobe counts them), moved into place with no .tmp left.
TEST_F(RenderCli, ASignalFinishesAShorterValidVideo) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string name = sig == SIGINT ? "int" : "term";
    const std::string video = P(name + ".mp4"), err = P(name + ".err");
    const std::string scenario = kCruise, set = "simulation.duration=1000";
    const pid_t pid = fork();
    if (pid == 0) {
      setpgid(0, 0);  // a process group of its own, as a terminal's foreground job
      const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int o = open("/dev/null", O_WRONLY);
      if (e < 0 || o < 0 || dup2(e, 2) < 0 || dup2(o, 1) < 0) _exit(125);
      execl(FISHSIM_EXE, FISHSIM_EXE, "render", scenario.c_str(), "--set", set.c_str(), "--size",
            "64x48", "--video", video.c_str(), static_cast<char*>(nullptr));
      _exit(126);
    }
    ASSERT_GT(pid, 0);
    // Signalled once the progress line shows the first frame (at most 60 s): as early as a
    // user's Ctrl-C can be, while ffmpeg may still be starting (through a shell and setsid(1)
    // it could then die of the signal itself; the sanitizer run's preloaded Mesa driver, which
    // slows every exec, made that 10 runs in 10).
    for (int k = 0; k < 6000 && Slurp(err).find("frame 1/") == std::string::npos; ++k)
      usleep(10000);
    ASSERT_EQ(kill(sig == SIGINT ? -pid : pid, sig), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << Slurp(err);
    EXPECT_EQ(WEXITSTATUS(status), sig == SIGINT ? 130 : 143) << Slurp(err);
    ASSERT_TRUE(fs::exists(video)) << Slurp(err);
    EXPECT_FALSE(fs::exists(video + ".tmp"));
    const std::string probe =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames -of csv=p=0 " +
        video + " > " + P("probe.txt");
    ASSERT_EQ(std::system(probe.c_str()), 0);
    const int frames = std::stoi(Slurp(P("probe.txt")));
    EXPECT_GE(frames, 1);
    EXPECT_LT(frames, 30001);
    EXPECT_NE(Slurp(err).find("interrupted after " + std::to_string(frames) + " of 30001 frames"),
              std::string::npos)
        << Slurp(err);
  }
}

TEST_F(RenderCli, PlotDrawsThePath) {
  const ExecResult r = Run("render " + kSrc + "/config/scenarios/tu_zigzag.yaml --plot " +
                           P("p.png") + " --size 640x360");
  ASSERT_EQ(r.status, 0) << r.err;
  const render::Image im = render::LoadImage(P("p.png")).value();
  EXPECT_EQ(im.width, 640);
  int path = 0, turn_start = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.at(x, y);
      path += p[0] == 30 && p[1] == 90 && p[2] == 170;
      turn_start += p[0] == 40 && p[1] == 170 && p[2] == 60;
    }
  EXPECT_GT(path, 500);        // the blue path
  EXPECT_GT(turn_start, 100);  // green turn-start dots (zigzag turns four times)
}

// Pixels that differ from the same row's leftmost pixel by more than 40 (as ForegroundFraction),
// counted per column band: bands[b] of n equal bands across the picture.
std::vector<int> ForegroundByBand(const render::Image& im, int n) {
  std::vector<int> bands(static_cast<size_t>(n), 0);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      bands[static_cast<size_t>(x * n / im.width)] += Diff(im, x, y, im.at(0, y)) > 40;
  return bands;
}

TEST_F(RenderCli, SchoolPngDrawsEveryFish) {
  // The same view at the same distance (12 body lengths from the centre looked at): 20 fish
  // against one. The school covers more pixels, spread across the picture.
  const std::string view = " --time 1 --size 320x180 --no-floor --distance 12 --png ";
  const ExecResult many = Run("render " + School() + view + P("many.png"));
  ASSERT_EQ(many.status, 0) << many.err;
  EXPECT_NE(many.out.find("png: 20 fish"), std::string::npos) << many.out;
  const ExecResult one = Run("render " + School(1) + view + P("one.png"));
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(Slurp(P("many.png")), Slurp(P("one.png")));
  const std::vector<int> a = ForegroundByBand(render::LoadImage(P("many.png")).value(), 8);
  const std::vector<int> b = ForegroundByBand(render::LoadImage(P("one.png")).value(), 8);
  int pixels_a = 0, pixels_b = 0, bands_a = 0, bands_b = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    pixels_a += a[k];
    pixels_b += b[k];
    bands_a += a[k] > 20;
    bands_b += b[k] > 20;
  }
  EXPECT_GT(pixels_b, 50);            // the lone fish is there
  EXPECT_GT(pixels_a, 4 * pixels_b);  // and the school is many fish
  EXPECT_GE(bands_a, 5) << "fish in only " << bands_a << " of 8 column bands";
  EXPECT_LE(bands_b, 2);
}

TEST_F(RenderCli, SchoolIsFramedWholeByEveryFixedView) {
  // Without --distance the side, top and front views fit the sphere around every fish: fish in
  // the middle of the picture, none cut by its edges.
  for (const char* view : {"side", "top", "front"}) {
    const ExecResult r = Run("render " + School() + " --time 1 --size 320x180 --no-floor --view " +
                             view + " --png " + P("f.png"));
    ASSERT_EQ(r.status, 0) << view << ": " << r.err;
    EXPECT_NE(r.out.find("20 fish, 20 in view"), std::string::npos) << view << ": " << r.out;
    const render::Image im = render::LoadImage(P("f.png")).value();
    // Foreground pixels in the whole picture and in its middle (a margin of an eighth).
    const double all = ForegroundFraction(im, 0, 320, 0, 180) * 320 * 180;
    const double middle = ForegroundFraction(im, 40, 280, 22, 158) * 240 * 136;
    EXPECT_GT(all, 40) << view;
    EXPECT_GT(middle, 0.97 * all) << view;
    EXPECT_EQ(ForegroundFraction(im, 0, 320, 0, 8), 0.0) << view;
    EXPECT_EQ(ForegroundFraction(im, 0, 320, 172, 180), 0.0) << view;
    EXPECT_EQ(ForegroundFraction(im, 1, 8, 0, 180), 0.0) << view;
    EXPECT_EQ(ForegroundFraction(im, 312, 320, 0, 180), 0.0) << view;
  }
}

TEST_F(RenderCli, SchoolLevelOfDetailIsAutomaticUnlessGiven) {
  // 20 fish framed whole are small on screen: 3 steps a patch (216 triangles each) rather
  // than the lone fish's 20 (9600); --tessellation 5 gives every fish 600.
  const std::string base = "render " + School() + " --time 1 --size 320x180 --png " + P("f.png");
  const ExecResult automatic = Run(base);
  ASSERT_EQ(automatic.status, 0) << automatic.err;
  EXPECT_NE(automatic.out.find("20 in view, 4320 skin triangles"), std::string::npos)
      << automatic.out;
  const ExecResult given = Run(base + " --tessellation 5");
  ASSERT_EQ(given.status, 0) << given.err;
  EXPECT_NE(given.out.find("20 in view, 12000 skin triangles"), std::string::npos) << given.out;
}

TEST_F(RenderCli, SchoolPlotDrawsEveryPath) {
  const ExecResult r = Run("render " + School() + " --plot " + P("p.png") + " --size 640x360");
  ASSERT_EQ(r.status, 0) << r.err;
  const render::Image im = render::LoadImage(P("p.png")).value();
  // Fish 0's blue path and the others' in a cycle of six pale colours.
  const std::uint8_t others[6][3] = {{120, 160, 215}, {140, 195, 150}, {205, 160, 205},
                                     {200, 175, 120}, {125, 195, 200}, {215, 150, 150}};
  int fish0 = 0, count[6] = {};
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.at(x, y);
      fish0 += p[0] == 30 && p[1] == 90 && p[2] == 170;
      for (int c = 0; c < 6; ++c)
        count[c] += p[0] == others[c][0] && p[1] == others[c][1] && p[2] == others[c][2];
    }
  EXPECT_GT(fish0, 20);
  for (int c = 0; c < 6; ++c) EXPECT_GT(count[c], 20) << "colour " << c;
}

struct BadRender {
  const char* name;
  const char* args;  // after "render"; {out} is the scratch folder
  const char* message;
};
void PrintTo(const BadRender& b, std::ostream* os) { *os << b.name; }

class BadRenderInput : public RenderCli, public ::testing::WithParamInterface<BadRender> {};

TEST_P(BadRenderInput, ExitsTwoAndWritesNothing) {
  std::string args = GetParam().args;
  for (size_t at; (at = args.find("{out}")) != std::string::npos;)
    args.replace(at, 5, dir_.string());
  for (size_t at; (at = args.find("{cruise}")) != std::string::npos;) args.replace(at, 8, kCruise);
  const ExecResult r = Run("render " + args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(FileCount(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadRenderInput,
    ::testing::Values(
        BadRender{"NoOutput", "{cruise}", "nothing to write"},
        BadRender{"SizeTooSmall", "{cruise} --png {out}/a.png --size 10x10", "--size 10x10"},
        BadRender{"SizeNotWxH", "{cruise} --png {out}/a.png --size big", "expected WIDTHxHEIGHT"},
        BadRender{"OddVideoSize", "{cruise} --video {out}/a.mp4 --size 321x180",
                  "even width and height"},
        BadRender{"TimeAfterEnd", "{cruise} --png {out}/a.png --time 999",
                  "after the scenario's end"},
        BadRender{"DurationTooLong", "{cruise} --video {out}/a.mp4 --duration 999",
                  "longer than the scenario"},
        BadRender{"MissingFolder", "{cruise} --png {out}/no/such/a.png", "does not exist"},
        BadRender{"MissingTexture", "{cruise} --png {out}/a.png --texture {out}/none.png",
                  "none.png"},
        BadRender{"UnknownView", "{cruise} --png {out}/a.png --view sideways", "--view"},
        BadRender{"MissingScenario", "{out}/missing.yaml --png {out}/a.png", "missing.yaml"},
        BadRender{"BadOverride", "{cruise} --png {out}/a.png --set water.viscosity=-1",
                  "viscosity"}),
    [](const ::testing::TestParamInfo<BadRender>& p) { return std::string(p.param.name); });

bool HaveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

TEST_F(RenderCli, ViewerRunsUnderXvfbAndSavesARunnableScenario) {
  ASSERT_TRUE(HaveXvfb()) << "xvfb-run is needed (tools/install_deps.sh installs xvfb)";
  const std::string exe = FISHSIM_EXE;
  const std::string cmd =
      "cd " + dir_.string() + " && xvfb-run -a -s '-screen 0 800x600x24' " + exe + " view " +
      kCruise + " --size 640x360 --frames 30 --keys up,left,n,w,s --save " + P("saved.yaml") +
      " --screenshot " + P("shot.png") + " > " + P("view.txt") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(P("view.txt"));
  // 30 frames of 1/30 s of simulated time each, and S (the last key) saved the scenario.
  const std::string out = Slurp(P("view.txt"));
  const size_t at = out.find("view: t = ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_NEAR(std::stod(out.substr(at + 10)), 1.0, 0.01) << out;
  EXPECT_NE(out.find("(saved " + P("saved.yaml") + ")"), std::string::npos) << out;
  const render::Image shot = render::LoadImage(P("shot.png")).value();
  EXPECT_EQ(shot.width, 640);
  EXPECT_EQ(shot.height, 360);
  const std::string saved = Slurp(P("saved.yaml"));
  EXPECT_NE(saved.find("controller:"), std::string::npos) << saved;
  const ExecResult run =
      Run("run " + P("saved.yaml") + " --out " + P("out") + " --quiet --set simulation.duration=1");
  EXPECT_EQ(run.status, 0) << run.err;
}

// --keep-base: S saves base: (tu_cruise.yaml, which has no base of its own) and only the edits.
TEST_F(RenderCli, ViewerSavesOverTheScenarioWithKeepBase) {
  ASSERT_TRUE(HaveXvfb()) << "xvfb-run is needed (tools/install_deps.sh installs xvfb)";
  const std::string cmd = "cd " + dir_.string() + " && xvfb-run -a -s '-screen 0 800x600x24' " +
                          std::string(FISHSIM_EXE) + " view " + kCruise +
                          " --size 320x180 --frames 3 --keys up,s --keep-base --save " +
                          P("saved.yaml") + " > " + P("view.txt") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(P("view.txt"));
  const std::string saved = Slurp(P("saved.yaml"));
  EXPECT_NE(saved.find("\nbase: "), std::string::npos) << saved;
  EXPECT_NE(saved.find("/tu_cruise.yaml\n"), std::string::npos) << saved;
  EXPECT_EQ(saved.find("\nfish:"), std::string::npos) << saved;  // the fish is the base's
  EXPECT_LT(saved.size(), 400u) << saved;
  const ExecResult run =
      Run("run " + P("saved.yaml") + " --out " + P("out") + " --quiet --set simulation.duration=1");
  EXPECT_EQ(run.status, 0) << run.err;
}

TEST_F(RenderCli, ViewerDrawsASchoolUnderXvfb) {
  ASSERT_TRUE(HaveXvfb()) << "xvfb-run is needed (tools/install_deps.sh installs xvfb)";
  const std::string exe = FISHSIM_EXE;
  const std::string cmd = "cd " + dir_.string() + " && xvfb-run -a -s '-screen 0 800x600x24' " +
                          exe + " view " + School(12) +
                          " --size 640x360 --frames 15 --keys left,c,c --screenshot " +
                          P("shot.png") + " > " + P("view.txt") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(P("view.txt"));
  // 15 frames of 1/30 s each; the left key turned fish 0; every fish drawn.
  const std::string out = Slurp(P("view.txt"));
  const size_t at = out.find("view: t = ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_NEAR(std::stod(out.substr(at + 10)), 0.5, 0.01) << out;
  EXPECT_NE(out.find("(turn left 90 deg)"), std::string::npos) << out;
  EXPECT_NE(out.find("view: 12 fish; per frame: stepping"), std::string::npos) << out;
  EXPECT_NE(out.find("(12 fish drawn"), std::string::npos) << out;
  const render::Image shot = render::LoadImage(P("shot.png")).value();
  EXPECT_EQ(shot.width, 640);
}

TEST_F(RenderCli, ViewerRefusesUnknownKeysBeforeOpeningAWindow) {
  const ExecResult r = Run("view " + kCruise + " --keys up,q");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown key 'q'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fish::testing
