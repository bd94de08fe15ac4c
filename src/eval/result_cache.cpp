#include "eval/result_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace blc::eval {
namespace {

constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

std::filesystem::path entryPath(const std::string& dir, const std::string& key) {
    return std::filesystem::path(dir) / (key + ".f32");
}

}  // namespace

void ContentHash::add(std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t byte : bytes) state_ = (state_ ^ byte) * kFnvPrime;
}

std::string ContentHash::hex() const {
    char text[17];
    std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(state_));
    return text;
}

std::optional<std::vector<float>> loadCached(const std::string& dir, const std::string& key,
                                             std::size_t floats) {
    std::ifstream in(entryPath(dir, key), std::ios::binary);
    if (!in) return std::nullopt;
    std::vector<float> values(floats);
    in.read(reinterpret_cast<char*>(values.data()),
            static_cast<std::streamsize>(floats * sizeof(float)));
    if (!in || in.peek() != std::char_traits<char>::eof()) return std::nullopt;
    return values;
}

bool hasCached(const std::string& dir, const std::string& key) {
    std::error_code ec;
    return std::filesystem::is_regular_file(entryPath(dir, key), ec);
}

bool storeCached(const std::string& dir, const std::string& key, std::span<const float> values) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::filesystem::path target = entryPath(dir, key);
    std::filesystem::path temporary = target;
    temporary += ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(values.data()),
                  static_cast<std::streamsize>(values.size_bytes()));
        if (!out.flush()) {
            std::filesystem::remove(temporary, ec);
            return false;
        }
    }
    std::filesystem::rename(temporary, target, ec);
    if (ec) std::filesystem::remove(temporary, ec);
    return !ec;
}

}  // namespace blc::eval
