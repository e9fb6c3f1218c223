#include "fuzz_target.hpp"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace bubbles::fuzz {

InputFile::InputFile(const char* suffix) {
    std::string pattern = (std::filesystem::temp_directory_path() / "bubbles-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) require(false, "a temporary directory can be made");
    dir_ = pattern;
    path_ = dir_ + "/input" + suffix;
}

InputFile::~InputFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
}

const std::string& InputFile::write(const uint8_t* data, size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    require(static_cast<bool>(out), "the input file can be written");
    return path_;
}

} // namespace bubbles::fuzz
