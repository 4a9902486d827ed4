#pragma once
// A certificate authority of the test's own and server certificates it signs (issue 37: the
// LRS behind TLS), made with the openssl command in a folder of the test's. Nothing here is
// trusted by the system: a client trusts them only when given the authority's file.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace handson::test {

struct TestCertificates {
    std::filesystem::path caCert;  ///< the authority's certificate (PEM): what a client trusts
    std::filesystem::path cert;    ///< the server's, for 127.0.0.1 and localhost
    std::filesystem::path key;
    std::filesystem::path otherCert;  ///< signed by the same authority for another host name
    std::filesystem::path otherKey;
};

inline TestCertificates makeTestCertificates(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    const std::string d = dir.string();
    const auto run = [&](const std::string& cmd) {
        const std::string full = "cd '" + d + "' && " + cmd + " >> openssl.log 2>&1";
        if (std::system(full.c_str()) != 0)
            throw std::runtime_error("openssl failed (" + cmd + "): see " + d + "/openssl.log");
    };
    run("openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj '/CN=HandsOn test CA' "
        "-keyout ca.key -out ca.pem -addext basicConstraints=critical,CA:TRUE "
        "-addext keyUsage=critical,keyCertSign,cRLSign");
    const auto server = [&](const std::string& name, const std::string& san) {
        run("openssl req -newkey rsa:2048 -nodes -subj '/CN=" + name + "' -keyout " + name +
            ".key -out " + name + ".csr");
        std::ofstream(dir / (name + ".ext"))
            << "subjectAltName=" << san << "\nextendedKeyUsage=serverAuth\n";
        run("openssl x509 -req -in " + name +
            ".csr -CA ca.pem -CAkey ca.key -CAcreateserial "
            "-days 2 -out " +
            name + ".pem -extfile " + name + ".ext");
    };
    server("lrs", "IP:127.0.0.1,DNS:localhost");
    server("elsewhere", "DNS:lrs.elsewhere.invalid");
    return {dir / "ca.pem", dir / "lrs.pem", dir / "lrs.key", dir / "elsewhere.pem",
            dir / "elsewhere.key"};
}

}  // namespace handson::test
