#pragma once
// The subcommands of handson-cli. Each takes its own arguments (after the command name) and
// returns the process exit code: 0 success, 1 the input was bad, 2 the command line was bad.

#include <string>
#include <vector>

namespace handson::cli {

constexpr int kExitOk = 0;
constexpr int kExitInputError = 1;
constexpr int kExitUsage = 2;

/// A secret from the environment variable `env`, or a line of stdin (not echoed on a terminal,
/// where `prompt` asks for it).
std::string readSecret(const char* env, const char* prompt);

/// Whether `text` is a whole number from `lo` to `hi` (then in *out).
bool wholeNumber(const std::string& text, long lo, long hi, long* out);

int replayCommand(const std::vector<std::string>& args);
int devicesCommand(const std::vector<std::string>& args);
int recordCommand(const std::vector<std::string>& args);
int validateCommand(const std::vector<std::string>& args);
int runCommand(const std::vector<std::string>& args);
int scenesCommand(const std::vector<std::string>& args);
int experimentCommand(const std::vector<std::string>& args);
int mergeCommand(const std::vector<std::string>& args);
int exportCommand(const std::vector<std::string>& args);
int trainerCommand(const std::vector<std::string>& args);
int renderCommand(const std::vector<std::string>& args);
int graspMatrixCommand(const std::vector<std::string>& args);
int graspReplayCommand(const std::vector<std::string>& args);
int xapiCommand(const std::vector<std::string>& args);
int importCommand(const std::vector<std::string>& args);

}  // namespace handson::cli
