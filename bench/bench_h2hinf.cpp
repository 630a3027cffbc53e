// bench/bench_h2hinf.cpp -- the full H2/H-inf trade-off sweep of 003_16b843c326634719.txt
// (Tables 1 and 2: 11 alphas on the paper's 0.1 grid, plus the refinement off the grid), one
// slider move of the tuner (a single alpha, examples/003_h2hinf_table1.toml through
// `twodof tune`: docs/tune.md), the plants of issue 10 whose regions needed the bandwidth
// limit, and the single norm evaluations the sweep is built from.  Targets (ARCHITECTURE.md,
// issue 13): sweep <= 1 s; the tuner's server-side design + verdict + responses <= 20 ms.
#include <benchmark/benchmark.h>

#include "twodof/design/h2hinf_pi.hpp"

namespace {

using namespace twodof;

TransferFunction plant() { return tf({1.0}, {1.0, 5.0, 8.0, 4.0}); }
TransferFunction load_path() { return tf({1.0, 3.0}, {1.0, 5.0, 8.0, 4.0}); }

void BM_Sweep(benchmark::State& st) {
  H2HinfPiOptions opt;
  opt.k1 = static_cast<double>(st.range(0));
  opt.refine = st.range(1) != 0;
  opt.keep_grid = false;  // a one-shot design (`twodof design`) computes every point
  const TransferFunction P = plant(), P0 = load_path();
  for (auto _ : st) benchmark::DoNotOptimize(h2hinf_pi(P, P0, opt));
}
// k1 = 1 (Table 1) and 10 (Table 2), grid only and grid + refinement.
BENCHMARK(BM_Sweep)->Args({1, 0})->Args({1, 1})->Args({10, 1})->Unit(benchmark::kMillisecond);

// One tuner move: Table 1's plant, k1 = k2 = 1, alphas = [alpha / 10] with the refinement;
// second argument 1: as the tuner runs it, after the full table was designed (the grid's E2
// quadratics kept, H2HinfPiOptions::keep_grid), 0: every point computed afresh.
void BM_TunerMove(benchmark::State& st) {
  H2HinfPiOptions opt;
  opt.alphas = {0.1 * static_cast<double>(st.range(0))};
  opt.keep_grid = st.range(1) != 0;
  const TransferFunction P = plant(), P0 = load_path();
  if (opt.keep_grid) h2hinf_pi(P, P0);  // the page's opening design (alphas 0 .. 1)
  for (auto _ : st) benchmark::DoNotOptimize(h2hinf_pi(P, P0, opt));
}
BENCHMARK(BM_TunerMove)->ArgsProduct({{0, 3, 10}, {0, 1}})->Unit(benchmark::kMillisecond);

// Issue 10's plants (default options, 11 alphas): 1/(s + 1), 1/(s (0.5 s + 1)) (unbounded
// regions, the bandwidth limit) and 1/(s + 1)^8 (a small bounded region).
void BM_Issue10Plant(benchmark::State& st) {
  const TransferFunction plants[] = {tf({1.0}, {1.0, 1.0}), tf({1.0}, {0.5, 1.0, 0.0}),
                                     tf({1.0}, {1.0, 8.0, 28.0, 56.0, 70.0, 56.0, 28.0, 8.0, 1.0})};
  const TransferFunction& P = plants[st.range(0)];
  H2HinfPiOptions opt;
  opt.keep_grid = false;
  for (auto _ : st) benchmark::DoNotOptimize(h2hinf_pi(P, P, opt));
}
BENCHMARK(BM_Issue10Plant)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Einf(benchmark::State& st) {
  const TransferFunction P = plant(), P0 = load_path();
  for (auto _ : st) benchmark::DoNotOptimize(h2hinf_Einf(P, P0, {5.4, 5.6, 3.1}, 1.0));
}
BENCHMARK(BM_Einf)->Unit(benchmark::kMicrosecond);

void BM_E2(benchmark::State& st) {
  const TransferFunction P = plant(), P0 = load_path();
  for (auto _ : st) benchmark::DoNotOptimize(h2hinf_E2(P, P0, {5.4, 5.6, 3.1}, 1.0));
}
BENCHMARK(BM_E2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
