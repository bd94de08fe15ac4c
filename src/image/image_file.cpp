// Image files through OpenImageIO, written beside the destination and renamed into place.
#include "blc/image.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <filesystem>

namespace blc {

bool writeImage(const std::string& path, const Image& image,
                const DiagnosticConsumer& diagnostics) {
    // A link is written through: its target is replaced, the link kept.
    std::error_code linkError;
    const std::filesystem::path target = std::filesystem::is_symlink(path, linkError)
                                             ? std::filesystem::weakly_canonical(path, linkError)
                                             : std::filesystem::path(path);
    // OpenImageIO picks the format by extension, so the temporary keeps it.
    const std::filesystem::path temporary =
        target.parent_path() / (target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                                target.extension().string());
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        diagnostics({Severity::Error, "", 0, 0,
                     "cannot write '" + path + "': unknown image format (use .png or .exr)"});
        return false;
    }
    const bool png = target.extension() == ".png";
    OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height),
                         static_cast<int>(image.channels),
                         png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    // A fourth channel is data like the others: no premultiplication by it as alpha.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    const bool written = out->open(temporary.string(), spec) &&
                         out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) &&
                         out->close();
    std::error_code ec;
    if (written) std::filesystem::rename(temporary, target, ec);
    if (!written || ec) {
        std::filesystem::remove(temporary, ec);
        diagnostics(
            {Severity::Error, "", 0, 0,
             "cannot write '" + path + "': " +
                 (written ? std::string("cannot rename the temporary file") : out->geterror())});
        return false;
    }
    return true;
}

std::optional<Image> readImage(const std::string& path, const DiagnosticConsumer& diagnostics) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        std::string why = OIIO::geterror();
        if (!std::filesystem::exists(path)) why = "No such file or directory";
        diagnostics({Severity::Error, "", 0, 0, "cannot read image '" + path + "': " + why});
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    Image image;
    image.width = static_cast<unsigned>(spec.width);
    image.height = static_cast<unsigned>(spec.height);
    image.channels = static_cast<unsigned>(spec.nchannels);
    image.pixels.resize(std::size_t{image.width} * image.height * image.channels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        diagnostics(
            {Severity::Error, "", 0, 0, "cannot read image '" + path + "': " + in->geterror()});
        return std::nullopt;
    }
    return image;
}

}  // namespace blc
