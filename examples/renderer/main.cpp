// Renders one full-screen triangle with a given fragment shader on lavapipe and writes the
// picture to an image file; see README.md.

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include "offscreen_renderer.hpp"

namespace {

constexpr int kExitUsageOrIo = 1;
constexpr int kExitVulkan = 5;

// A bad command line, an unreadable input or an unwritable output.
class UsageOrIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Arguments {
    std::string fragment_path;
    std::string output_path;
    std::uint32_t width = 480;
    std::uint32_t height = 320;
};

// The command line, or nothing after CLI11 has printed help (exit 0) or thrown for an error.
std::optional<Arguments> parseArguments(int argc, char** argv) {
    Arguments args;
    CLI::App app{
        "Draws a full-screen triangle with a fragment shader on lavapipe (README.md).\n"
        "Environment: BLC_VALIDATION=1 enables VK_LAYER_KHRONOS_validation; any error\n"
        "it reports fails the run."};
    app.add_option("fragment", args.fragment_path,
                   "SPIR-V fragment shader (entry point main) reading `layout(location = 0) in "
                   "vec2 p;`, the pixel position (x + 0.5, y + 0.5), row 0 at the top")
        ->required();
    app.add_option("-o,--output", args.output_path,
                   "the image; its extension picks the format (.exr keeps floats)")
        ->required();
    std::string size = "480x320";
    app.add_option("--size", size, "WxH in pixels (default 480x320)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return std::nullopt;
    } catch (const CLI::ParseError& e) {
        throw UsageOrIoError(e.what());
    }
    const std::regex pattern("([1-9][0-9]{0,4})x([1-9][0-9]{0,4})");
    std::smatch match;
    if (!std::regex_match(size, match, pattern))
        throw UsageOrIoError("bad --size '" + size + "': expected WxH, e.g. 480x320");
    args.width = static_cast<std::uint32_t>(std::stoul(match[1]));
    args.height = static_cast<std::uint32_t>(std::stoul(match[2]));
    return args;
}

std::vector<std::uint32_t> readFragmentModule(const std::string& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) throw UsageOrIoError(path + ": no such file");
    if (!std::filesystem::is_regular_file(path, error)) {
        throw UsageOrIoError(path + ": not a regular file");
    }
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw UsageOrIoError(path + ": cannot open for reading");
    const std::streamoff size = in.tellg();
    if (size <= 0 || size % 4 != 0) {
        throw UsageOrIoError(path + ": not a SPIR-V binary (size " + std::to_string(size) +
                             " is not a positive multiple of 4)");
    }
    std::vector<std::uint32_t> words(static_cast<std::size_t>(size) / 4);
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(words.data()), size)) {
        throw UsageOrIoError(path + ": read failed");
    }
    if (words[0] != 0x07230203) throw UsageOrIoError(path + ": not SPIR-V (bad magic number)");
    return words;
}

// Writes RGB (alpha dropped) as float through a temporary file in the same folder that is
// renamed over OUT only once complete, so a failure never leaves a partial OUT behind.
class ImageWriter {
public:
    explicit ImageWriter(std::string path)
        : path_(std::move(path)), output_(OIIO::ImageOutput::create(path_)) {
        if (!output_) {
            throw UsageOrIoError(path_ + ": cannot write this image format (" + OIIO::geterror() +
                                 ")");
        }
        // Caught here, before rendering, rather than when the file is opened.
        std::error_code error;
        const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
        if (!folder.empty() && !std::filesystem::is_directory(folder, error)) {
            throw UsageOrIoError(path_ + ": no such directory '" + folder.string() + "'");
        }
        if (std::filesystem::is_directory(path_, error)) {
            throw UsageOrIoError(path_ + ": is a directory");
        }
    }

    void write(const blc_example::RgbaImage& image) {
        const std::string temp_path = path_ + ".tmp" + std::to_string(getpid());
        try {
            const OIIO::ImageSpec spec(static_cast<int>(image.width),
                                       static_cast<int>(image.height), 3, OIIO::TypeDesc::FLOAT);
            if (!output_->open(temp_path, spec)) fail("cannot open");
            const OIIO::stride_t pixel_stride = 4 * sizeof(float);
            if (!output_->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data(), pixel_stride)) {
                fail("cannot write");
            }
            if (!output_->close()) fail("cannot finish");
            std::error_code error;
            std::filesystem::rename(temp_path, path_, error);
            if (error) throw UsageOrIoError(path_ + ": cannot write: " + error.message());
        } catch (...) {
            output_.reset();  // closes the temporary file before it is removed
            std::error_code ignored;
            std::filesystem::remove(temp_path, ignored);
            throw;
        }
    }

private:
    [[noreturn]] void fail(const char* what) {
        std::string message = output_->geterror();
        if (message.empty()) message = OIIO::geterror();
        throw UsageOrIoError(path_ + ": " + what + ": " + message);
    }

    std::string path_;
    std::unique_ptr<OIIO::ImageOutput> output_;
};

bool validationRequested() {
    const char* value = std::getenv("BLC_VALIDATION");
    return value != nullptr && std::string_view(value) == "1";
}

int run(int argc, char** argv) {
    const std::optional<Arguments> parsed = parseArguments(argc, argv);
    if (!parsed) return 0;  // --help
    const Arguments& args = *parsed;
    const std::vector<std::uint32_t> fragment = readFragmentModule(args.fragment_path);
    ImageWriter writer(args.output_path);  // rejects an unknown format before rendering

    blc_example::RenderOptions options;
    options.width = args.width;
    options.height = args.height;
    options.validation = validationRequested();
    const blc_example::RgbaImage image = blc_example::renderFullscreen(fragment, options);

    writer.write(image);
    return 0;
}

int reportError(const std::string& message, int code) {
    std::cerr << "blc_example_renderer: error: " << message << '\n';
    return code;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const UsageOrIoError& e) {
        return reportError(e.what(), kExitUsageOrIo);
    } catch (const blc_example::RenderError& e) {
        return reportError(e.what(), kExitVulkan);
    } catch (const std::exception& e) {
        return reportError(e.what(), kExitUsageOrIo);
    }
}
