// Fuzz target: any words through the SPIR-V reader. A binary the reader takes must write back to
// words that it reads again to the same binary (the writer and the reader agree); one it refuses
// must come with a message. A crash or a sanitizer report is a finding.
#include "ir/binary.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint32_t> words(size / 4);
    if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
    const blc::ir::ReadResult read = blc::ir::readModule(words);
    if (!read.module) {
        if (read.error.empty()) {
            std::fprintf(stderr, "the reader refused a binary without a message\n");
            std::abort();
        }
        return 0;
    }
    const std::vector<std::uint32_t> written = blc::ir::writeModule(*read.module);
    const blc::ir::ReadResult again = blc::ir::readModule(written);
    if (!again.module || blc::ir::writeModule(*again.module) != written) {
        std::fprintf(stderr, "the written module does not read back: %s\n", again.error.c_str());
        std::abort();
    }
    return 0;
}
