// ibrrt fuzz — the replay driver: a fuzz target built without a fuzzing engine. Runs every file
// named on the command line (directories: every regular file in them, sorted) through
// LLVMFuzzerTestOneInput, so ctest replays the corpora with g++ or clang and no libFuzzer.
// Each input runs in a child process, so one that aborts (a failed check, a sanitizer report)
// does not hide the others; the exit status is 1 if any failed, and the failures are listed.
//
// `--expect TEXT INPUT`: an open finding (fuzz/open-findings/). Exit 0 only if INPUT fails and
// what it prints on stderr contains TEXT (a FUZZ_CHECK's condition, a sanitizer's report line);
// exit 1 if it passes or fails some other way, so neither a fix nor a new bug on that input
// goes unseen.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

int run_one(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  // A copy of exactly the input's size, so AddressSanitizer sees reads past its end.
  std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  return LLVMFuzzerTestOneInput(data.empty() ? nullptr : data.data(), data.size());
}

}  // namespace

// Runs one input in a child with its stderr captured (and echoed); true if it failed.
bool run_captured(const std::filesystem::path& f, std::string& err) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    dup2(fds[1], 2);
    close(fds[1]);
    _exit(run_one(f));
  }
  close(fds[1]);
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
    err.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  std::fwrite(err.data(), 1, err.size(), stderr);
  int status = 0;
  return child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
         WEXITSTATUS(status) != 0;
}

int expect_failure(const std::string& text, const std::filesystem::path& input) {
  if (!std::filesystem::is_regular_file(input) || text.empty()) {
    std::fprintf(stderr,
                 "replay: usage: --expect TEXT INPUT (an existing file, a non-empty TEXT)\n");
    return 2;
  }
  std::string err;
  const bool failed = run_captured(input, err);
  if (!failed) {
    std::printf("replay: %s passes: the finding is fixed (move it to the corpus)\n",
                input.string().c_str());
    return 1;
  }
  if (err.find(text) == std::string::npos) {
    std::printf("replay: %s fails, but without the expected '%s'\n", input.string().c_str(),
                text.c_str());
    return 1;
  }
  std::printf("replay: %s fails as expected ('%s')\n", input.string().c_str(), text.c_str());
  return 0;
}

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc >= 2 && std::string(argv[1]) == "--expect") {
    if (argc != 4) {
      std::fprintf(stderr, "replay: usage: %s --expect TEXT INPUT\n", argv[0]);
      return 2;
    }
    return expect_failure(argv[2], argv[3]);
  }
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::directory_iterator(p)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "replay: %s: no such file or directory\n", argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "replay: no inputs (usage: %s FILE_OR_DIR...)\n", argv[0]);
    return 2;
  }
  std::vector<std::string> failed;
  for (const fs::path& f : files) {
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child == 0) _exit(run_one(f));
    int status = 0;
    if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "replay: FAILED %s\n", f.string().c_str());
      failed.push_back(f.filename().string());
    }
  }
  if (!failed.empty()) {
    std::printf("replay: %zu of %zu inputs failed:", failed.size(), files.size());
    for (const auto& n : failed) std::printf(" %s", n.c_str());
    std::printf("\n");
    return 1;
  }
  std::printf("replay: %zu inputs, no finding\n", files.size());
  return 0;
}
