// What reading a scene file costs as it grows: one JSON object with N keys (the shape a hostile
// or generated file takes), its duplicate check included. Linear is the target: time per key
// (items/s) stays flat from 10^3 to 10^6 keys; a quadratic check would lose 1,000x over that
// range. Compare the rows of one run (these machines are shared and noisy).

#include <handson/scenes/Json.h>

#include <benchmark/benchmark.h>

#include <string>

namespace handson {
namespace {

std::string objectWithKeys(long n) {
    std::string text = "{";
    text.reserve(static_cast<std::size_t>(n) * 14 + 2);
    for (long i = 0; i < n; ++i) {
        text += i ? ",\"k" : "\"k";
        text += std::to_string(i);
        text += "\": 1";
    }
    text += "}";
    return text;
}

void BM_ParseObjectWithManyKeys(benchmark::State& state) {
    const std::string text = objectWithKeys(state.range(0));
    for (auto _ : state) {
        JsonValue v = parseJson(text, "bench.json");
        benchmark::DoNotOptimize(v);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.SetBytesProcessed(state.iterations() * static_cast<long>(text.size()));
}
BENCHMARK(BM_ParseObjectWithManyKeys)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handson
