#pragma once
// A whole file as text, for the tests that read what the program wrote.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace handson::test {

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace handson::test
