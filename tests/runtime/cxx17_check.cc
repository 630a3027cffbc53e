// tests/runtime/cxx17_check.cc -- the runtime's portability contract: every runtime header
// compiles as C++17 with -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Werror and
// links without the C++ library's heap (see tests/runtime/CMakeLists.txt); each controller is
// instantiated in double, float and Q31 and runs one sample.  Exit status 0 = no fault.
#include <twodof/runtime.hpp>
using namespace twodof::runtime;
template <class T> int run() {
  Pid2Params p; p.Kp = 1; p.Ki = 2; p.Kd = 0.1; p.Tf = 0.01; p.Ts = 0.001; p.u_min=-1; p.u_max=1;
  p.u_full_scale = 32;  // Q31 headroom rule: (|wr| + |wy|) y_full_scale = bd (c + 1) = 19 (c = 1)
  Pid2<T> a(p); a.update(a.compute(T{}, T{}));
  // the target's API (issue 14): from host-computed coefficients, initialised reset, limits, mode,
  // retune and the shadow set
  Pid2<T> h(a.coeffs()); h.reset(T{}, T{}, T{}); h.set_manual(T{}); h.set_auto();
  h.update(h.compute(T{}, T{})); (void)h.set_limits(h.coeffs().u_min, h.coeffs().u_max);
  RstParams<3> q; q.R[0]=1; q.S[3]=1; q.T[3]=1; q.Ts=1;
  q.u_full_scale = 2;  // Q31 headroom rule: the rest value of p_3, |t_3| + |s_3| = 2
  Rst<T,3> ra(q); ra.update(ra.compute(T{}, T{}));
  Rst<T,3> rh(ra.coeffs()); rh.update(rh.compute(T{}, T{}));
  (void)rh.stage(ra.coeffs()); (void)rh.apply_staged();
  SwitchingPiParams sp; sp.gamma1 = 0.1; sp.gamma2 = -0.1; sp.Ts = 1e-4; sp.delta = 0.1; sp.mu = 1;
  SwitchingPi<T> s(sp); s.update(s.compute(T{}, T{}));
  SwitchingPi<T> sh(s.coeffs()); sh.reset(T{}, T{}, T{}); (void)sh.retune(s.coeffs());
  (void)sh.stage(s.coeffs()); (void)sh.apply_staged(); sh.update(sh.compute(T{}, T{}));
  SmithParams<6> mp; mp.Ts = 0.6; mp.nG = 1; mp.G[0] = {0, 1.0};
  Smith<T, 6, 16> m(mp); m.update(m.compute(T{}, T{}));
  m.reset(T{}, T{}, T{}); (void)m.retune(mp); (void)m.stage(mp); (void)m.apply_staged();
  m.update(m.compute(T{}, T{}));
  SmithRstParams<1, 1> cp; cp.A[0] = 1; cp.A[1] = -0.5; cp.B[1] = 0.5; cp.d = 2; cp.R[0] = 1; cp.R[1] = -1;
  cp.S[0] = 2; cp.S[1] = -1; cp.T[0] = 1.5; cp.T[1] = -0.5; cp.Ts = 0.1; cp.u_full_scale = 2;  // Q31 headroom: s0 = 2
  SmithRst<T, 1, 1, 4> c(cp); c.update(c.compute(T{}, T{}));
  SmithRst<T, 1, 1, 4> ch(c.coeffs()); ch.reset(T{}, T{}, T{}); (void)ch.retune(cp);
  (void)ch.stage(cp); (void)ch.apply_staged(); ch.update(ch.compute(T{}, T{}));
  return a.fault() + h.fault() + ra.fault() + rh.fault() + s.fault() + sh.fault() + m.fault() + c.fault() + ch.fault();
}
int main() { return run<double>() + run<float>() + run<Q31>(); }
