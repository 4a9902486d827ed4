#pragma once
// Seeds drawn from small numbers (a trainee's index, a trial's number): splitmix64, whose
// outputs are well spread whatever the inputs. The experiment and the trainees share it.

#include <cstdint>

namespace handson {

inline std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

}  // namespace handson
