// The regular-suite driver for a libFuzzer target (built with any compiler, no libFuzzer):
// runs LLVMFuzzerTestOneInput on every file of the corpus directories given, then on a fixed-
// seed stream of generated inputs (random bytes, and mutations of the corpus entries the way
// libFuzzer makes them: bit flips, byte changes, insertions, deletions, truncation). A crash,
// a sanitizer report or a failed invariant ends the process, failing the test; the input
// that did it is written to fuzz-failure-<target> in the working directory first.
//
//   replay [--iterations N] [--seed S] [--max-length L] CORPUS_DIR...
#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

namespace {

using Input = std::vector<uint8_t>;

const Input *g_current = nullptr;
const char *g_failure_path = "fuzz-failure";

// Saves the input being run when it crashes or aborts, so the failure can be replayed.
void SaveCurrent(int signal_number) {
  if (g_current) {
    if (FILE *f = std::fopen(g_failure_path, "wb")) {
      std::fwrite(g_current->data(), 1, g_current->size(), f);
      std::fclose(f);
      std::fprintf(stderr, "replay: input saved to %s\n", g_failure_path);
    }
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

void Run(const Input &input) {
  g_current = &input;
  LLVMFuzzerTestOneInput(input.data(), input.size());
  g_current = nullptr;
}

Input ReadFile(const std::filesystem::path &path) {
  std::ifstream f(path, std::ios::binary);
  return Input(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

Input Mutate(Input input, std::mt19937_64 &rng, size_t max_length) {
  const int edits = 1 + int(rng() % 8);
  for (int e = 0; e < edits; ++e) {
    const size_t n = input.size();
    switch (rng() % 6) {
      case 0:
        if (n)
          input[rng() % n] ^= uint8_t(1u << (rng() % 8));
        break;
      case 1:
        if (n)
          input[rng() % n] = uint8_t(rng());
        break;
      case 2: {
        static const uint8_t kInteresting[] = {0, 1, 0x7F, 0x80, 0xFF, 0xFE, 16, 64};
        if (n)
          input[rng() % n] = kInteresting[rng() % sizeof(kInteresting)];
        break;
      }
      case 3:
        if (n < max_length)
          input.insert(input.begin() + long(n ? rng() % n : 0), uint8_t(rng()));
        break;
      case 4:
        if (n)
          input.erase(input.begin() + long(rng() % n));
        break;
      default:
        if (n)
          input.resize(rng() % n);
        break;
    }
  }
  return input;
}

}  // namespace

int main(int argc, char **argv) {
  long iterations = 1000;
  unsigned long seed = 1;
  size_t max_length = 4096;
  std::vector<std::filesystem::path> files;
  std::string name = "fuzz-failure";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--iterations" && i + 1 < argc) {
      iterations = std::atol(argv[++i]);
    } else if (arg == "--seed" && i + 1 < argc) {
      seed = std::strtoul(argv[++i], nullptr, 10);
    } else if (arg == "--max-length" && i + 1 < argc) {
      max_length = std::strtoul(argv[++i], nullptr, 10);
    } else if (arg == "--name" && i + 1 < argc) {
      name = "fuzz-failure-" + std::string(argv[++i]);
    } else if (std::filesystem::is_directory(arg)) {
      for (const auto &entry : std::filesystem::directory_iterator(arg))
        if (entry.is_regular_file())
          files.push_back(entry.path());
    } else {
      std::fprintf(stderr, "replay: %s is not a corpus directory\n", arg.c_str());
      return 2;
    }
  }
  g_failure_path = name.c_str();
  std::signal(SIGABRT, SaveCurrent);
  std::signal(SIGSEGV, SaveCurrent);
  std::signal(SIGFPE, SaveCurrent);
  std::signal(SIGBUS, SaveCurrent);

  std::sort(files.begin(), files.end());
  std::vector<Input> corpus;
  for (const auto &path : files) {
    corpus.push_back(ReadFile(path));
    Run(corpus.back());
  }
  std::printf("replay: %zu corpus inputs ok\n", corpus.size());

  std::mt19937_64 rng(seed);
  for (long i = 0; i < iterations; ++i) {
    Input input;
    if (!corpus.empty() && rng() % 4 != 0) {
      input = Mutate(corpus[rng() % corpus.size()], rng, max_length);
    } else {
      input.resize(rng() % (max_length + 1));
      for (uint8_t &b : input)
        b = uint8_t(rng());
    }
    Run(input);
  }
  std::printf("replay: %ld generated inputs ok (seed %lu)\n", iterations, seed);
  return 0;
}
