#include "render/image_metrics.hpp"

#include <stdexcept>

#include <OpenImageIO/imagebufalgo.h>

#include "render/oiio_view.hpp"

namespace fcomb::render {
namespace {

// Channels 0..2 of `image`: alpha is left out of every measure.
OIIO::ROI rgb_of(const FloatImage& image) {
  return OIIO::ROI(0, static_cast<int>(image.width), 0, static_cast<int>(image.height), 0, 1, 0, 3);
}

// `image` clamped to [0, 1] (NaN -> 0) on RGB, the displayable values both metrics and heatmaps compare.
OIIO::ImageBuf clamped(const FloatImage& image) {
  return OIIO::ImageBufAlgo::clamp(oiio_read_view(image), 0.0f, 1.0f, false, rgb_of(image));
}

void require_same_size(const FloatImage& a, const FloatImage& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
}

}  // namespace

ImageMetrics compare_images(const FloatImage& a, const FloatImage& b) {
  require_same_size(a, b);
  // ImageBufAlgo::compare over RGB: mean, RMS, PSNR (20 log10(1 / RMS), i.e. peak 1) and max over every pixel and
  // channel; nfail counts the pixels with any channel over the threshold (its `error` flag only says nfail > 0).
  const auto r = OIIO::ImageBufAlgo::compare(clamped(a), clamped(b), 1.0f / 255.0f, 1.0f / 255.0f, rgb_of(a));
  ImageMetrics m;
  m.max_abs = r.maxerror;
  m.mean_abs = r.meanerror;
  m.rmse = r.rms_error;
  if (r.rms_error > 0.0) m.psnr_db = r.PSNR;
  m.pixels_over_1_255 = static_cast<double>(r.nfail) / (static_cast<double>(a.width) * a.height);
  return m;
}

std::vector<float> max_channel_difference(const FloatImage& a, const FloatImage& b) {
  require_same_size(a, b);
  const OIIO::ImageBuf diff =
      OIIO::ImageBufAlgo::maxchan(OIIO::ImageBufAlgo::absdiff(clamped(a), clamped(b), rgb_of(a)), rgb_of(a));
  std::vector<float> out(std::size_t{a.width} * a.height);
  diff.get_pixels(diff.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

}  // namespace fcomb::render
