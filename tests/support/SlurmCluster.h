#pragma once
// A single-node Slurm cluster for a test (issue 37): tests/support/slurm-cluster.sh starts
// munged, slurmctld and slurmd with a configuration of their own in the test's folder, and
// stops them when this goes. Client commands run with SLURM_CONF pointing at it (run()).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "Files.h"
#include "Ports.h"

namespace handson::test {

class SlurmCluster {
  public:
    explicit SlurmCluster(std::filesystem::path dir) : dir_(std::move(dir)) {
        const std::string start = script() + " start '" + dir_.string() + "' " +
                                  std::to_string(freeLoopbackPort()) + " " +
                                  std::to_string(freeLoopbackPort()) + " > '" +
                                  (dir_.string() + "-start.log") + "' 2>&1";
        if (std::system(start.c_str()) != 0)
            throw std::runtime_error("the test's Slurm cluster did not start:\n" +
                                     slurp(dir_.string() + "-start.log"));
    }
    ~SlurmCluster() {
        const std::string stop = script() + " stop '" + dir_.string() + "' > /dev/null 2>&1";
        if (std::system(stop.c_str()) != 0) std::fprintf(stderr, "slurm-cluster stop failed\n");
    }
    SlurmCluster(const SlurmCluster&) = delete;
    SlurmCluster& operator=(const SlurmCluster&) = delete;

    /// `command` (sbatch, squeue, ...) against this cluster: its stdout in *out, the status.
    int run(const std::string& command, std::string* out) const {
        const std::string full = "SLURM_CONF='" + (dir_ / "slurm.conf").string() + "' " + command;
        FILE* pipe = popen(full.c_str(), "r");
        if (!pipe) return -1;
        char buffer[4096];
        std::size_t n;
        out->clear();
        while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
            out->append(buffer, n);
        const int raw = pclose(pipe);
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }
    const std::filesystem::path& dir() const { return dir_; }

  private:
    static std::string script() {
        return std::string(HANDSON_SOURCE_DIR) + "/tests/support/slurm-cluster.sh";
    }
    std::filesystem::path dir_;
};

}  // namespace handson::test
