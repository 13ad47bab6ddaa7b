#pragma once
// Running the raekit binary (or any shell command) from the CLI tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace raekit::test {

struct Outcome {
  int rc = -1;
  std::string output;
};

/// Run a shell command, capturing what it prints (the command chooses which streams).
inline Outcome run(const std::string& cmd) {
  Outcome r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Single-quote a shell word.
inline std::string q(const std::string& s) { return "'" + s + "'"; }

inline const std::string kBin = RAEKIT_BINARY;

/// A whole file's bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace raekit::test
