#include "image/image_metrics.hpp"

#include <cmath>
#include <stdexcept>

#include <OpenImageIO/imagebufalgo.h>

#include "image/oiio_view.hpp"

namespace fcomb::render {
namespace {

// Channels 0..2 of `image`: alpha is left out of every measure.
OIIO::ROI rgb_of(const FloatImage& image) {
  return OIIO::ROI(0, static_cast<int>(image.width), 0, static_cast<int>(image.height), 0, 1, 0, 3);
}

// NaN would poison every measure (and made no sense as a radiance); the renders are checked before they get here.
void require_comparable(const FloatImage& a, const FloatImage& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
  if (a.non_finite_count() > 0 || b.non_finite_count() > 0) throw std::invalid_argument("non-finite values");
}

}  // namespace

ImageMetrics compare_images(const FloatImage& a, const FloatImage& b) {
  require_comparable(a, b);
  // ImageBufAlgo::compare over RGB: mean, RMS and max over every pixel and channel; nfail counts the pixels with any
  // channel over the threshold (its `error` flag only says nfail > 0). Its PSNR is not used: it takes the images'
  // largest value as the peak, which was 1 while the values were clamped but is a highlight's 1.7 now, and would
  // move the PSNR by 20 log10(peak) with no change in the error.
  const auto r =
      OIIO::ImageBufAlgo::compare(oiio_read_view(a), oiio_read_view(b), 1.0f / 255.0f, 1.0f / 255.0f, rgb_of(a));
  ImageMetrics m;
  m.max_abs = r.maxerror;
  m.mean_abs = r.meanerror;
  m.rmse = r.rms_error;
  if (r.rms_error > 0.0) m.psnr_db = -20.0 * std::log10(r.rms_error);  // 10 log10(1 / MSE): peak 1
  m.pixels_over_1_255 = static_cast<double>(r.nfail) / (static_cast<double>(a.width) * a.height);
  return m;
}

std::vector<float> max_channel_difference(const FloatImage& a, const FloatImage& b) {
  require_comparable(a, b);
  const OIIO::ImageBuf diff = OIIO::ImageBufAlgo::maxchan(
      OIIO::ImageBufAlgo::absdiff(oiio_read_view(a), oiio_read_view(b), rgb_of(a)), rgb_of(a));
  std::vector<float> out(std::size_t{a.width} * a.height);
  diff.get_pixels(diff.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

}  // namespace fcomb::render
