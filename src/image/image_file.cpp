// Image files, written beside the destination and renamed into place. The reading and writing
// is OpenImageIO's, in a module loaded on the first image (image_io_module.hpp), so that a blc
// that reads and writes no image does not load it.
#include "blc/image.hpp"
#include "image/image_io_module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <array>
#include <filesystem>

namespace blc {
namespace {

struct ImageIo {
    BlcImageIoWrite write = nullptr;
    BlcImageIoRead read = nullptr;
    std::string why;  // when it could not be loaded
};

// Where the module is: beside an installed blc (PREFIX/bin/blc, PREFIX/LIBDIR/blc/), in the build
// tree this library was built in, and where it installs to (for a renderer that links it).
std::array<std::filesystem::path, 3> modulePaths() {
    std::error_code ec;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
    return {executable.parent_path().parent_path() / BLC_IMAGE_IO_INSTALL_LIBDIR / "blc" /
                BLC_IMAGE_IO_NAME,
            BLC_IMAGE_IO_BUILD_PATH, BLC_IMAGE_IO_INSTALL_PATH};
}

const ImageIo& imageIo() {
    static const ImageIo io = [] {
        ImageIo loaded;
        for (const std::filesystem::path& path : modulePaths()) {
            std::error_code ec;
            if (!std::filesystem::exists(path, ec)) continue;
            void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!module) {
                loaded.why = ::dlerror();
                return loaded;
            }
            loaded.write = reinterpret_cast<BlcImageIoWrite>(::dlsym(module, "blc_image_io_write"));
            loaded.read = reinterpret_cast<BlcImageIoRead>(::dlsym(module, "blc_image_io_read"));
            if (!loaded.write || !loaded.read) loaded.why = path.string() + " is not blc's";
            return loaded;
        }
        loaded.why = std::string("blc's image module ") + BLC_IMAGE_IO_NAME +
                     " is not installed (looked in " + BLC_IMAGE_IO_INSTALL_PATH + ")";
        return loaded;
    }();
    return io;
}

}  // namespace

bool writeImage(const std::string& path, const Image& image,
                const DiagnosticConsumer& diagnostics) {
    const ImageIo& io = imageIo();
    if (!io.write) {
        diagnostics({Severity::Error, "", 0, 0, "cannot write '" + path + "': " + io.why});
        return false;
    }
    // A link is written through: its target is replaced, the link kept.
    std::error_code linkError;
    const std::filesystem::path target = std::filesystem::is_symlink(path, linkError)
                                             ? std::filesystem::weakly_canonical(path, linkError)
                                             : std::filesystem::path(path);
    // The format is picked by extension, so the temporary keeps it.
    const std::filesystem::path temporary =
        target.parent_path() / (target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                                target.extension().string());
    std::string why;
    const bool written = io.write(temporary.string(), image, why);
    std::error_code ec;
    if (written) std::filesystem::rename(temporary, target, ec);
    if (!written || ec) {
        std::filesystem::remove(temporary, ec);
        diagnostics({Severity::Error, "", 0, 0,
                     "cannot write '" + path + "': " +
                         (written ? std::string("cannot rename the temporary file") : why)});
        return false;
    }
    return true;
}

std::optional<Image> readImage(const std::string& path, const DiagnosticConsumer& diagnostics) {
    const ImageIo& io = imageIo();
    Image image;
    std::string why = io.why;
    if (io.read && io.read(path, image, why)) return image;
    if (!std::filesystem::exists(path)) why = "No such file or directory";
    diagnostics({Severity::Error, "", 0, 0, "cannot read image '" + path + "': " + why});
    return std::nullopt;
}

}  // namespace blc
