// `raekit run` exit codes for bad input (fast: they fail before any simulation).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(RAEKIT_BINARY) + " " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(RunCli, MissingOrderFileIsBadInput) {
  EXPECT_EQ(run("run /nonexistent/order.yaml --quiet"), 2);
}

TEST(RunCli, UnknownEngineIsBadInput) {
  EXPECT_EQ(run(std::string("run ") + RAEKIT_SOURCE_DIR "/orders/default.yaml --engine bogus"), 2);
}

TEST(RunCli, NegativeMaxTimeIsBadInput) {
  EXPECT_EQ(run(std::string("run ") + RAEKIT_SOURCE_DIR "/orders/default.yaml --max-time -1"), 2);
}
