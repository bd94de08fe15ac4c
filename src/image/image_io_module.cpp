// Image files through OpenImageIO, in a module of its own that image_file.cpp loads on first use:
// OpenImageIO and its 259 libraries (all bound at load) take 0.35 s to load, which every blc
// process paid at start-up when they were linked (docs/architecture.md, "Image files").
#include "image/image_io_module.hpp"

#include <OpenImageIO/imageio.h>

extern "C" bool blc_image_io_write(const std::string& path, const blc::Image& image,
                                   std::string& why) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        why = "unknown image format (use .png or .exr)";
        return false;
    }
    const bool png = path.ends_with(".png");
    OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height),
                         static_cast<int>(image.channels),
                         png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    // A fourth channel is data like the others: no premultiplication by it as alpha.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) &&
        out->close())
        return true;
    why = out->geterror();
    return false;
}

extern "C" bool blc_image_io_read(const std::string& path, blc::Image& image, std::string& why) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        why = OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    image.width = static_cast<unsigned>(spec.width);
    image.height = static_cast<unsigned>(spec.height);
    image.channels = static_cast<unsigned>(spec.nchannels);
    image.pixels.resize(std::size_t{image.width} * image.height * image.channels);
    if (in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
        return true;
    why = in->geterror();
    return false;
}
