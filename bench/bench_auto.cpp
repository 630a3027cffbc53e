// bench/bench_auto.cpp -- method auto (twodof/design/auto_tune.hpp): one design and the
// trade-off curve, against issue 11's targets (one design <= 20 ms for plants up to order 10
// with delay: the interactive tuner calls it per slider move; the trade-off <= 200 ms).
//
//   bench_auto                  Google Benchmark timings (CPU time per design)
//   bench_auto --batch          the AMIGO-batch and MATLAB comparison tables of docs/auto.md
//   bench_auto --random SEED    150 random plants: how many designs meet their targets (by the
//                               verdict), how many are refused and why, the slowest (CPU)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "twodof/analysis/frequency_response.hpp"
#include "twodof/analysis/stability.hpp"
#include "twodof/analysis/stepinfo.hpp"
#include "twodof/analysis/time_response.hpp"
#include "twodof/control/closed_loop.hpp"
#include "twodof/design/auto_tune.hpp"
#include "twodof/design/classic.hpp"

using namespace twodof;

namespace {

Polynomial lag_power(double T, int n) {
  Polynomial d({1.0});
  for (int i = 0; i < n; ++i) d *= Polynomial({T, 1.0});
  return d;
}

/// Order 10 with dead time: lags from 1 s down to 0.083 s, e^{-0.3 s}.
TransferFunction order10() {
  return zpk({}, {-1, -1.5, -2, -3, -4, -5, -6, -8, -10, -12},
             1.5 * 2 * 3 * 4 * 5 * 6 * 8 * 10 * 12)
      .with_delay(0.3);
}

AutoSpec spec_of(int64_t pid, double Ts = 0.0) {
  AutoSpec s;
  s.controller = pid ? AutoController::pid : AutoController::pi;
  s.Ts = Ts;
  return s;
}

void BM_AutoOrder10Delay(benchmark::State& state) {
  const TransferFunction P = order10();
  const AutoSpec s = spec_of(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(auto_tune(P, s).pid.Ki);
}
BENCHMARK(BM_AutoOrder10Delay)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_AutoOrder10DelaySampled(benchmark::State& state) {
  const TransferFunction P = order10();
  const AutoSpec s = spec_of(1, 0.05);
  for (auto _ : state) benchmark::DoNotOptimize(auto_tune(P, s).pid.Ki);
}
BENCHMARK(BM_AutoOrder10DelaySampled)->Unit(benchmark::kMillisecond);

void BM_AutoFopdt(benchmark::State& state) {
  const TransferFunction P = tf({1.0}, {1.0, 1.0}).with_delay(1.0);
  const AutoSpec s = spec_of(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(auto_tune(P, s).pid.Ki);
}
BENCHMARK(BM_AutoFopdt)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_AutoLightlyDamped(benchmark::State& state) {
  const TransferFunction P = tf({100.0}, {1.0, 0.4, 100.0, 0.0});
  const AutoSpec s = spec_of(1);
  for (auto _ : state) benchmark::DoNotOptimize(auto_tune(P, s).pid.Ki);
}
BENCHMARK(BM_AutoLightlyDamped)->Unit(benchmark::kMillisecond);

void BM_AutoTradeoffOrder10Delay(benchmark::State& state) {
  const TransferFunction P = order10();
  const AutoSpec s = spec_of(1);
  for (auto _ : state) benchmark::DoNotOptimize(compute_auto_tradeoff(P, s).rows.size());
}
BENCHMARK(BM_AutoTradeoffOrder10Delay)->Unit(benchmark::kMillisecond);

void BM_AutoTradeoffFopdt(benchmark::State& state) {
  const TransferFunction P = tf({1.0}, {1.0, 1.0}).with_delay(1.0);
  const AutoSpec s = spec_of(1);
  for (auto _ : state) benchmark::DoNotOptimize(compute_auto_tradeoff(P, s).rows.size());
}
BENCHMARK(BM_AutoTradeoffFopdt)->Unit(benchmark::kMillisecond);

// ---- the tables of docs/auto.md ---------------------------------------------------------

double dense_Ms(const TransferFunction& P, const Pid2& C) {
  double Ms = 0.0;
  for (const auto& v : closed_loop_freqresp(C.Cr(), C.Cy(), P, logspace(-4.0, 4.0, 20000)))
    Ms = std::max(Ms, std::abs(v.S));
  return Ms;
}

int print_batch() {
  const auto b = amigo_test_batch();
  std::printf("| plant | PI: AMIGO Ki (its Ms) | PI: auto Ki (Ms) | PID: AMIGO Ki (its Ms) | "
              "PID: auto Ki (Ms) | PID overshoot b, c / reference filter [%%] |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const auto& [n, P] : b) {
    std::printf("| %s |", n.c_str());
    std::string os;
    for (int pid = 0; pid < 2; ++pid) {
      const Pid2 a = amigo(fopdt_fit(P), pid ? PidType::pid : PidType::pi).controller;
      const AutoResult r = auto_tune(P, spec_of(pid));
      std::printf(" %.4g (%.2f) | %.4g (%.3f) |", a.Ki, dense_Ms(P, a), r.pid.Ki, dense_Ms(P, r.pid));
      if (pid) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.1f", r.achieved.overshoot);
        os = buf;
        if (r.setpoint.reference_filter) {
          std::snprintf(buf, sizeof buf, " / %.1f (%s)", r.setpoint.reference_filter->overshoot,
                        r.setpoint.reference_filter->form.c_str());
          os += buf;
        }
      }
    }
    std::printf(" %s |\n", os.c_str());
  }
  // MATLAB's documented pidtune examples, compared at their own Ms.
  std::printf("\n| case | design | Kp | Ki | Kd | Tf | b | c | Ms | overshoot [%%] | IAE load |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  auto row = [](const char* cs, const char* who, const TransferFunction& P, const Pid2& C) {
    const GangOfSix g = closed_loop(C, P);
    double iae = 0.0;
    const auto yd = step(g.Gyd, 200.0, 200001);
    for (std::size_t k = 1; k < yd.y.size(); ++k) iae += std::abs(yd.y[k]) * (yd.t[k] - yd.t[k - 1]);
    std::printf("| %s | %s | %.4g | %.4g | %.4g | %.4g | %.3g | %.3g | %.4f | %.2f | %.3f |\n", cs,
                who, C.Kp, C.Ki, C.Kd, C.Tf, C.b, C.c, dense_Ms(P, C),
                stepinfo(g.Gyr).overshoot, iae);
  };
  const TransferFunction P3(Polynomial({1.0}), lag_power(1.0, 3));
  const Pid2 mpi = pid2(1.14, 0.454);
  AutoSpec s = spec_of(0);
  s.Ms = dense_Ms(P3, mpi);
  row("1/(s+1)^3, PI", "MATLAB pidtune(sys, 'PI')", P3, mpi);
  row("1/(s+1)^3, PI", "auto, Ms = MATLAB's", P3, auto_tune(P3, s).pid);
  const TransferFunction P2 = tf({1.0}, {1.0, 0.5, 0.1});
  const Pid2 mpid = pid2(1.12, 0.23, 1.3, 0.122, 0.664, 0.0136);
  AutoSpec q = spec_of(1);
  q.Ms = dense_Ms(P2, mpid);
  q.overshoot = 0.0;
  q.noise_gain = mpid.Kp + mpid.Kd / mpid.Tf;
  row("1/(s^2+0.5s+0.1), PIDF2", "MATLAB pidtune(G, 'pidf2', 1.5)", P2, mpid);
  row("1/(s^2+0.5s+0.1), PIDF2", "auto, Ms and noise gain = MATLAB's, overshoot 0", P2,
      auto_tune(P2, q).pid);
  q.noise_gain.reset();
  q.wc = 1.5;
  row("1/(s^2+0.5s+0.1), PIDF2", "auto, Ms = MATLAB's, wc = 1.5, overshoot 0", P2, auto_tune(P2, q).pid);
  return 0;
}

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Random stable plants: orders 1-6 (real lags from 0.1 to 300 rad/s, 30 % complex pairs with
/// damping 0.003 to 0.8), 30 % with one real zero (either half-plane), 60 % with dead time
/// 0.01 to 2 s, unit DC gain; PID (60 %) or PI; Ms target uniform in [1.2, 2.0].
int print_random(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int met = 0, refused = 0;
  std::map<std::string, int> why;
  double slowest = 0.0;
  for (int it = 0; it < 150; ++it) {
    const int n = 1 + static_cast<int>(rng() % 6);
    std::vector<std::complex<double>> p, z;
    while (static_cast<int>(p.size()) < n) {
      const double r = std::pow(10.0, -1.0 + 2.5 * U(rng));
      if (n - static_cast<int>(p.size()) >= 2 && U(rng) < 0.3) {
        const double d = std::pow(10.0, -2.5 + 2.4 * U(rng));
        p.push_back({-d * r, r * std::sqrt(1.0 - d * d)});
        p.push_back({-d * r, -r * std::sqrt(1.0 - d * d)});
      } else {
        p.push_back({-r, 0.0});
      }
    }
    if (U(rng) < 0.3) z.push_back({(U(rng) < 0.5 ? 1.0 : -1.0) * std::pow(10.0, -1.0 + 2.0 * U(rng)), 0.0});
    const double L = U(rng) < 0.6 ? std::pow(10.0, -2.0 + 2.3 * U(rng)) : 0.0;
    TransferFunction P = zpk(z, p, 1.0);
    P = (1.0 / std::abs(dcgain(P))) * P;
    P = P.with_delay(L);
    AutoSpec s = spec_of(U(rng) < 0.6 ? 1 : 0);
    s.Ms = 1.2 + 0.8 * U(rng);
    const double t0 = cpu_seconds();
    try {
      const AutoResult r = auto_tune(P, s);
      slowest = std::max(slowest, cpu_seconds() - t0);
      const LoopVerdict& v = r.verdict.result;
      if (v.stable && v.Ms <= s.Ms + 0.02 && v.Mt <= s.Ms + 0.02 &&
          (v.Ms >= s.Ms - 0.02 || v.Mt >= s.Ms - 0.02))
        ++met;
      else
        std::printf("missed: %s, Ms target %.3f: Ms %.4f Mt %.4f stable %d\n", P.str().c_str(), s.Ms, v.Ms,
                    v.Mt, static_cast<int>(v.stable));
    } catch (const std::exception& e) {
      ++refused;
      const std::string m = e.what();
      ++why[m.find("unbounded") != std::string::npos ? "unbounded" : m];
    }
  }
  std::printf("seed %u: 150 designs, %d met the targets (stable, Ms and Mt within 0.02, one of "
              "them binding), %d refused; slowest %.1f ms CPU\n", seed, met, refused, slowest * 1e3);
  for (const auto& [k, c] : why) std::printf("  refused %d x: %s\n", c, k.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--batch") == 0) return print_batch();
  if (argc > 2 && std::strcmp(argv[1], "--random") == 0)
    return print_random(static_cast<unsigned>(std::atoi(argv[2])));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
