#include "plot/png_file.h"

#include <spng.h>

#include <memory>
#include <opencv2/imgproc.hpp>
#include <string_view>

#include "base/atomic_file.h"

namespace valvemap::plot {
namespace {

struct ContextDeleter {
  void operator()(spng_ctx* context) const { spng_ctx_free(context); }
};

}  // namespace

// libspng with its defaults (zlib level 6, adaptive filtering) and nothing else in the file:
// no time, text or gamma chunk, so the bytes depend on the pixels alone.
std::vector<std::uint8_t> EncodePng(const cv::Mat& image) {
  VALVEMAP_CHECK(image.type() == CV_8UC3);
  cv::Mat rgb;
  cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);  // OpenCV draws BGR; PNG stores RGB
  const std::unique_ptr<spng_ctx, ContextDeleter> context(spng_ctx_new(SPNG_CTX_ENCODER));
  VALVEMAP_CHECK(context != nullptr);
  VALVEMAP_CHECK(spng_set_option(context.get(), SPNG_ENCODE_TO_BUFFER, 1) == 0);
  spng_ihdr header{};
  header.width = static_cast<std::uint32_t>(rgb.cols);
  header.height = static_cast<std::uint32_t>(rgb.rows);
  header.bit_depth = 8;
  header.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
  VALVEMAP_CHECK(spng_set_ihdr(context.get(), &header) == 0);
  VALVEMAP_CHECK(spng_encode_image(context.get(), rgb.data, rgb.total() * rgb.elemSize(), SPNG_FMT_PNG,
                                   SPNG_ENCODE_FINALIZE) == 0);
  std::size_t size = 0;
  int error = 0;
  std::unique_ptr<void, decltype(&std::free)> buffer(spng_get_png_buffer(context.get(), &size, &error), &std::free);
  VALVEMAP_CHECK(error == 0 && buffer != nullptr);
  const auto* bytes = static_cast<const std::uint8_t*>(buffer.get());
  return std::vector<std::uint8_t>(bytes, bytes + size);
}

Expected<void> WritePng(const cv::Mat& image, const std::string& path) {
  const std::vector<std::uint8_t> bytes = EncodePng(image);
  return WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace valvemap::plot
