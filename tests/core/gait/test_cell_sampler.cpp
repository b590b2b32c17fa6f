#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "gait/cell_sampler.h"

using namespace divertrack;

namespace {

std::vector<uint8_t> RandomImage(int w, int h, long stride, uint32_t seed) {
  std::vector<uint8_t> img(static_cast<size_t>(stride) * h, 0xEE);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img[y * stride + x] = rng() & 0xFF;
  return img;
}

LumaSource Planar(const std::vector<uint8_t> &img, int w, int h, long stride) {
  LumaSource s;
  s.data = img.data();
  s.width = w;
  s.height = h;
  s.stride = stride;
  return s;
}

}  // namespace

TEST(CellSampler, UniformFrameGivesItsValueEverywhere) {
  const int w = 720, h = 480;
  std::vector<uint8_t> img(w * h, 100);
  CellSampler sampler(CellGrid(w, h, 180, 120, 0.5));
  std::vector<float> means(sampler.grid().size());
  sampler.Sample(Planar(img, w, h, w), means.data());
  for (float m : means)
    EXPECT_NEAR(m, 100.0f, 0.01f);
}

TEST(CellSampler, StrideIsHonoured) {
  const int w = 317, h = 211;  // odd width: tight and padded rows differ
  const long padded = 320 + 64;
  auto tight = RandomImage(w, h, w, 7);
  std::vector<uint8_t> pad(padded * h, 0xFF);  // padding bytes must never be read
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      pad[y * padded + x] = tight[y * w + x];
  CellSampler sampler(CellGrid(w, h, 60, 50, 0.5));
  std::vector<float> a(sampler.grid().size()), b(sampler.grid().size());
  sampler.Sample(Planar(tight, w, h, w), a.data());
  sampler.Sample(Planar(pad, w, h, padded), b.data());
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_FLOAT_EQ(a[i], b[i]);
}

TEST(CellSampler, CentreWeighsMoreThanEdge) {
  const int w = 200, h = 200;
  CellSampler sampler(CellGrid(w, h, 200, 200, 0.0));
  std::vector<uint8_t> centre(w * h, 0), corner(w * h, 0);
  for (int y = 90; y < 110; ++y)
    for (int x = 90; x < 110; ++x)
      centre[y * w + x] = 200;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x)
      corner[y * w + x] = 200;
  float mc = 0, mk = 0;
  sampler.Sample(Planar(centre, w, h, w), &mc);
  sampler.Sample(Planar(corner, w, h, w), &mk);
  EXPECT_GT(mc, 20.0f * mk);  // Gaussian weighting, not a box filter
}

TEST(CellSampler, PackedAndRgbLayoutsMatchPlanar) {
  const int w = 96, h = 64;
  auto gray = RandomImage(w, h, w, 3);
  std::vector<uint8_t> yuy2(w * 2 * h), bgrx(w * 4 * h);
  for (int i = 0; i < w * h; ++i) {
    yuy2[2 * i] = gray[i];
    yuy2[2 * i + 1] = 128;
    for (int c = 0; c < 3; ++c)
      bgrx[4 * i + c] = gray[i];
    bgrx[4 * i + 3] = 0;
  }
  CellSampler sampler(CellGrid(w, h, 24, 16, 0.5));
  const int n = sampler.grid().size();
  std::vector<float> planar(n), packed(n), rgb(n);
  sampler.Sample(Planar(gray, w, h, w), planar.data());

  LumaSource p = Planar(yuy2, w, h, 2 * w);
  p.pixel_step = 2;
  sampler.Sample(p, packed.data());

  LumaSource r = Planar(bgrx, w, h, 4 * w);
  r.pixel_step = 4;
  r.layout = LumaLayout::kRgb;
  r.b_offset = 0;
  r.g_offset = 1;
  r.r_offset = 2;
  sampler.Sample(r, rgb.data());
  for (int i = 0; i < n; ++i) {
    EXPECT_FLOAT_EQ(planar[i], packed[i]);
    EXPECT_FLOAT_EQ(planar[i], rgb[i]);
  }
}

TEST(LumaSource, RgbLumaUsesBt601Weights) {
  const uint8_t px[3] = {255, 0, 0};  // pure red
  LumaSource r;
  r.data = px;
  r.width = 1;
  r.height = 1;
  r.stride = 3;
  r.pixel_step = 3;
  r.layout = LumaLayout::kRgb;
  uint8_t y = 0;
  ExtractLumaRow(r, 0, &y);
  EXPECT_NEAR(y, 76, 1);  // 0.299 * 255
}
