// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a fuzz target's LLVMFuzzerTestOneInput over files without libFuzzer, for the normal
// test suite: every regression input (a crash found once) and every seed file must pass
// through the parser again without a crash, a sanitizer report or an assertion.
//   <name>_replay <file-or-folder>...
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace {

// Seeds are replayed whole; a file above this is cut, as libFuzzer would cut it with its
// -max_len (scripts/fuzz.sh uses the same 1 MiB), so replay and fuzzing see the same input.
constexpr std::size_t kMaxInputBytes = 1 << 20;

bool runFile(const std::filesystem::path &file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
        return false;
    }
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                            std::istreambuf_iterator<char>());
    if (bytes.size() > kMaxInputBytes)
        bytes.resize(kMaxInputBytes);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
    return true;
}

} // namespace

int main(int argc, char **argv) {
    namespace fs = std::filesystem;
    int files = 0;
    bool ok = true;
    for (int i = 1; i < argc; ++i) {
        const fs::path arg(argv[i]);
        std::error_code ec;
        if (fs::is_directory(arg, ec)) {
            for (const auto &entry : fs::recursive_directory_iterator(arg)) {
                if (entry.is_regular_file()) {
                    ok = runFile(entry.path()) && ok;
                    ++files;
                }
            }
        } else if (fs::exists(arg, ec)) {
            ok = runFile(arg) && ok;
            ++files;
        } else {
            std::fprintf(stderr, "replay: %s does not exist\n", argv[i]);
            ok = false;
        }
    }
    std::printf("replay: %d inputs passed through the target\n", files);
    // No input at all means the corpus paths are wrong: a test that checks nothing must fail.
    return ok && files > 0 ? 0 : 1;
}
