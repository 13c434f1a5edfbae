// Frames of a fixed twin state: the paper site as the twin builds it, compared with a
// golden image within a tolerance (llvmpipe may round a few edge pixels differently),
// and machine parts that move with their joints.

#include "render/site_renderer.hpp"
#include "rehearsal/replay_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/link_poses.hpp"
#include "site/site_loader.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::render {
namespace {

struct PaperSite {
  site::Site site;
  rehearsal::Replay replay;
};

// The paper site's twin at its start, recorded as a rehearsal records it.
PaperSite paper_site() {
  site::SiteLoadResult loaded = site::load_site_file("assets/sites/paper_site.json");
  if (!loaded.site) throw std::runtime_error("the paper site does not load");
  PaperSite out{*loaded.site, {}};
  twin::World world(out.site, twin::TwinOptions{});
  rehearsal::ReplayRecorder recorder(world, out.site);
  out.replay = recorder.finish();
  return out;
}

struct Difference {
  double mean = 0;   ///< mean absolute difference per channel
  double share = 0;  ///< share of pixels with a channel off by more than 48
};

Difference compare(const Image& a, const Image& b) {
  Difference d;
  std::size_t off = 0;
  for (std::size_t p = 0; p < a.rgb.size(); p += 3) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int v = std::abs(int(a.rgb[p + c]) - int(b.rgb[p + c]));
      d.mean += v;
      worst = std::max(worst, v);
    }
    off += worst > 48;
  }
  d.mean /= static_cast<double>(a.rgb.size());
  d.share = static_cast<double>(off) / static_cast<double>(a.rgb.size() / 3);
  return d;
}

// The golden image's frame: the loading zone at 320x180.
FrameOptions small_loading_frame() {
  FrameOptions o;
  o.width = 320;
  o.height = 180;
  o.camera = "loading";
  return o;
}

TEST(SiteRenderer, TheLoadingZoneAtTheStartLooksAsItsGoldenImage) {
  const PaperSite s = paper_site();
  SiteRenderer renderer(s.site, s.replay, ".");
  FrameOptions o = small_loading_frame();
  const Image frame = renderer.render(0, o);
  const std::filesystem::path golden = "tests/fixtures/render/paper_site_loading_320x180.png";
  if (std::getenv("TANDEM_UPDATE_GOLDEN") != nullptr) {
    ASSERT_TRUE(write_png(golden, frame));
    GTEST_SKIP() << "wrote " << golden;
  }
  std::string error;
  const std::optional<Image> expected = read_png(golden, &error);
  ASSERT_TRUE(expected) << error;
  ASSERT_EQ(expected->width, frame.width);
  ASSERT_EQ(expected->height, frame.height);
  const Difference d = compare(frame, *expected);
  EXPECT_LT(d.mean, 2.0) << "mean channel difference";
  EXPECT_LT(d.share, 0.01) << "share of pixels far off";
  EXPECT_NE(renderer.renderer().find("OpenGL"), std::string::npos) << renderer.renderer();
}

TEST(SiteRenderer, ABucketCurledInTheStateIsCurledInTheImage) {
  PaperSite s = paper_site();
  FrameOptions o;
  o.width = 480;
  o.height = 320;
  o.camera = "follow:excavator";
  std::vector<rehearsal::PoseSample>& poses = s.replay.poses.at("excavator");
  ASSERT_FALSE(poses.empty());
  const rehearsal::PoseSample open = poses.back();
  rehearsal::PoseSample curled = open;
  curled.bucket = open.bucket + 2.0;
  const twin::ExcavatorSpec spec = twin::load_excavator("assets/machines/zx200.urdf");
  const auto bucket_middle = [&](const rehearsal::PoseSample& p) {
    const auto frames = link_poses(spec.chain, p.x, p.y, p.z, p.yaw,
                                   {{"swing_joint", p.swing},
                                    {"boom_joint", p.boom},
                                    {"arm_joint", p.arm},
                                    {"bucket_joint", p.bucket}});
    return apply(frames.at("bucket"), {0.75, 0, 0});
  };
  const auto render_with = [&](const rehearsal::PoseSample& p) {
    poses = {p};
    SiteRenderer renderer(s.site, s.replay, ".");
    return std::make_pair(renderer.render(0, o), renderer.camera(o.camera, 0));
  };
  const auto [open_image, camera] = render_with(open);
  const auto [curled_image, camera_again] = render_with(curled);
  if (std::getenv("TANDEM_KEEP_FRAMES") != nullptr) {
    (void)write_png("/tmp/bucket_open.png", open_image);
    (void)write_png("/tmp/bucket_curled.png", curled_image);
  }
  // Where the camera sees a point of the site.
  const auto pixel = [&, cam = camera](Vec3d p) {
    const Mat4 v = cam.view(), q = cam.projection(double(o.width) / o.height);
    const Vec3d e = apply(v, p);
    const double cx = q[0] * e.x + q[8] * e.z, cy = q[5] * e.y + q[9] * e.z, w = -e.z;
    return std::make_pair(static_cast<int>((cx / w + 1) / 2 * o.width),
                          static_cast<int>((1 - cy / w) / 2 * o.height));
  };
  const auto changed_near = [&](Vec3d p) {
    const auto [x, y] = pixel(p);
    EXPECT_TRUE(x >= 2 && y >= 2 && x < o.width - 2 && y < o.height - 2) << x << "," << y;
    int changed = 0;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const std::uint8_t* a = open_image.at(x + dx, y + dy);
        const std::uint8_t* b = curled_image.at(x + dx, y + dy);
        changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30;
      }
    }
    return changed;
  };
  // The bucket has left where it was open and come to where it is curled...
  EXPECT_GE(changed_near(bucket_middle(open)), 12);
  EXPECT_GE(changed_near(bucket_middle(curled)), 12);
  // ...and the cab, which no bucket joint moves, is where it was.
  const auto frames =
      link_poses(spec.chain, open.x, open.y, open.z, open.yaw, {{"swing_joint", open.swing}});
  EXPECT_EQ(changed_near(apply(frames.at("cab"), {0, 0, 0.8})), 0);
}

// A machine of a collision or a broken rule is outlined in red; the others are not.
TEST(SiteRenderer, AHighlightedMachineIsOutlinedInRed) {
  const PaperSite s = paper_site();
  SiteRenderer renderer(s.site, s.replay, ".");
  FrameOptions o = small_loading_frame();
  const auto red = [](const Image& img) {
    std::size_t n = 0;
    for (std::size_t p = 0; p < img.rgb.size(); p += 3)
      n += img.rgb[p] > 200 && img.rgb[p + 1] < 60 && img.rgb[p + 2] < 60;
    return n;
  };
  const std::size_t plain = red(renderer.render(0, o));
  o.highlight = {"excavator"};
  const std::size_t outlined = red(renderer.render(0, o));
  EXPECT_GT(outlined, plain + 150) << plain << " red pixels before, " << outlined << " after";
}

TEST(SiteRenderer, AnUnknownCameraIsRefusedWithTheNamesItKnows) {
  const PaperSite s = paper_site();
  SiteRenderer renderer(s.site, s.replay, ".");
  FrameOptions o;
  o.camera = "helicopter";
  try {
    (void)renderer.render(0, o);
    FAIL() << "rendered with an unknown camera";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("follow:<machine> (excavator, dump_truck)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tandem::render
