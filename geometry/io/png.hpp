// PNG files of rendered images (libpng).
#pragma once
#include <filesystem>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/render/image.hpp"

namespace pcflow {

// Writes an 8-bit RGB PNG through AtomicFile (the final name appears complete
// or not at all). The bytes depend on the pixels alone: zlib level 6, the
// Paeth filter on every row, no interlacing and no tIME, text or gamma
// chunks, so the same image gives the same file (for one libpng and zlib
// build). FormatError "cannot write 'PATH': ..." when the folder is missing or
// not writable or a write fails, and for an empty image (PNG needs at least
// 1 × 1). Returns what was committed (size and content hash).
CommittedFile writePng(const RgbImage& image, const std::filesystem::path& file);

// Reads any PNG (grey, palette, 16-bit, with alpha, interlaced) as 8-bit
// sRGB RGB, composited onto white where it has transparency.
// FormatError "cannot open 'PATH': ..." or "PATH: not a PNG file: ..." etc.
RgbImage readPng(const std::filesystem::path& file);

}  // namespace pcflow
