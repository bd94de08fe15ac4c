// A cache of evaluation results on disk, keyed by a content hash of everything that decides
// them (the kernel's SPIR-V, the inputs, the sample count and seed, the device), so that
// expensive ground truth is computed once.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace blc::eval {

class ContentHash {
public:
    void add(std::span<const std::uint8_t> bytes);
    template <typename T>
    void addValues(std::span<const T> values) {
        add({reinterpret_cast<const std::uint8_t*>(values.data()), values.size_bytes()});
    }
    void addString(const std::string& s) { addValues(std::span<const char>(s.data(), s.size())); }
    std::string hex() const;  // 16 hex digits

private:
    std::uint64_t state_ = 0xcbf29ce484222325ULL;  // FNV-1a, 64 bits
};

// The cached values under `key`, if present and of `floats` floats.
std::optional<std::vector<float>> loadCached(const std::string& dir, const std::string& key,
                                             std::size_t floats);
// Whether `key` has an entry in `dir` (of any size: loadCached still checks it).
bool hasCached(const std::string& dir, const std::string& key);
// Stores through a temporary file renamed into place; false when the directory is not writable.
bool storeCached(const std::string& dir, const std::string& key, std::span<const float> values);

}  // namespace blc::eval
