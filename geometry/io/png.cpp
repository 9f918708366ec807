#include "pcflow/geometry/io/png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"

namespace pcflow {

namespace {

constexpr int kZlibLevel = 6;

// libpng reports errors by longjmp. Everything between setjmp and a possible
// longjmp lives in plain C structures (no destructors are skipped); the
// C++ side throws only after control is back in writePng.
struct WriteContext {
  std::ostream* stream = nullptr;
  bool streamFailed = false;
  char message[256] = {};
};

void onError(png_structp png, png_const_charp message) {
  auto* context = static_cast<WriteContext*>(png_get_error_ptr(png));
  std::strncpy(context->message, message, sizeof context->message - 1);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

void onWrite(png_structp png, png_bytep data, size_t length) {
  auto* context = static_cast<WriteContext*>(png_get_io_ptr(png));
  context->stream->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
  if (!*context->stream) {
    context->streamFailed = true;
    png_error(png, "write failed");
  }
}

void onFlush(png_structp png) {
  auto* context = static_cast<WriteContext*>(png_get_io_ptr(png));
  context->stream->flush();
}

// The encoding itself; false when libpng gave up (the reason is in context).
// No C++ object with a destructor may live in this function's frame.
bool encode(png_structp png, png_infop info, const RgbImage& image, png_bytepp rows, WriteContext& context) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &context, onWrite, onFlush);
  png_set_compression_level(png, kZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

}  // namespace

CommittedFile writePng(const RgbImage& image, const std::filesystem::path& file) {
  if (image.width < 1 || image.height < 1)
    throw FormatError(file.string(), "cannot write '" + file.string() + "': the image is empty (" +
                                         std::to_string(image.width) + " x " +
                                         std::to_string(image.height) + ")");
  if (image.pixels.size() != 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw FormatError(file.string(), "cannot write '" + file.string() +
                                         "': the image has the wrong number of bytes for its size");
  AtomicFile output(file);
  WriteContext context;
  context.stream = &output.stream();
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw FormatError(file.string(), "cannot write '" + file.string() + "': libpng could not start");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(image.pixels.data() + 3 * y * static_cast<std::size_t>(image.width));
  const bool encoded = encode(png, info, image, rows.data(), context);
  png_destroy_write_struct(&png, &info);
  // A failed stream write: commit() reports the system's reason (and removes
  // the temp file); other failures are libpng's.
  if (!encoded && context.streamFailed) output.commit();
  if (!encoded)
    throw FormatError(file.string(), "cannot write '" + file.string() + "': libpng: " + context.message);
  return output.commit();
}

RgbImage readPng(const std::filesystem::path& file) {
  const std::string bytes = readFileBytes(file);
  png_image header;
  std::memset(&header, 0, sizeof header);
  header.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&header, bytes.data(), bytes.size()))
    throw FormatError(file.string(), std::string("not a PNG file: ") + header.message);
  header.format = PNG_FORMAT_RGB;
  if (header.width > static_cast<png_uint_32>(kMaxImageSide) ||
      header.height > static_cast<png_uint_32>(kMaxImageSide)) {
    png_image_free(&header);
    throw FormatError(file.string(), "image " + std::to_string(header.width) + " x " +
                                         std::to_string(header.height) + " is larger than " +
                                         std::to_string(kMaxImageSide) + " on a side");
  }
  RgbImage image(static_cast<int>(header.width), static_cast<int>(header.height));
  const png_color white{255, 255, 255};
  if (!png_image_finish_read(&header, &white, image.pixels.data(), 0, nullptr))
    throw FormatError(file.string(), std::string("corrupt PNG: ") + header.message);
  return image;
}

}  // namespace pcflow
