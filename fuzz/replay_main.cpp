// Runs a fuzz target on every file of its corpus (the seeds in the tree and every input that
// once crashed it), built with the ordinary compiler and without libFuzzer, so that `make
// test` keeps each of them passing. An input that runs longer than the limit is a hang.
#include "fuzz_target.hpp"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>
#include <vector>

namespace {

constexpr unsigned seconds_per_input = 20;

void on_alarm(int) {
    const char message[] = "fuzz-replay: the input above ran past the time limit (a hang)\n";
    (void)!write(STDERR_FILENO, message, sizeof message - 1);
    _exit(3);
}

std::vector<std::filesystem::path> inputs_of(const char* arg) {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    if (fs::is_directory(arg)) {
        for (const auto& entry : fs::recursive_directory_iterator(arg))
            if (entry.is_regular_file()) files.push_back(entry.path());
        std::sort(files.begin(), files.end());
    } else if (fs::is_regular_file(arg)) {
        files.emplace_back(arg);
    }
    return files;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR|FILE...\n", argv[0]);
        return 2;
    }
    std::signal(SIGALRM, on_alarm);
    size_t replayed = 0;
    for (int a = 1; a < argc; ++a) {
        const auto files = inputs_of(argv[a]);
        if (files.empty()) {
            // A corpus that went missing must not read as one that passed.
            std::fprintf(stderr, "fuzz-replay: %s holds no input\n", argv[a]);
            return 2;
        }
        for (const auto& file : files) {
            std::ifstream in(file, std::ios::binary);
            const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                             std::istreambuf_iterator<char>());
            std::fprintf(stderr, "%s (%zu bytes)\n", file.c_str(), bytes.size());
            alarm(seconds_per_input);
            LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
            alarm(0);
            ++replayed;
        }
    }
    std::printf("fuzz-replay: %zu inputs, none crashed or hung\n", replayed);
    return 0;
}
