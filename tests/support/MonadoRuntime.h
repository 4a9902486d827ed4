#pragma once
// A real OpenXR runtime for the tests: Monado, built from ../shared/openxr-runtime into the
// build tree (target monado_runtime), in-process, with the null compositor and its `remote`
// driver, which takes the whole state of both controllers (and the hands it simulates from
// them) over a TCP socket. MonadoRuntime sets the environment a test process needs (its own
// config folder, its own port); MonadoRemote is the test's side of the socket.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "Ports.h"

namespace handson::test {

/// The environment of the README of ../shared/openxr-runtime, with a port of this process's own.
class MonadoRuntime {
  public:
    MonadoRuntime() {
        // a config folder of this process's own (the runtime reads and writes its config there)
        std::string pattern =
            (std::filesystem::temp_directory_path() / "handson-monado-XXXXXX").string();
        if (::mkdtemp(pattern.data())) dir_ = pattern;
        const std::filesystem::path manifest = MONADO_MANIFEST;
        available_ = std::filesystem::exists(manifest);
        newPort();
        ::setenv("XR_RUNTIME_JSON", manifest.c_str(), 1);
        ::setenv("XRT_COMPOSITOR_NULL", "1", 1);
        ::setenv("P_OVERRIDE_ACTIVE_CONFIG", "remote", 1);
        ::setenv("XDG_CONFIG_HOME", dir_.c_str(), 1);
        ::setenv("XRT_LOG", "warning", 1);
    }
    bool available() const { return available_; }
    int port() const { return port_; }
    /// Another free port for the next runtime (a port just closed may wait in TIME_WAIT).
    void newPort() {
        port_ = freeLoopbackPort();
        std::filesystem::create_directories(dir_ / "monado");
        std::ofstream(dir_ / "monado" / "config_v0.json")
            << R"({"remote": {"version": 0, "port": )" << port_ << R"(, "view_count": 1}})";
    }

    ~MonadoRuntime() {
        std::error_code ec;
        if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
    }
    MonadoRuntime(const MonadoRuntime&) = delete;
    MonadoRuntime& operator=(const MonadoRuntime&) = delete;

  private:
    std::filesystem::path dir_;
    int port_ = 0;
    bool available_ = false;
};

/// struct r_remote_data of Monado's remote driver (r_interface.h), 376 bytes; per controller a
/// pose, velocities, five finger curls (little, ring, middle, index, thumb), trigger, squeeze
/// and flags.
class MonadoRemote {
  public:
    static constexpr std::size_t kSize = 376, kLeft = 136, kRight = 256;

    /// Connects (the runtime listens once an OpenXR instance exists); false after `seconds`.
    bool connect(int port, double seconds = 10.0) {
        const auto until =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < until) {
            fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
            sockaddr_in a{};
            a.sin_family = AF_INET;
            a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            a.sin_port = htons(static_cast<std::uint16_t>(port));
            if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
                int one = 1;
                ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
                // the hub sends its reset state, then its latest
                if (!read(data_.data()) || !read(latest_.data())) return false;
                std::memcpy(data_.data(), "mndrmt3", 8);
                return true;
            }
            ::close(fd_);
            fd_ = -1;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        return false;
    }
    ~MonadoRemote() { close(); }
    void close() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

    /// One controller (and the hand simulated on it): grip position (m, stage space), curls
    /// 0 open .. 1 closed, trigger 0..1.
    void set(bool left, const std::array<float, 3>& position, float curl, float trigger = 0.0f,
             float indexCurl = -1.0f) {
        const std::size_t base = left ? kLeft : kRight;
        const float pose[7] = {0.0f, 0.0f, 0.0f, 1.0f, position[0], position[1], position[2]};
        std::memcpy(data_.data() + base, pose, sizeof pose);
        const float curls[5] = {curl, curl, curl, indexCurl < 0.0f ? curl : indexCurl, curl * 0.5f};
        std::memcpy(data_.data() + base + 52, curls, sizeof curls);
        std::memcpy(data_.data() + base + 72, &trigger, sizeof trigger);
        data_[base + 104] = 1;                       // hand_tracking_active
        data_[base + 105] = 1;                       // active
        data_[base + 112] = trigger > 0.5f ? 1 : 0;  // trigger_click
    }
    /// Both hands and controllers not tracked (the source lost them).
    void deactivate() {
        for (std::size_t base : {kLeft, kRight}) {
            data_[base + 104] = 0;
            data_[base + 105] = 0;
        }
    }
    bool send() {
        return fd_ >= 0 &&
               ::send(fd_, data_.data(), kSize, MSG_NOSIGNAL) == static_cast<ssize_t>(kSize);
    }

  private:
    bool read(unsigned char* out) {
        std::size_t got = 0;
        while (got < kSize) {
            const ssize_t n = ::recv(fd_, out + got, kSize - got, 0);
            if (n <= 0) return false;
            got += static_cast<std::size_t>(n);
        }
        return true;
    }
    int fd_ = -1;
    std::array<unsigned char, kSize> data_{}, latest_{};
};

}  // namespace handson::test
