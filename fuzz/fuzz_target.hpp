// What every fuzz target shares: the libFuzzer entry point, a check that stops the run with a
// message (a crash to libFuzzer, a failed test to the replay), and a private file to hand
// the parsers that read only from a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace bubbles::fuzz {

inline std::string_view as_text(const uint8_t* data, size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// An invariant the code under test promises for every input.
inline void require(bool holds, const char* what) {
    if (holds) return;
    std::fprintf(stderr, "fuzz: broken promise: %s\n", what);
    std::abort();
}

// A file of this process's own, rewritten with each input.
class InputFile {
public:
    explicit InputFile(const char* suffix);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    // Writes the input and gives the file's path.
    const std::string& write(const uint8_t* data, size_t size);
    const std::string& dir() const { return dir_; }

private:
    std::string dir_, path_;
};

} // namespace bubbles::fuzz
