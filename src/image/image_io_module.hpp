// The image I/O module's two functions, found by name in the module (image_file.cpp). Both sides
// are built together, so they share one C++ ABI; extern "C" only keeps the names unmangled.
#pragma once

#include "blc/image.hpp"

#include <string>

// Writes `image` to `path` in the format its extension names (.png 8 bits, else floats).
extern "C" bool blc_image_io_write(const std::string& path, const blc::Image& image,
                                   std::string& why);
extern "C" bool blc_image_io_read(const std::string& path, blc::Image& image, std::string& why);

using BlcImageIoWrite = decltype(&blc_image_io_write);
using BlcImageIoRead = decltype(&blc_image_io_read);
