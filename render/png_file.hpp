// PNG files of rendered images. An image is encoded in memory and written atomically
// (core/atomic_file.hpp: a partial file, fsync, rename), so a reader never sees half a file and
// a full disk leaves the old image.
#pragma once

#include <filesystem>

#include "image.hpp"

namespace conepen::render {

// Throws RuntimeFailure when the image cannot be encoded, WriteFailure when the file cannot be
// written (naming it and the cause).
void write_png(const RgbImage& image, const std::filesystem::path& path);

// Reads an 8-bit RGB or RGBA PNG (alpha dropped) with vtkPNGReader; throws InputError naming
// the file when it is missing or not such a PNG.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace conepen::render
