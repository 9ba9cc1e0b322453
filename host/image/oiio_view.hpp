// fcomb's image structs seen as OpenImageIO ImageBufs over the same memory (no copy), so ImageBufAlgo can draw into
// and measure them. Private to fcomb_render: OpenImageIO stays out of the library's public headers.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include "image/float_image.hpp"
#include "image/image_output.hpp"

namespace fcomb::render {

// Writable 3-channel UINT8 view of `image`'s bytes.
inline OIIO::ImageBuf oiio_view(Rgb8Image& image) {
  return OIIO::ImageBuf(
      OIIO::ImageSpec(static_cast<int>(image.width), static_cast<int>(image.height), 3, OIIO::TypeDesc::UINT8),
      image.rgb.data());
}

// The same for reading only: OpenImageIO 2.4 has no const-buffer ImageBuf, and the callers only pass it as a source.
inline OIIO::ImageBuf oiio_read_view(const Rgb8Image& image) { return oiio_view(const_cast<Rgb8Image&>(image)); }

// 4-channel FLOAT view of `image`, for reading only (as above).
inline OIIO::ImageBuf oiio_read_view(const FloatImage& image) {
  return OIIO::ImageBuf(
      OIIO::ImageSpec(static_cast<int>(image.width), static_cast<int>(image.height), 4, OIIO::TypeDesc::FLOAT),
      const_cast<float*>(image.rgba.data()));
}

}  // namespace fcomb::render
