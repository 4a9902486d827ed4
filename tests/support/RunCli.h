#pragma once
// Runs the real handson-cli (HANDSON_CLI) through the shell, for the suites that drive it.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace handson::test {

/// `handson-cli ARGS` with `env` ("NAME=value ...") before it: its stdout into *out, its
/// stderr into `errFile`; the exit status, or -1 when it did not exit.
inline int runCli(const std::string& args, std::string* out, const std::filesystem::path& errFile,
                  const std::string& env = "") {
    const std::string command =
        env + " " + std::string(HANDSON_CLI) + " " + args + " 2>" + errFile.string();
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return -1;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
        out->append(buffer, n);
    const int raw = pclose(pipe);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace handson::test
