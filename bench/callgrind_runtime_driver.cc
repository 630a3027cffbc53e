// bench/callgrind_runtime_driver.cc -- the loop whose instructions callgrind counts
// (bench/callgrind_runtime.sh): one noinline function per controller doing one sample,
// compute() then update(), so that "instructions per update" = Ir of the function / calls.
// Compiled by the script with g++ -O2 (x86-64), C++17, -fno-exceptions -fno-rtti, like a target.
#include <cstdio>
#include <cstdlib>

#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"

using namespace twodof::runtime;

#define STEP __attribute__((noinline))

STEP double step_pid2(Pid2<double>& c, double r, double y) { const double u = c.compute(r, y); c.update(u); return u; }
STEP float step_pid2_f(Pid2<float>& c, float r, float y) { const float u = c.compute(r, y); c.update(u); return u; }
STEP Q31 step_pid2_q31(Pid2<Q31>& c, Q31 r, Q31 y) { const Q31 u = c.compute(r, y); c.update(u); return u; }
STEP double step_pid2_rate(Pid2<double>& c, double r, double y) { const double u = c.compute(r, y); c.update(u); return u; }
STEP double step_rst3(Rst<double, 3>& c, double r, double y) { const double u = c.compute(r, y); c.update(u); return u; }
STEP float step_rst3_f(Rst<float, 3>& c, float r, float y) { const float u = c.compute(r, y); c.update(u); return u; }
STEP Q31 step_rst3_q31(Rst<Q31, 3>& c, Q31 r, Q31 y) { const Q31 u = c.compute(r, y); c.update(u); return u; }

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100000;
  // Pid2 with filter, back-calculation and output limits (no rate limit), tustin.
  Pid2Params p;
  p.Kp = 2.0; p.Ki = 4.0; p.Kd = 0.2; p.Tf = 0.02; p.b = 0.8; p.c = 0.1; p.Ts = 0.001;
  p.u_min = -0.9; p.u_max = 0.9; p.y_full_scale = 1.0; p.u_full_scale = 16.0;  // Q31 headroom rule: (Kp + Ki Ts/2 + bd) = 11.8
  Pid2<double> pd(p); Pid2<float> pf(p); Pid2<Q31> pq(p);
  // The same with a rate limit (binding on the reference steps): update()'s rate-limit path.
  Pid2Params pr = p;
  pr.rate_max = 100.0;
  Pid2<double> pdr(pr);
  // Rst of order 3 with observer-form anti-windup.
  RstParams<3> q;
  const double R[] = {1.0, -2.2, 1.57, -0.37}, S[] = {0.9, -1.5, 0.8, -0.1}, T[] = {0.3, -0.2, 0.05, 0.0},
               Ao[] = {1.0, -1.2, 0.48, -0.064};
  for (int i = 0; i < 4; ++i) { q.R[i] = R[i]; q.S[i] = S[i]; q.T[i] = T[i]; q.Ao[i] = Ao[i]; }
  q.Ts = 0.001; q.u_min = -0.9; q.u_max = 0.9;
  Rst<double, 3> rd(q); Rst<float, 3> rf(q); Rst<Q31, 3> rq(q);
  double acc = 0.0, y = 0.0;
  for (int k = 0; k < n; ++k) {  // a crude plant so that the limits bind part of the time
    const double r = (k / 2000) % 2 ? 0.5 : -0.5;
    const double u = step_pid2(pd, r, y);
    acc += step_pid2_rate(pdr, r, y);
    acc += step_pid2_f(pf, static_cast<float>(r), static_cast<float>(y));
    acc += step_pid2_q31(pq, Q31::from_double(r), Q31::from_double(y)).to_double();
    acc += step_rst3(rd, r, y);
    acc += step_rst3_f(rf, static_cast<float>(r), static_cast<float>(y));
    acc += step_rst3_q31(rq, Q31::from_double(r), Q31::from_double(y)).to_double();
    y = 0.995 * y + 0.005 * u;
  }
  std::printf("%d samples, checksum %.6f\n", n, acc);
  return 0;
}
